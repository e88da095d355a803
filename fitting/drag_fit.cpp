#include "fitting/drag_fit.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <ceres/ceres.h>
#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::fitting {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double parse_number(const std::string& text, const std::string& what) {
    std::size_t used = 0;
    double x = 0;
    try {
        x = std::stod(text, &used);
    } catch (...) {
        used = 0;
    }
    if (text.empty() || used != text.size() || !std::isfinite(x))
        throw InputError(fmt::format("{}: '{}' is not a finite number", what, text));
    return x;
}
}  // namespace

FitParameter parse_parameter_option(const std::string& text) {
    const auto eq = text.find('=');
    const std::string name = text.substr(0, eq);
    if (name.empty()) throw InputError(fmt::format("parameter '{}': write NAME=VALUE[:LOWER:UPPER]", text));
    if (eq == std::string::npos || eq + 1 == text.size())
        throw InputError(fmt::format("parameter '{}' has no initial value: write {}=VALUE[:LOWER:UPPER]", name, name));
    const auto parts = split(text.substr(eq + 1), ':');
    FitParameter p;
    p.name = name;
    if (parts.empty() || parts[0].empty())
        throw InputError(fmt::format("parameter '{}' has no initial value: write {}=VALUE[:LOWER:UPPER]", name, name));
    if (parts.size() > 3) throw InputError(fmt::format("parameter '{}': write {}=VALUE[:LOWER:UPPER]", text, name));
    p.initial = parse_number(parts[0], "parameter " + name + " initial value");
    if (parts.size() > 1 && !parts[1].empty()) p.lower = parse_number(parts[1], "parameter " + name + " lower bound");
    if (parts.size() > 2 && !parts[2].empty()) p.upper = parse_number(parts[2], "parameter " + name + " upper bound");
    if (p.lower > p.upper)
        throw InputError(fmt::format("parameter {}: lower bound {} is above upper bound {}", name, p.lower, p.upper));
    if (p.lower == p.upper)
        throw InputError(fmt::format("parameter {}: lower and upper bound are both {}, which leaves nothing to fit; to "
                                     "hold it at {}, write {}={} and leave it out of the free parameters",
                                     name, p.lower, p.lower, name, p.lower));
    if (p.initial < p.lower || p.initial > p.upper)
        throw InputError(fmt::format("parameter {}: initial value {} is outside its bounds [{}, {}]", name, p.initial,
                                     p.lower, p.upper));
    return p;
}

