#include "fitting/fit_stage.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/atomic_file.hpp"
#include "core/case_binding.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"
#include "closures/drag_law.hpp"

namespace mlf::fitting {

namespace {
// The [fit] table: every key bound to the member it fills (core/case_binding.hpp).
const TableBinding<FitSettings>& fit_binding() {
    using S = FitSettings;
    static const TableBinding<S> binding = [] {
        TableBinding<S> t("fit", "Ceres fit of a drag law to a drag table (mlf fit drag)");
        t.key("table", &S::table, "drag table to fit: CSV or HDF5 (phi, re, F_d or F_t, optional sigma)").required();
        t.key("form", &S::form, "built-in form: koch_hill_like, bvk_like, tenneti_like")
            .optional()
            .check([](const CaseValue& v) {
                const auto& s = std::get<std::string>(v);
                return drag::drag_form_by_name(s) ? std::string()
                                                  : fmt::format("unknown drag form '{}'{}", s,
                                                                did_you_mean(s, drag::drag_form_names()));
            });
        t.key("expression", &S::expression, "custom form: muparser expression in phi, re and the params").optional();
        t.key("convention", &S::convention, "what the expression returns").choices({"F_d", "F_t"});
        t.key("params", &S::params, "parameters NAME=VALUE[:LOWER:UPPER]");
        t.key("free", &S::free, "the fitted parameters (default: the form's default set)");
        t.key("target", &S::target, "fitted column").choices({"F_d", "F_t"});
        t.key("loss", &S::loss, "robust loss").choices({"none", "huber", "cauchy"});
        t.key("loss_scale", &S::loss_scale, "scale of the robust loss on the residual (0: 1 with sigma, 0.05 without)").min(0.0);
        t.key("folds", &S::folds, "k of the k-fold cross-validation (0: off)").min(0).max(1000);
        t.key("outside", &S::outside,
              "named law (mlf drag list) the fitted law joins outside the table's hull (closures/drag/fitted_drag.hpp)")
            .check([](const CaseValue& v) {
                const auto& s = std::get<std::string>(v);
                return drag_registry().contains(s) ? std::string()
                                                   : fmt::format("unknown drag law '{}'{}", s,
                                                                 did_you_mean(s, drag_registry().names()));
            });
        t.key("out", &S::out, "law file, relative to the run folder");
        return t;
    }();
    return binding;
}
}  // namespace

void add_fit_schema(CaseSchema& schema) { schema.add(fit_binding().spec()); }

FitSettings fit_settings_from_case(const CaseTable& c) {
    FitSettings s = fit_binding().read(c);
    if (s.form.empty() == s.expression.empty())
        throw InputError(fmt::format("{}: give exactly one of fit.form and fit.expression", c.path().empty() ? "[fit]" : c.path()));
    return s;
}

DragFitSetup make_fit_setup(const FitSettings& s) {
    DragFitSetup setup = make_fit_setup(s.form, s.expression, s.params, s.free, s.convention);
    if (s.loss != "none" && s.loss != "huber" && s.loss != "cauchy")
        throw InputError(fmt::format("loss '{}': use none, huber or cauchy", s.loss));
    setup.loss = s.loss;
    setup.loss_scale = s.loss_scale;
    setup.folds = s.folds;
    if (!s.outside.empty() && !drag_registry().contains(s.outside))
        throw InputError(fmt::format("unknown outer drag law '{}'{}; known: {}", s.outside,
                                     did_you_mean(s.outside, drag_registry().names()), join(drag_registry().names(), ", ")));
    setup.outside = s.outside;
    return setup;
}

namespace {
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json fit_result_json(const DragData& data, const DragFitSetup& setup, const DragFitResult& r) {
    nlohmann::json params = nlohmann::json::object(), errs = nlohmann::json::object(), corr = nlohmann::json::object();
    for (std::size_t i = 0; i < r.names.size(); ++i) params[r.names[i]] = r.values[i];
    for (std::size_t k = 0; k < r.free.size(); ++k) {
        errs[r.free[k]] = finite_or_null(r.standard_errors[k]);
        for (std::size_t j = 0; j < r.free.size(); ++j) corr[r.free[k]][r.free[j]] = finite_or_null(r.correlation(k, j));
    }
    nlohmann::json out{{"form", setup.form},
                       {"parameters", params},
                       {"stderr", errs},
                       {"free", r.free},
                       {"correlation", corr},
                       {"rms_rel_error", r.rms_rel_error},
                       {"max_rel_error", r.max_rel_error},
                       {"cv_rms_rel_error", finite_or_null(r.cv_rms_rel_error)},
                       {"cv_folds", r.cv_folds},
                       {"reduced_chi2", r.reduced_chi2},
                       {"aic", r.aic},
                       {"bic", r.bic},
                       {"n_points", r.n_points},
                       {"n_free", r.n_free},
                       {"weighted", r.weighted},
                       {"target", data.target},
                       {"loss", setup.loss},
                       {"iterations", r.iterations},
                       {"table", data.source},
                       {"warnings", r.warnings}};
    if (setup.form == "expression") {
        out["expression"] = setup.expression;
        out["convention"] = setup.convention;
    }
    return out;
}

std::string fit_parameter_table(const DragFitSetup& setup, const DragFitResult& r) {
    std::string md = "| parameter | value | std. error | rel. std. error | initial | bounds | free |\n"
                     "|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.names.size(); ++i) {
        const auto& p = setup.parameters[i];
        std::string se = "", rel = "";
        for (std::size_t k = 0; k < r.free.size(); ++k)
            if (r.free[k] == r.names[i] && std::isfinite(r.standard_errors[k])) {
                se = fmt::format("{:.4g}", r.standard_errors[k]);
                rel = fmt::format("{:.2f} %", 100.0 * r.standard_errors[k] / std::abs(r.values[i]));
            }
        const bool free = std::find(r.free.begin(), r.free.end(), r.names[i]) != r.free.end();
        std::string bounds = (std::isfinite(p.lower) || std::isfinite(p.upper))
                                 ? fmt::format("[{:g}, {:g}]", p.lower, p.upper)
                                 : std::string();
        md += fmt::format("| {} | {:.6g} | {} | {} | {:.6g} | {} | {} |\n", r.names[i], r.values[i], free ? se : "-",
                          free ? rel : "-", p.initial, bounds, free ? "yes" : "fixed");
    }
    return md;
}

std::string fit_summary_text(const DragData& data, const DragFitSetup& setup, const DragFitResult& r) {
    std::string t = fmt::format("fit of {} to {} ({} points, {}, {}{})\n", setup.form == "expression" ? setup.expression : setup.form,
                                data.source, r.n_points, data.target,
                                r.weighted ? "weighted by sigma" : "relative residuals (no sigma)",
                                setup.loss == "none" ? "" : ", " + setup.loss + " loss");
    t += fmt::format("{:<12} {:>14} {:>12} {:>8}\n", "parameter", "value", "std. error", "free");
    for (std::size_t i = 0; i < r.names.size(); ++i) {
        std::string se = "";
        bool free = false;
        for (std::size_t k = 0; k < r.free.size(); ++k)
            if (r.free[k] == r.names[i]) {
                free = true;
                se = fmt::format("{:.4g}", r.standard_errors[k]);
            }
        t += fmt::format("{:<12} {:>14.6g} {:>12} {:>8}\n", r.names[i], r.values[i], se, free ? "yes" : "fixed");
    }
    t += fmt::format("RMS rel. error {:.3f} %, max {:.3f} %, {}-fold CV RMS {:.3f} %\n", 100 * r.rms_rel_error,
                     100 * r.max_rel_error, r.cv_folds, 100 * r.cv_rms_rel_error);
    t += fmt::format("reduced chi2 {:.4g}, AIC {:.4g}, BIC {:.4g}, {} iterations\n", r.reduced_chi2, r.aic, r.bic,
                     r.iterations);
    if (r.free.size() > 1 && r.covariance_ok) {
        t += "correlation:\n";
        for (std::size_t i = 0; i < r.free.size(); ++i) {
            t += fmt::format("  {:<10}", r.free[i]);
            for (std::size_t j = 0; j < r.free.size(); ++j) t += fmt::format(" {:>7.3f}", r.correlation(i, j));
            t += "\n";
        }
    }
    for (const auto& w : r.warnings) t += "warning: " + w + "\n";
    return t;
}

std::string law_file_comment(const std::string& how, const DragData& data) {
    return fmt::format("drag law fitted by {}\non {} ({} points, target {}); use it as drag = \"fitted:THIS_FILE\"",
                       how, data.source, data.size(), data.target);
}

// A form with branches (koch_hill_like switches at φ = 0.4) moves them independently in a fit, so
// the fitted law can jump where they meet; a drag law that jumps makes a DPM or TFM bed respond
// discontinuously to a small change of porosity. Scans F_d for jumps of more than 1 %.
void warn_on_discontinuity(const std::filesystem::path& law_file, double re_max, Manifest& manifest) {
    const DragLaw law = make_drag_law("fitted:" + law_file.string());
    for (double re : {0.0, re_max}) {
        for (double phi = 0.01; phi < 0.64; phi += 0.001) {
            const double below = law.F_d(phi - 1e-7, re), above = law.F_d(phi + 1e-7, re);
            const double jump = (above - below) / below;
            if (std::abs(jump) > 0.01) {
                manifest.add_warning(fmt::format(
                    "fit: the fitted law is discontinuous at phi = {:.3f} (Re = {:.3g}): F_d jumps by {:+.1f} % where "
                    "the form's branches meet; use a single-expression form (bvk_like, tenneti_like) or do not free "
                    "one branch alone",
                    phi, re, 100 * jump));
                return;
            }
        }
    }
}

DragFitResult run_fit_stage(const FitSettings& s, Manifest& manifest) {
    const DragFitSetup setup = make_fit_setup(s);
    const DragData data = read_drag_table(s.table, s.target);
    const DragFitResult r = fit_drag(data, setup);
    write_fitted_law(manifest.path(s.out), law_spec(data, setup, r), law_file_comment("the [fit] stage of mlf run", data));
    manifest.add_file(s.out, "fitted drag law: use as fitted:" + manifest.path(s.out).string());
    write_file_atomic(manifest.path("fit_report.json"), fit_result_json(data, setup, r).dump(2) + "\n");
    manifest.add_file("fit_report.json", "fit parameters, standard errors, correlations and quality figures");
    write_file_atomic(manifest.path("fit_parameters.md"), fit_parameter_table(setup, r));
    manifest.add_file("fit_parameters.md", "parameter table (Markdown)");
    CsvTable res;
    res.columns = {"phi", "re", "F_d", "sigma_F_d", "F_d_model", "rel_error"};
    for (std::size_t i = 0; i < data.size(); ++i)
        res.add_row({data.phi[i], data.re[i], data.F_d(i), data.sigma_F_d(i), r.model[i],
                     (r.model[i] - data.F_d(i)) / data.F_d(i)});
    write_csv(manifest.path("fit_residuals.csv"), res);
    manifest.add_file("fit_residuals.csv", "data, fitted F_d and relative error per point");
    for (const auto& w : r.warnings) manifest.add_warning("fit: " + w);
    if (!setup.outside.empty())
        manifest.add_choice("fit.outside", setup.outside,
                            fmt::format("the fitted form holds inside the hull of the table's {} points in (phi, log10 Re); "
                                        "outside it the law joins {} over a C1 band of 0.05 in phi or half a decade in Re "
                                        "([fit] outside names another law)",
                                        data.size(), setup.outside));
    warn_on_discontinuity(manifest.path(s.out), *std::max_element(data.re.begin(), data.re.end()), manifest);
    manifest.set_derived("fit", {{"rms_rel_error", r.rms_rel_error},
                                 {"max_rel_error", r.max_rel_error},
                                 {"cv_rms_rel_error", finite_or_null(r.cv_rms_rel_error)},
                                 {"reduced_chi2", r.reduced_chi2},
                                 {"n_points", r.n_points},
                                 {"weighted", r.weighted},
                                 {"outside", setup.outside}});
    spdlog::info("fit: {} on {} points, RMS rel. error {:.3f} %, law written to {}", setup.form, r.n_points,
                 100 * r.rms_rel_error, manifest.path(s.out).string());
    manifest.save();
    return r;
}

}  // namespace mlf::fitting
