#include "closures/drag/fitted_drag.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "closures/drag_law.hpp"
#include "core/atomic_file.hpp"
#include "core/case_binding.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::drag {

namespace {
// LAW.toml: every key bound to the FittedLawSpec member it fills (core/case_binding.hpp); the
// parameters are an open table, read below.
const TableBinding<FittedLawSpec>& law_binding() {
    using S = FittedLawSpec;
    static const TableBinding<S> binding = [] {
        TableBinding<S> r("", "fitted drag law file");
        r.spec().key("format_version", ValueType::Integer, "LAW.toml format version").required().min(1).max(1);
        r.key("form", &S::form, "built-in form name or \"expression\"").required();
        r.key("expression", &S::expression, "muparser expression in phi, re and the parameters").optional();
        r.key("convention", &S::convention, "what the form returns").choices(drag_column_names());
        r.key("free", &S::free, "the fitted parameters");
        r.key("covariance", &S::covariance, "covariance of the free parameters, row-major");
        r.spec().table("parameters", "every parameter of the form: name = value").open();
        auto& range = r.table("range", "(phi, Re) range of the fitted data");
        range.key("phi_min", &S::phi_min, "smallest phi of the data").required().min(0.0).max(1.0, false);
        range.key("phi_max", &S::phi_max, "largest phi of the data").required().min(0.0).max(1.0, false);
        range.key("re_min", &S::re_min, "smallest Re of the data").required().min(0.0);
        range.key("re_max", &S::re_max, "largest Re of the data").required().min(0.0);
        r.key("outside", &S::outside, "named law joined outside the data's span (mlf drag list)").optional();
        auto& span = r.table("span", "the table's points and the band of the join");
        span.spec().optional();
        span.key("phi", &S::span_phi, "solid fraction of every table point").required();
        span.key("re", &S::span_re, "Reynolds number of every table point").required().min(0.0);
        span.key("band_phi", &S::band_phi, "width of the join's band in phi").min(0.0, false);
        span.key("band_log10re", &S::band_log10re, "width of the join's band in log10 Re").min(0.0, false);
        auto& fit = r.table("fit", "summary of the fit that wrote the file");
        fit.spec().optional();
        fit.key("source", &S::source, "fitted table");
        fit.key("target", &S::target, "fitted column").choices(drag_column_names());
        fit.key("n_points", &S::n_points, "data points").min(0);
        fit.key("rms_rel_error", &S::rms_rel_error, "RMS relative error").min(0.0);
        fit.key("max_rel_error", &S::max_rel_error, "maximum relative error").min(0.0);
        fit.key("cv_rms_rel_error", &S::cv_rms_rel_error, "k-fold cross-validated RMS relative error");
        fit.key("reduced_chi2", &S::reduced_chi2, "2 cost/(N-P)");
        return r;
    }();
    return binding;
}

const CaseSchema& law_schema() {
    static const CaseSchema schema = [] {
        CaseSchema s;
        s.root() = law_binding().spec();
        return s;
    }();
    return schema;
}

std::string where(const std::filesystem::path& file, const CaseTable& t, const std::string& key) {
    const int line = t.line(key);
    return line > 0 ? fmt::format("{}:{}: {}", file.string(), line, key) : fmt::format("{}: {}", file.string(), key);
}
}  // namespace

double FittedLawSpec::value(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return values[i];
    throw InputError(fmt::format("fitted law has no parameter '{}'{}", name, did_you_mean(name, names)));
}