DragFitSetup make_fit_setup(const std::string& form, const std::string& expression,
                            const std::vector<std::string>& params, const std::vector<std::string>& free,
                            const std::string& convention) {
    std::vector<FitParameter> given;
    for (const auto& t : params) {
        FitParameter p = parse_parameter_option(t);
        for (const auto& g : given)
            if (g.name == p.name) throw InputError(fmt::format("parameter '{}' is given twice", p.name));
        given.push_back(p);
    }
    DragFitSetup s;
    std::vector<std::string> names;
    if (!expression.empty()) {
        if (!form.empty() && form != "expression")
            throw InputError(fmt::format("give either a form (--form {}) or an expression (--expr), not both", form));
        if (convention != "F_d" && convention != "F_t")
            throw InputError(fmt::format("expression convention '{}': use F_d or F_t", convention));
        s.form = "expression";
        s.expression = expression;
        s.convention = convention;
        if (given.empty())
            throw InputError("the expression has no parameters to fit: declare each with --param NAME=VALUE");
        for (const auto& g : given) names.push_back(g.name);
        const drag::ExpressionForm ef(expression, names);  // unknown symbols and syntax errors
        for (const auto& n : names)
            if (std::find(ef.used_parameters().begin(), ef.used_parameters().end(), n) == ef.used_parameters().end())
                throw InputError(fmt::format("parameter '{}' does not appear in the expression '{}'", n, expression));
        s.parameters = given;
        for (auto& p : s.parameters) p.free = free.empty();
    } else {
        if (form.empty()) throw InputError("give a drag form (--form NAME) or an expression (--expr \"...\")");
        const auto f = drag::drag_form_by_name(form);
        if (!f)
            throw InputError(fmt::format("unknown drag form '{}'{}; known forms: {} (or give --expr)", form,
                                         did_you_mean(form, drag::drag_form_names()), join(drag::drag_form_names(), ", ")));
        s.form = form;
        const auto defaults = drag::form_default_free(*f);
        for (const auto& fp : drag::form_parameters(*f)) {
            FitParameter p;
            p.name = std::string(fp.name);
            p.initial = fp.published;
            p.free = free.empty() && std::find(defaults.begin(), defaults.end(), p.name) != defaults.end();
            s.parameters.push_back(p);
            names.push_back(p.name);
        }
        for (const auto& g : given) {
            auto it = std::find_if(s.parameters.begin(), s.parameters.end(), [&](const auto& p) { return p.name == g.name; });
            if (it == s.parameters.end())
                throw InputError(fmt::format("form {} has no parameter '{}'{}; its parameters: {}", form, g.name,
                                             did_you_mean(g.name, names), join(names, ", ")));
            *it = g;
            it->free = free.empty();
        }
    }
    for (const auto& n : free) {
        auto it = std::find_if(s.parameters.begin(), s.parameters.end(), [&](const auto& p) { return p.name == n; });
        if (it == s.parameters.end())
            throw InputError(fmt::format("--free: '{}' is not a parameter{}; parameters: {}", n, did_you_mean(n, names),
                                         join(names, ", ")));
        it->free = true;
    }
    if (std::none_of(s.parameters.begin(), s.parameters.end(), [](const auto& p) { return p.free; }))
        throw InputError("no parameter is free: name at least one in --free");
    return s;
}

namespace {

// Everything a residual needs, owned for the lifetime of one Ceres problem.
struct Model {
    std::optional<drag::DragFormVariant> form;
    std::shared_ptr<drag::ExpressionForm> expression;
    bool total_force = false;
    std::vector<double> values;  // every parameter; the free ones are overwritten by the block
    std::vector<int> free_index;

    double F_d(double phi, double re, const double* all) const {
        if (expression) {
            const double f = expression->eval(phi, re, all);
            return total_force ? (1.0 - phi) * f : f;
        }
        return std::visit([&](const auto& f) { return f.F_d(phi, re, all); }, *form);
    }
};

template <class Form>
struct FormResidual {
    const Model* model;
    double phi, re, y, s;
    template <class T>
    bool operator()(T const* const* p, T* r) const {
        T full[drag::kMaxFormParameters];
        for (std::size_t i = 0; i < model->values.size(); ++i) full[i] = T(model->values[i]);
        for (std::size_t k = 0; k < model->free_index.size(); ++k) full[model->free_index[k]] = p[0][k];
        r[0] = (Form::F_d(T(phi), T(re), full) - y) / s;
        return true;
    }
};

struct ExpressionResidual {
    const Model* model;
    double phi, re, y, s;
    bool operator()(double const* const* p, double* r) const {
        double full[64];
        std::copy(model->values.begin(), model->values.end(), full);
        for (std::size_t k = 0; k < model->free_index.size(); ++k) full[model->free_index[k]] = p[0][k];
        r[0] = (model->F_d(phi, re, full) - y) / s;
        return std::isfinite(r[0]);
    }
};

ceres::CostFunction* make_cost(const Model& m, double phi, double re, double y, double s) {
    const int n = static_cast<int>(m.free_index.size());
    if (m.expression) {
        auto* c = new ceres::DynamicNumericDiffCostFunction<ExpressionResidual, ceres::CENTRAL>(
            new ExpressionResidual{&m, phi, re, y, s});
        c->AddParameterBlock(n);
        c->SetNumResiduals(1);
        return c;
    }
    return std::visit(
        [&](const auto& f) -> ceres::CostFunction* {
            using Form = std::decay_t<decltype(f)>;
            auto* c = new ceres::DynamicAutoDiffCostFunction<FormResidual<Form>, 4>(
                new FormResidual<Form>{&m, phi, re, y, s});
            c->AddParameterBlock(n);
            c->SetNumResiduals(1);
            return c;
        },
        *m.form);
}

Model make_model(const DragFitSetup& setup) {
    Model m;
    std::vector<std::string> names;
    for (const auto& p : setup.parameters) names.push_back(p.name);
    if (setup.form == "expression") {
        if (names.size() > 64) throw InputError("an expression may have at most 64 parameters");
        m.expression = std::make_shared<drag::ExpressionForm>(setup.expression, names);
        m.total_force = setup.convention == "F_t";
    } else {
        m.form = drag::drag_form_by_name(setup.form);
        if (!m.form) throw InputError(fmt::format("unknown drag form '{}'", setup.form));
    }
    for (std::size_t i = 0; i < setup.parameters.size(); ++i) {
        m.values.push_back(setup.parameters[i].initial);
        if (setup.parameters[i].free) m.free_index.push_back(static_cast<int>(i));
    }
    return m;
}

double loss_scale(const DragFitSetup& setup, bool weighted) {
    if (setup.loss_scale > 0) return setup.loss_scale;
    return weighted ? 1.0 : 0.05;
}

ceres::LossFunction* make_loss(const DragFitSetup& setup, bool weighted) {
    if (setup.loss == "none" || setup.loss.empty()) return nullptr;
    if (setup.loss == "huber") return new ceres::HuberLoss(loss_scale(setup, weighted));
    if (setup.loss == "cauchy") return new ceres::CauchyLoss(loss_scale(setup, weighted));
    throw InputError(fmt::format("loss '{}': use none, huber or cauchy", setup.loss));
}

// Builds and solves the problem on `rows`; `block` holds the free values in and out.
ceres::Solver::Summary solve(const DragData& data, const DragFitSetup& setup, const Model& m,
                             const std::vector<std::size_t>& rows, std::vector<double>& block,
                             ceres::Problem* problem) {
    for (std::size_t i : rows) {
        const double y = data.F_d(i);
        const double s = data.weighted() ? data.sigma_F_d(i) : y;
        problem->AddResidualBlock(make_cost(m, data.phi[i], data.re[i], y, s), make_loss(setup, data.weighted()),
                                  block.data());
    }
    for (std::size_t k = 0; k < m.free_index.size(); ++k) {
        const auto& p = setup.parameters[m.free_index[k]];
        if (std::isfinite(p.lower)) problem->SetParameterLowerBound(block.data(), static_cast<int>(k), p.lower);
        if (std::isfinite(p.upper)) problem->SetParameterUpperBound(block.data(), static_cast<int>(k), p.upper);
    }
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = setup.max_iterations;
    options.function_tolerance = 1e-12;
    options.gradient_tolerance = 1e-12;
    options.parameter_tolerance = 1e-10;
    options.logging_type = ceres::SILENT;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, problem, &summary);
    return summary;
}

std::vector<double> full_values(const Model& m, const std::vector<double>& block) {
    std::vector<double> v = m.values;
    for (std::size_t k = 0; k < m.free_index.size(); ++k) v[m.free_index[k]] = block[k];
    return v;
}