FittedLawSpec read_fitted_law(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file))
        throw InputError(fmt::format("fitted drag law file '{}' does not exist", file.string()));
    const Case c = read_case(file, law_schema());
    const CaseTable& r = c.root;
    FittedLawSpec s = law_binding().read(r);
    const CaseTable& params = r.table("parameters");
    if (s.form == "expression") {
        if (!r.has("expression"))
            throw InputError(fmt::format("{}: form = \"expression\" needs an 'expression' key", file.string()));
        for (const auto& [name, v] : params.values()) {
            if (!std::holds_alternative<double>(v))
                throw InputError(fmt::format("{} must be a number", where(file, params, "parameters." + name)));
            s.names.push_back(name);
            s.values.push_back(std::get<double>(v));
        }
    } else {
        const auto form = drag_form_by_name(s.form);
        if (!form)
            throw InputError(fmt::format("{}: unknown drag form '{}'{}; known: {}, expression", where(file, r, "form"),
                                         s.form, did_you_mean(s.form, drag_form_names()), join(drag_form_names(), ", ")));
        if (r.has("expression") && r.line("expression") > 0)
            throw InputError(fmt::format("{}: only form = \"expression\" takes an expression", where(file, r, "expression")));
        if (s.convention != "F_d")
            throw InputError(fmt::format("{}: built-in forms return F_d", where(file, r, "convention")));
        std::vector<std::string> expected;
        for (const auto& p : form_parameters(*form)) expected.emplace_back(p.name);
        for (const auto& [name, v] : params.values())
            if (std::find(expected.begin(), expected.end(), name) == expected.end())
                throw InputError(fmt::format("{}: form {} has no parameter '{}'{}; its parameters: {}",
                                             where(file, params, name), s.form, name, did_you_mean(name, expected),
                                             join(expected, ", ")));
        for (const auto& name : expected) {
            if (!params.has(name))
                throw InputError(fmt::format("{}: [parameters] lacks '{}' of form {}", file.string(), name, s.form));
            const auto& v = params.values().at(name);
            if (!std::holds_alternative<double>(v))
                throw InputError(fmt::format("{} must be a number", where(file, params, name)));
            s.names.push_back(name);
            s.values.push_back(std::get<double>(v));
        }
    }
    if (s.names.empty()) throw InputError(fmt::format("{}: [parameters] is empty", file.string()));
    for (const auto& f : s.free)
        if (std::find(s.names.begin(), s.names.end(), f) == s.names.end())
            throw InputError(fmt::format("{}: free parameter '{}' is not in [parameters]{}", where(file, r, "free"), f,
                                         did_you_mean(f, s.names)));
    if (!s.covariance.empty() && s.covariance.size() != s.free.size() * s.free.size())
        throw InputError(fmt::format("{}: has {} entries, expected len(free)^2 = {}", where(file, r, "covariance"),
                                     s.covariance.size(), s.free.size() * s.free.size()));
    if (s.phi_min > s.phi_max || s.re_min > s.re_max)
        throw InputError(fmt::format("{}: [range] minimum above maximum", file.string()));
    if (r.has_table("span")) {
        const CaseTable& sp = r.table("span");
        if (s.span_phi.empty() || s.span_phi.size() != s.span_re.size())
            throw InputError(fmt::format("{}: span.phi and span.re must hold the same positive number of values (got {} "
                                         "and {})",
                                         where(file, sp, "phi"), s.span_phi.size(), s.span_re.size()));
        for (double phi : s.span_phi)
            if (!(phi > 0.0 && phi < 1.0))
                throw InputError(fmt::format("{}: {} is outside (0, 1)", where(file, sp, "phi"), phi));
    }
    if (r.has("outside")) {
        if (!drag_registry().contains(s.outside))
            throw InputError(fmt::format("{}: unknown outer drag law '{}'{}; known: {}", where(file, r, "outside"),
                                         s.outside, did_you_mean(s.outside, drag_registry().names()),
                                         join(drag_registry().names(), ", ")));
        if (s.span_phi.empty())
            throw InputError(fmt::format("{}: an outer law needs the table's points in [span]", where(file, r, "outside")));
    }
    try {
        FittedDrag check(s);  // the expression parses with these parameters
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", file.string(), e.what()));
    }
    return s;
}

namespace {
std::string toml_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}
std::string toml_list(const std::vector<std::string>& v) {
    std::vector<std::string> q;
    for (const auto& s : v) q.push_back(toml_string(s));
    return "[" + join(q, ", ") + "]";
}
}  // namespace