void compute_covariance(ceres::Problem& problem, std::vector<double>& block, double cost, const DragData& data,
                        DragFitResult& r) {
    ceres::Covariance::Options opt;
    opt.algorithm_type = ceres::DENSE_SVD;
    opt.min_reciprocal_condition_number = 1e-14;
    opt.num_threads = 1;
    ceres::Covariance covariance(opt);
    const int n = static_cast<int>(block.size());
    r.covariance = Eigen::MatrixXd::Constant(n, n, kNaN);
    r.correlation = Eigen::MatrixXd::Constant(n, n, kNaN);
    r.standard_errors.assign(n, kNaN);
    std::vector<std::pair<const double*, const double*>> blocks{{block.data(), block.data()}};
    if (!covariance.Compute(blocks, &problem)) {
        r.warnings.push_back(
            "covariance unavailable: the Jacobian is rank-deficient (reciprocal condition number below 1e-14); "
            "fix some parameters (--free) or reparameterise the form");
        return;
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n, n);
    covariance.GetCovarianceBlock(block.data(), block.data(), c.data());
    // (JᵀJ)⁻¹ assumes unit-variance residuals; without σ they have variance 2·cost/(N−P).
    if (!data.weighted()) c *= 2.0 * cost / static_cast<double>(r.n_points - r.n_free);
    r.covariance = c;
    for (int i = 0; i < n; ++i) r.standard_errors[i] = std::sqrt(c(i, i));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) r.correlation(i, j) = c(i, j) / std::sqrt(c(i, i) * c(j, j));
    r.covariance_ok = true;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (std::abs(r.correlation(i, j)) > 0.95)
                r.warnings.push_back(fmt::format(
                    "parameters {} and {} are strongly correlated (corr = {:.3f}): fix one (--free), reparameterise, "
                    "or add data that separates them",
                    r.free[i], r.free[j], r.correlation(i, j)));
}

void cross_validate(const DragData& data, const DragFitSetup& setup, const Model& base, const std::vector<double>& best,
                    DragFitResult& r) {
    const int k = setup.folds;
    const std::size_t n = data.size();
    if (k < 2) return;
    if (n < static_cast<std::size_t>(k) || n - (n + k - 1) / k <= base.free_index.size()) {
        r.warnings.push_back(fmt::format("cross-validation skipped: {} points are too few for {} folds with {} free "
                                         "parameters",
                                         n, k, base.free_index.size()));
        return;
    }
    double sum2 = 0;
    std::size_t count = 0;
    for (int f = 0; f < k; ++f) {
        std::vector<std::size_t> train, test;
        for (std::size_t i = 0; i < n; ++i) (static_cast<int>(i % k) == f ? test : train).push_back(i);
        std::vector<double> block = best;
        ceres::Problem problem;
        const auto summary = solve(data, setup, base, train, block, &problem);
        if (summary.termination_type != ceres::CONVERGENCE)
            r.warnings.push_back(fmt::format("cross-validation fold {} did not converge: {}", f + 1, summary.message));
        const auto v = full_values(base, block);
        for (std::size_t i : test) {
            const double e = (base.F_d(data.phi[i], data.re[i], v.data()) - data.F_d(i)) / data.F_d(i);
            sum2 += e * e;
            ++count;
        }
    }
    r.cv_folds = k;
    r.cv_rms_rel_error = std::sqrt(sum2 / static_cast<double>(count));
}

}  // namespace

DragFitResult fit_drag(const DragData& data, const DragFitSetup& setup) {
    validate_drag_data(data);
    const Model m = make_model(setup);
    DragFitResult r;
    r.weighted = data.weighted();
    r.n_points = static_cast<int>(data.size());
    r.n_free = static_cast<int>(m.free_index.size());
    if (r.n_points <= r.n_free)
        throw InputError(fmt::format("{}: {} points cannot determine {} free parameters (need more points than "
                                     "parameters)",
                                     data.source, r.n_points, r.n_free));
    for (const auto& p : setup.parameters) r.names.push_back(p.name);
    for (int i : m.free_index) r.free.push_back(setup.parameters[i].name);

    std::vector<double> block;
    for (int i : m.free_index) block.push_back(m.values[i]);
    std::vector<std::size_t> rows(data.size());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
    ceres::Problem problem;
    const auto summary = solve(data, setup, m, rows, block, &problem);
    if (summary.termination_type != ceres::CONVERGENCE)
        throw SolverError(fmt::format("the drag fit did not converge ({} after {} iterations): {}; try other initial "
                                      "values (--param NAME=VALUE), bounds, or fewer free parameters (--free)",
                                      ceres::TerminationTypeToString(summary.termination_type),
                                      summary.iterations.size(), summary.message));
    r.iterations = static_cast<int>(summary.iterations.size());
    r.free_values = block;
    r.values = full_values(m, block);

    double chi2 = 0, rss = 0, max_rel = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const double F = m.F_d(data.phi[i], data.re[i], r.values.data());
        r.model.push_back(F);
        const double y = data.F_d(i);
        const double rel = (F - y) / y;
        const double res = data.weighted() ? (F - y) / data.sigma_F_d(i) : rel;
        chi2 += res * res;
        rss += rel * rel;
        max_rel = std::max(max_rel, std::abs(rel));
    }
    const double n = r.n_points, p = r.n_free;
    r.cost = 0.5 * chi2;
    r.rms_rel_error = std::sqrt(rss / n);
    r.max_rel_error = max_rel;
    r.reduced_chi2 = chi2 / (n - p);
    if (data.weighted()) {
        r.aic = chi2 + 2 * p;
        r.bic = chi2 + p * std::log(n);
    } else {
        r.aic = n * std::log(rss / n) + 2 * p;
        r.bic = n * std::log(rss / n) + p * std::log(n);
    }
    compute_covariance(problem, block, summary.final_cost, data, r);
    if (data.weighted() && r.reduced_chi2 > 3.0)
        r.warnings.push_back(fmt::format(
            "reduced chi2 = {:.3g} >> 1: the form does not describe the data within their sigma; the standard errors "
            "assume it does (scaled by the residual variance they would be {:.2g} x larger)",
            r.reduced_chi2, std::sqrt(r.reduced_chi2)));
    for (std::size_t k = 0; k < m.free_index.size(); ++k) {
        const auto& par = setup.parameters[m.free_index[k]];
        const auto on = [&](double b) { return std::isfinite(b) && std::abs(block[k] - b) <= 1e-6 * std::max(1.0, std::abs(b)); };
        if (on(par.lower) || on(par.upper))
            r.warnings.push_back(fmt::format("parameter {} ended on its {} bound {}: the bound, not the data, sets it, "
                                             "and its standard error (which ignores bounds) is not meaningful",
                                             par.name, on(par.lower) ? "lower" : "upper",
                                             on(par.lower) ? par.lower : par.upper));
    }
    cross_validate(data, setup, m, block, r);
    return r;
}

drag::FittedLawSpec law_spec(const DragData& data, const DragFitSetup& setup, const DragFitResult& r) {
    drag::FittedLawSpec s;
    s.form = setup.form;
    s.expression = setup.expression;
    s.convention = setup.form == "expression" ? setup.convention : "F_d";
    s.names = r.names;
    s.values = r.values;
    s.free = r.free;
    if (r.covariance_ok)
        for (int i = 0; i < r.covariance.rows(); ++i)
            for (int j = 0; j < r.covariance.cols(); ++j) s.covariance.push_back(r.covariance(i, j));
    s.phi_min = *std::min_element(data.phi.begin(), data.phi.end());
    s.phi_max = *std::max_element(data.phi.begin(), data.phi.end());
    s.re_min = *std::min_element(data.re.begin(), data.re.end());
    s.re_max = *std::max_element(data.re.begin(), data.re.end());
    s.outside = setup.outside;
    s.span_phi = data.phi;
    s.span_re = data.re;
    s.source = data.source;
    s.target = data.target;
    s.n_points = r.n_points;
    s.rms_rel_error = r.rms_rel_error;
    s.max_rel_error = r.max_rel_error;
    s.cv_rms_rel_error = r.cv_rms_rel_error;
    s.reduced_chi2 = r.reduced_chi2;
    return s;
}

}  // namespace mlf::fitting