std::string fitted_law_to_toml(const FittedLawSpec& s, const std::string& header_comment) {
    std::string out;
    for (const auto& line : split(header_comment, '\n')) out += "# " + line + "\n";
    out += "format_version = 1\n";
    out += fmt::format("form = {}\n", toml_string(s.form));
    if (s.form == "expression") out += fmt::format("expression = {}\n", toml_string(s.expression));
    out += fmt::format("convention = {}\n", toml_string(s.convention));
    out += fmt::format("free = {}\n", toml_list(s.free));
    if (!s.outside.empty()) out += fmt::format("# named law joined outside the table's span\noutside = {}\n", toml_string(s.outside));
    out += "# covariance of the free parameters, row-major (len(free) x len(free))\ncovariance = [";
    for (std::size_t i = 0; i < s.covariance.size(); ++i)
        out += fmt::format("{}{:.17g}", i == 0 ? "" : (i % std::max<std::size_t>(1, s.free.size()) == 0 ? ",\n  " : ", "),
                           s.covariance[i]);
    out += "]\n\n[parameters]\n";
    for (std::size_t i = 0; i < s.names.size(); ++i) out += fmt::format("{} = {:.17g}\n", s.names[i], s.values[i]);
    auto reals = [](const std::vector<double>& v) {
        std::string t = "[";
        for (std::size_t i = 0; i < v.size(); ++i) t += fmt::format("{}{:.17g}", i == 0 ? "" : (i % 6 == 0 ? ",\n  " : ", "), v[i]);
        return t + "]";
    };
    if (!s.span_phi.empty())
        out += fmt::format("\n# the table's points and the band of the join to the outer law (closures/drag/fitted_drag.hpp)\n"
                           "[span]\nphi = {}\nre = {}\nband_phi = {:.17g}\nband_log10re = {:.17g}\n",
                           reals(s.span_phi), reals(s.span_re), s.band_phi, s.band_log10re);
    out += fmt::format("\n[range]\nphi_min = {:.17g}\nphi_max = {:.17g}\nre_min = {:.17g}\nre_max = {:.17g}\n", s.phi_min,
                       s.phi_max, s.re_min, s.re_max);
    out += fmt::format("\n[fit]\nsource = {}\ntarget = {}\nn_points = {}\nrms_rel_error = {:.10g}\n"
                       "max_rel_error = {:.10g}\ncv_rms_rel_error = {:.10g}\nreduced_chi2 = {:.10g}\n",
                       toml_string(s.source), toml_string(s.target), s.n_points, s.rms_rel_error, s.max_rel_error,
                       std::isfinite(s.cv_rms_rel_error) ? s.cv_rms_rel_error : -1.0, s.reduced_chi2);
    return out;
}

void write_fitted_law(const std::filesystem::path& file, const FittedLawSpec& spec, const std::string& header_comment) {
    write_file_atomic(file, fitted_law_to_toml(spec, header_comment));
}

FittedDrag::FittedDrag(FittedLawSpec spec) {
    auto impl = std::make_shared<Impl>();
    if (spec.names.size() != spec.values.size())
        throw InputError("fitted drag law: parameter names and values differ in number");
    if (spec.form == "expression") {
        if (spec.convention != "F_d" && spec.convention != "F_t")
            throw InputError(fmt::format("fitted drag law: convention '{}' is neither F_d nor F_t", spec.convention));
        impl->expression = std::make_unique<ExpressionForm>(spec.expression, spec.names);
        impl->total_force = spec.convention == "F_t";
    } else {
        const auto form = drag_form_by_name(spec.form);
        if (!form)
            throw InputError(fmt::format("unknown drag form '{}'{}", spec.form, did_you_mean(spec.form, drag_form_names())));
        const auto params = form_parameters(*form);
        if (params.size() != spec.names.size())
            throw InputError(fmt::format("drag form {} has {} parameters, the law gives {}", spec.form, params.size(),
                                         spec.names.size()));
        for (std::size_t i = 0; i < params.size(); ++i)
            if (params[i].name != spec.names[i])
                throw InputError(fmt::format("drag form {}: parameter {} is '{}', expected '{}'", spec.form, i,
                                             spec.names[i], params[i].name));
        impl->form = *form;
    }
    if (!spec.span_phi.empty()) impl->span = DragSpan::hull(spec.span_phi, spec.span_re);
    if (!spec.outside.empty()) {
        if (spec.span_phi.empty()) throw InputError("fitted drag law: an outer law needs the table's points (span)");
        if (!drag_registry().contains(spec.outside))
            throw InputError(fmt::format("fitted drag law: unknown outer drag law '{}'{}", spec.outside,
                                         did_you_mean(spec.outside, drag_registry().names())));
        if (!(spec.band_phi > 0.0) || !(spec.band_log10re > 0.0))
            throw InputError("fitted drag law: the band of the join must be wider than zero");
        impl->outer = std::make_shared<const DragLaw>(drag_registry().create(spec.outside));
    }
    for (const auto& f : spec.free)
        for (std::size_t i = 0; i < spec.names.size(); ++i)
            if (spec.names[i] == f) impl->free_index.push_back(static_cast<int>(i));
    impl->spec = std::move(spec);
    impl_ = std::move(impl);
}

double FittedDrag::eval_form(double phi, double re, const double* v) const {
    if (impl_->expression) {
        const double f = impl_->expression->eval(phi, re, v);
        return impl_->total_force ? (1.0 - phi) * f : f;
    }
    return std::visit([&](const auto& f) { return f.F_d(phi, re, v); }, impl_->form);
}

namespace {
double smoothstep(double t) { return t <= 0.0 ? 0.0 : (t >= 1.0 ? 1.0 : t * t * (3.0 - 2.0 * t)); }
}  // namespace

double FittedDrag::fitted_weight(double phi, double re) const {
    if (!impl_->outer) return 1.0;
    const auto& s = impl_->spec;
    return 1.0 - smoothstep(impl_->span.distance(phi, re, s.band_phi, s.band_log10re));
}

double FittedDrag::eval(double phi, double re) const {
    const double w = fitted_weight(phi, re);
    if (w >= 1.0) return eval_form(phi, re);
    const double outer = impl_->outer->F_d(phi, re);
    return w <= 0.0 ? outer : w * eval_form(phi, re) + (1.0 - w) * outer;
}

double FittedDrag::standard_error(double phi, double re) const {
    const auto& s = impl_->spec;
    const std::size_t n = impl_->free_index.size();
    if (n == 0 || s.covariance.size() != n * n) return std::numeric_limits<double>::quiet_NaN();
    const double w = fitted_weight(phi, re);
    if (w <= 0.0) return 0.0;  // the outer law alone: no parameter of the fit enters
    std::vector<double> p = s.values, J(n);
    for (std::size_t k = 0; k < n; ++k) {
        const int i = impl_->free_index[k];
        const double h = 1e-6 * std::max(std::abs(s.values[i]), 1e-3);
        p[i] = s.values[i] + h;
        const double up = eval_form(phi, re, p.data());
        p[i] = s.values[i] - h;
        const double down = eval_form(phi, re, p.data());
        p[i] = s.values[i];
        J[k] = w * (up - down) / (2.0 * h);  // ∂F_d/∂p_k: only the fitted part depends on p
    }
    double var = 0.0;
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) var += J[a] * s.covariance[a * n + b] * J[b];
    return std::sqrt(std::max(var, 0.0));
}

DragLawInfo FittedDrag::info() const {
    const auto& s = impl_->spec;
    return DragLawInfo{"fitted", "drag law fitted by mlf fit drag", "F_d", "this project's fit", s.phi_min, s.phi_max,
                       s.re_min, s.re_max};
}

}  // namespace mlf::drag
