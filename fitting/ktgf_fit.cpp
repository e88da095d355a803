#include "fitting/ktgf_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "closures/ktgf/dissipation_lun.hpp"
#include "closures/ktgf/g0_carnahan_starling.hpp"
#include "closures/ktgf/ktgf_set.hpp"
#include "closures/ktgf/shear_viscosity_gidaspow.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::fitting {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSqrtPi = 1.7724538509055160273;

double g0(double phi) { return ktgf::CarnahanStarling{}.g0(phi); }

// Haff's law, relative residual; A = 4 ε_s g₀/(d√π) so that 1/τ = A(1−e²)√Θ₀.
struct HaffResidual {
    double t, theta, A;
    template <class T>
    bool operator()(const T* e, const T* theta0, T* r) const {
        using std::sqrt;
        const T s = 1.0 + A * (1.0 - e[0] * e[0]) * sqrt(theta0[0]) * t;
        r[0] = (theta0[0] / (s * s) - theta) / theta;
        return true;
    }
};

struct ScaleResidual {
    double standard, value, scale;
    template <class T>
    bool operator()(const T* c, T* r) const {
        r[0] = (c[0] * standard - value) / scale;
        return true;
    }
};

ceres::Solver::Summary solve(ceres::Problem& problem) {
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = 200;
    options.function_tolerance = 1e-12;
    options.gradient_tolerance = 1e-12;
    options.parameter_tolerance = 1e-12;
    options.logging_type = ceres::SILENT;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (summary.termination_type != ceres::CONVERGENCE)
        throw SolverError(fmt::format("ktgf fit did not converge ({}); check the data or the initial values",
                                      summary.message));
    return summary;
}

// (JᵀJ)⁻¹ by DENSE_SVD over `blocks` (each of size 1), scaled by `scale`; correlations and the
// strong-correlation warnings. Returns false when the Jacobian is rank-deficient.
bool covariance(ceres::Problem& problem, const std::vector<double*>& blocks, double scale,
                const std::vector<std::string>& names, Eigen::MatrixXd& cov, Eigen::MatrixXd& corr,
                std::vector<std::string>& warnings) {
    ceres::Covariance::Options opt;
    opt.algorithm_type = ceres::DENSE_SVD;
    opt.min_reciprocal_condition_number = 1e-14;
    opt.num_threads = 1;
    ceres::Covariance c(opt);
    const int n = static_cast<int>(blocks.size());
    cov = Eigen::MatrixXd::Constant(n, n, kNaN);
    corr = Eigen::MatrixXd::Constant(n, n, kNaN);
    std::vector<std::pair<const double*, const double*>> pairs;
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) pairs.emplace_back(blocks[i], blocks[j]);
    if (!c.Compute(pairs, &problem)) {
        warnings.push_back("covariance unavailable: the Jacobian is rank-deficient; add data that constrains "
                           "every parameter");
        return false;
    }
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) {
            double v = 0;
            c.GetCovarianceBlock(blocks[i], blocks[j], &v);
            cov(i, j) = cov(j, i) = scale * v;
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) corr(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (std::abs(corr(i, j)) > 0.95)
                warnings.push_back(fmt::format("parameters {} and {} are strongly correlated (corr = {:.3f}): add "
                                               "curves over a longer time or fix one of them",
                                               names[i], names[j], corr(i, j)));
    return true;
}
}  // namespace

double pressure_group_standard(double phi, double e) { return 1.0 + 2.0 * (1.0 + e) * phi * g0(phi); }

double viscosity_group_standard(double phi, double e) {
    // μ_s ∝ ρ_s d √Θ: evaluate at ρ_s = d = Θ = 1.
    return ktgf::ShearViscosityGidaspow{}.mu_s(phi, g0(phi), 1.0, 1.0, 1.0, e);
}

double dissipation_group_standard(double phi, double e) {
    return 12.0 * (1.0 - e * e) * phi * phi * g0(phi) / kSqrtPi;
}

RestitutionFitResult fit_restitution(const std::vector<CoolingCurve>& curves, double e_initial) {
    if (curves.empty()) throw InputError("restitution fit: no cooling curve given");
    if (!(e_initial > 0.0) || !(e_initial < 1.0))
        throw InputError(fmt::format("restitution fit: initial e = {} must lie in (0, 1)", e_initial));
    RestitutionFitResult r;
    double e = e_initial;
    std::vector<double> th0(curves.size());
    ceres::Problem problem;
    r.names.push_back("e");
    for (std::size_t k = 0; k < curves.size(); ++k) {
        const CoolingCurve& c = curves[k];
        if (c.t.size() != c.theta.size() || c.t.size() < 3 || !(c.diameter > 0.0) || !(c.solid_fraction > 0.0))
            throw InputError(fmt::format("restitution fit: cooling curve {} needs >= 3 (t, Theta) points, a diameter "
                                         "and a solid fraction",
                                         k));
        th0[k] = c.theta.front();
        const double A = 4.0 * c.solid_fraction * g0(c.solid_fraction) / (c.diameter * kSqrtPi);
        for (std::size_t i = 0; i < c.t.size(); ++i) {
            if (!(c.theta[i] > 0.0)) throw InputError(fmt::format("restitution fit: curve {} has Theta <= 0", k));
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HaffResidual, 1, 1, 1>(
                                         new HaffResidual{c.t[i], c.theta[i], A}),
                                     nullptr, &e, &th0[k]);
        }
        problem.SetParameterLowerBound(&th0[k], 0, 1e-3 * th0[k]);
        r.names.push_back(fmt::format("theta0_{}", k + 1));
        r.n_points += static_cast<int>(c.t.size());
    }
    problem.SetParameterLowerBound(&e, 0, 0.0);
    problem.SetParameterUpperBound(&e, 0, 1.0);
    const ceres::Solver::Summary summary = solve(problem);
    r.iterations = static_cast<int>(summary.iterations.size());
    r.cost = summary.final_cost;
    r.n_free = 1 + static_cast<int>(curves.size());
    if (r.n_points <= r.n_free) throw InputError("restitution fit: fewer points than parameters");
    r.reduced_chi2 = 2.0 * r.cost / (r.n_points - r.n_free);
    r.rms_rel_error = std::sqrt(2.0 * r.cost / r.n_points);
    std::vector<double*> blocks{&e};
    for (double& v : th0) blocks.push_back(&v);
    // Relative residuals without σ: the residual variance 2·cost/(N−P) scales (JᵀJ)⁻¹.
    r.covariance_ok = covariance(problem, blocks, r.reduced_chi2, r.names, r.covariance, r.correlation, r.warnings);
    r.e = e;
    r.e_se = r.covariance_ok ? std::sqrt(r.covariance(0, 0)) : kNaN;
    r.theta0 = th0;
    for (std::size_t k = 0; k < th0.size(); ++k)
        r.theta0_se.push_back(r.covariance_ok ? std::sqrt(r.covariance(k + 1, k + 1)) : kNaN);
    if (e <= 1e-6 || e >= 1.0 - 1e-9)
        r.warnings.push_back(fmt::format("e = {} ended on its bound; the covariance ignores bounds", e));
    return r;
}

PrefactorFitResult fit_prefactor(const std::string& group, const std::vector<GroupPoint>& points) {
    if (points.empty()) throw InputError(fmt::format("prefactor fit of {}: no data point", group));
    PrefactorFitResult r;
    r.group = group;
    r.n_points = static_cast<int>(points.size());
    r.weighted = true;
    for (const auto& p : points) r.weighted = r.weighted && p.sigma > 0.0;
    double c = 1.0;
    ceres::Problem problem;
    for (const auto& p : points) {
        if (!(p.standard > 0.0) || !std::isfinite(p.value))
            throw InputError(fmt::format("prefactor fit of {}: bad point at solid fraction {}", group, p.solid_fraction));
        const double scale = r.weighted ? p.sigma : std::fabs(p.value);
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<ScaleResidual, 1, 1>(new ScaleResidual{p.standard, p.value, scale}),
            nullptr, &c);
    }
    const ceres::Solver::Summary summary = solve(problem);
    r.iterations = static_cast<int>(summary.iterations.size());
    r.cost = summary.final_cost;
    r.c = c;
    r.reduced_chi2 = r.n_points > 1 ? 2.0 * r.cost / (r.n_points - 1) : kNaN;
    Eigen::MatrixXd cov, corr;
    // With σ the covariance is used as is; without σ it is scaled by the residual variance.
    const double scale = r.weighted ? 1.0 : r.reduced_chi2;
    if (!r.weighted && r.n_points < 2) {
        r.warnings.push_back(fmt::format("{}: one point without sigma gives no uncertainty", group));
        r.c_se = kNaN;
        return r;
    }
    r.covariance_ok = covariance(problem, {&c}, scale, {"c_" + group}, cov, corr, r.warnings);
    r.c_se = r.covariance_ok ? std::sqrt(cov(0, 0)) : kNaN;
    if (r.weighted && r.n_points > 1 && r.reduced_chi2 > 4.0)
        r.warnings.push_back(fmt::format(
            "{}: reduced chi2 = {:.2f}: a constant prefactor does not describe the trend with solid fraction "
            "within the block-average errors",
            group, r.reduced_chi2));
    return r;
}

namespace {
struct ChialvoSundaresanResidual {
    double phi, g0, e, value, sigma;
    template <class T>
    bool operator()(const T* c, const T* phi_c, T* r) const {
        r[0] = (c[0] * ktgf::chialvo_sundaresan_viscosity(T(phi), T(g0), T(1.0), 1.0, 1.0, e, phi_c[0]) - value) / sigma;
        return true;
    }
};
}  // namespace

double ViscosityFormFit::group(double phi, double e) const {
    auto model = ktgf::ktgf_registries().viscosity.create(form);
    if (auto* cs = std::get_if<ktgf::ShearViscosityChialvoSundaresan>(&model)) cs->phi_c = phi_c;
    return c * std::visit([&](const auto& m) { return m.mu_s(phi, g0(phi), 1.0, 1.0, 1.0, e); }, model);
}

std::vector<ViscosityFormFit> fit_viscosity_forms(const std::vector<GroupPoint>& points, double e) {
    std::vector<ViscosityFormFit> out;
    double phi_max = 0.0;
    for (const auto& p : points) phi_max = std::max(phi_max, p.solid_fraction);
    for (const std::string& form : ktgf::ktgf_registries().viscosity.names()) {
        ViscosityFormFit f;
        f.form = form;
        f.n_points = static_cast<int>(points.size());
        if (form != "chialvo_sundaresan") {
            f.phi_c = kNaN, f.phi_c_se = kNaN;
            std::vector<GroupPoint> pts = points;
            for (auto& p : pts) {
                const auto model = ktgf::ktgf_registries().viscosity.create(form);
                p.standard = std::visit([&](const auto& m) { return m.mu_s(p.solid_fraction, g0(p.solid_fraction), 1.0, 1.0, 1.0, e); }, model);
            }
            const PrefactorFitResult r = fit_prefactor("mu_" + form, pts);
            f.c = r.c, f.c_se = r.c_se, f.reduced_chi2 = r.reduced_chi2, f.n_free = 1, f.warnings = r.warnings;
            out.push_back(f);
            continue;
        }
        double c = 1.0, phi_c = std::max(0.636, phi_max + 0.05);
        ceres::Problem problem;
        bool weighted = true;
        for (const auto& p : points) weighted = weighted && p.sigma > 0.0;
        for (const auto& p : points)
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ChialvoSundaresanResidual, 1, 1, 1>(
                                         new ChialvoSundaresanResidual{p.solid_fraction, g0(p.solid_fraction), e, p.value,
                                                                       weighted ? p.sigma : std::fabs(p.value)}),
                                     nullptr, &c, &phi_c);
        problem.SetParameterLowerBound(&phi_c, 0, phi_max + 0.02);
        problem.SetParameterUpperBound(&phi_c, 0, 0.74);
        problem.SetParameterLowerBound(&c, 0, 1e-3);
        const ceres::Solver::Summary summary = solve(problem);
        f.c = c, f.phi_c = phi_c, f.n_free = 2;
        const int dof = f.n_points - 2;
        f.reduced_chi2 = dof > 0 ? 2.0 * summary.final_cost / dof : kNaN;
        Eigen::MatrixXd cov, corr;
        const double scale = weighted ? 1.0 : (dof > 0 ? f.reduced_chi2 : kNaN);
        if (dof > 0 && covariance(problem, {&c, &phi_c}, scale, {"c_mu", "phi_c"}, cov, corr, f.warnings)) {
            f.c_se = std::sqrt(cov(0, 0)), f.phi_c_se = std::sqrt(cov(1, 1));
        } else {
            f.c_se = f.phi_c_se = kNaN;
        }
        if (phi_c <= phi_max + 0.02 + 1e-9 || phi_c >= 0.74 - 1e-9)
            f.warnings.push_back(fmt::format("mu_chialvo_sundaresan: phi_c = {:.4f} ended on its bound; the data do not "
                                             "fix the jamming fraction",
                                             phi_c));
        out.push_back(f);
    }
    return out;
}

ktgf::KtgfClosureFile fitted_closure_file(const RestitutionFitResult& e_fit, const PrefactorFitResult& p_fit,
                                          const PrefactorFitResult& mu_fit, const PrefactorFitResult& gamma_fit,
                                          const std::string& source) {
    ktgf::KtgfClosureFile f;  // default names: carnahan_starling, gidaspow, gidaspow, lun
    f.coefficients.e = e_fit.e;
    f.coefficients.c_p = p_fit.c;
    f.coefficients.c_mu = mu_fit.c;
    f.coefficients.c_gamma = gamma_fit.c;
    auto num = [](double v) { return fmt::format("{:.6g}", v); };
    f.meta["source"] = source;
    f.meta["e_stderr"] = num(e_fit.e_se);
    f.meta["e_reduced_chi2"] = num(e_fit.reduced_chi2);
    f.meta["c_p_stderr"] = num(p_fit.c_se);
    f.meta["c_mu_stderr"] = num(mu_fit.c_se);
    f.meta["c_gamma_stderr"] = num(gamma_fit.c_se);
    f.meta["c_p_reduced_chi2"] = num(p_fit.reduced_chi2);
    f.meta["c_mu_reduced_chi2"] = num(mu_fit.reduced_chi2);
    f.meta["c_gamma_reduced_chi2"] = num(gamma_fit.reduced_chi2);
    return f;
}

}  // namespace mlf::fitting

// ---- the fit half of the "ktgf" stage ----------------------------------------------------------

#include <map>

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/manifest.hpp"

namespace mlf::fitting {

namespace {
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

std::vector<CoolingCurve> read_cooling_curves(const Manifest& manifest, double diameter) {
    const CsvTable t = read_csv(manifest.path("cooling_curves.csv"));
    const auto phi = t.numbers("phi", "cooling_curves.csv"), time = t.numbers("t", "cooling_curves.csv"),
               theta = t.numbers("theta", "cooling_curves.csv");
    std::map<double, CoolingCurve> by_phi;
    for (std::size_t i = 0; i < phi.size(); ++i) {
        CoolingCurve& c = by_phi[phi[i]];
        c.solid_fraction = phi[i];
        c.diameter = diameter;
        c.t.push_back(time[i]);
        c.theta.push_back(theta[i]);
    }
    std::vector<CoolingCurve> out;
    for (auto& [k, c] : by_phi) out.push_back(std::move(c));
    return out;
}

struct GroupColumns {
    const char* name;
    const char* value;
    const char* sigma;
    double (*standard)(double, double);
};
constexpr GroupColumns kGroups[3] = {{"p", "p_group", "p_group_se", pressure_group_standard},
                                     {"mu", "mu_group", "mu_group_se", viscosity_group_standard},
                                     {"gamma", "gamma_group", "gamma_group_se", dissipation_group_standard}};

nlohmann::json prefactor_json(const PrefactorFitResult& r) {
    return {{"c", r.c},           {"stderr", finite_or_null(r.c_se)}, {"reduced_chi2", finite_or_null(r.reduced_chi2)},
            {"n", r.n_points},    {"weighted", r.weighted},           {"warnings", r.warnings}};
}
}  // namespace

KtgfFitStageResult run_ktgf_fit_stage(const KtgfFitSettings& settings, Manifest& manifest) {
    KtgfFitStageResult out;
    if (!(settings.diameter > 0.0)) throw InputError("ktgf fit: the particle diameter must be positive");
    const CsvTable shear = read_csv(manifest.path("shear_stats.csv"));
    const std::vector<CoolingCurve> curves = read_cooling_curves(manifest, settings.diameter);
    out.restitution = fit_restitution(curves, settings.e_input < 1.0 ? settings.e_input : 0.95);
    const double e = out.restitution.e;

    const auto phi = shear.numbers("phi", "shear_stats.csv");
    CsvTable groups;
    groups.columns = {"phi"};
    for (const auto& g : kGroups)
        for (const char* suffix : {"", "_se", "_std_input", "_std_eff", "_fit"})
            groups.columns.push_back(std::string(g.name) + suffix);
    std::vector<std::vector<double>> rows(phi.size());
    for (std::size_t i = 0; i < phi.size(); ++i) rows[i].push_back(phi[i]);
    PrefactorFitResult* fits[3] = {&out.pressure, &out.viscosity, &out.dissipation};
    for (int k = 0; k < 3; ++k) {
        const auto v = shear.numbers(kGroups[k].value, "shear_stats.csv");
        const auto se = shear.numbers(kGroups[k].sigma, "shear_stats.csv");
        std::vector<GroupPoint> pts;
        for (std::size_t i = 0; i < phi.size(); ++i) pts.push_back({phi[i], v[i], se[i], kGroups[k].standard(phi[i], e)});
        *fits[k] = fit_prefactor(kGroups[k].name, pts);
        for (std::size_t i = 0; i < phi.size(); ++i) {
            const double std_eff = kGroups[k].standard(phi[i], e);
            rows[i].insert(rows[i].end(), {v[i], se[i], kGroups[k].standard(phi[i], settings.e_input), std_eff,
                                           fits[k]->c * std_eff});
        }
    }
    {
        const auto v = shear.numbers("mu_group", "shear_stats.csv"), se = shear.numbers("mu_group_se", "shear_stats.csv");
        std::vector<GroupPoint> pts;
        for (std::size_t i = 0; i < phi.size(); ++i) pts.push_back({phi[i], v[i], se[i], 0.0});
        out.viscosity_forms = fit_viscosity_forms(pts, e);
        for (const auto& f : out.viscosity_forms) {
            groups.columns.push_back("mu_fit_" + f.form);
            for (std::size_t i = 0; i < phi.size(); ++i) rows[i].push_back(f.group(phi[i], e));
        }
    }
    const ViscosityFormFit* chosen = nullptr;
    for (const auto& f : out.viscosity_forms)
        if (f.form == settings.viscosity_form) chosen = &f;
    if (!chosen)
        throw InputError(fmt::format("ktgf fit: unknown viscosity_form '{}'; known: {}", settings.viscosity_form,
                                     join(ktgf::ktgf_registries().viscosity.names(), ", ")));
    for (const auto& r : rows) groups.add_row(r);
    write_csv(manifest.path("ktgf_groups.csv"), groups);
    manifest.add_file("ktgf_groups.csv", "measured KTGF groups against solid fraction, standard and fitted closures");

    CsvTable cool;
    cool.columns = {"phi", "t", "theta", "theta_fit"};
    for (std::size_t k = 0; k < curves.size(); ++k) {
        const CoolingCurve& c = curves[k];
        const double th0 = out.restitution.theta0[k];
        const double A = 4.0 * c.solid_fraction * g0(c.solid_fraction) / (c.diameter * kSqrtPi);
        for (std::size_t i = 0; i < c.t.size(); ++i) {
            const double s = 1.0 + A * (1.0 - e * e) * std::sqrt(th0) * c.t[i];
            cool.add_row({c.solid_fraction, c.t[i], c.theta[i], th0 / (s * s)});
        }
    }
    write_csv(manifest.path("ktgf_cooling_fit.csv"), cool);
    manifest.add_file("ktgf_cooling_fit.csv", "cooling curves and the fitted Haff law");

    auto file = fitted_closure_file(out.restitution, out.pressure, out.viscosity, out.dissipation,
                                    "mlf ktgf stage: DEM cooling and Lees-Edwards shear");
    file.names.viscosity = chosen->form;
    file.coefficients.c_mu = chosen->c;
    if (chosen->form == "chialvo_sundaresan") file.coefficients.phi_c = chosen->phi_c;
    file.meta["c_mu_stderr"] = fmt::format("{:.6g}", chosen->c_se);
    file.meta["c_mu_reduced_chi2"] = fmt::format("{:.6g}", chosen->reduced_chi2);
    if (settings.density > 0.0) {
        ktgf::KtgfFitRange range{1.0, 0.0, settings.diameter, settings.density, settings.e_input, settings.friction};
        for (const auto& c : curves) range.phi_min = std::min(range.phi_min, c.solid_fraction), range.phi_max = std::max(range.phi_max, c.solid_fraction);
        for (double p : phi) range.phi_min = std::min(range.phi_min, p), range.phi_max = std::max(range.phi_max, p);
        file.fitted_for = range;
    }
    ktgf::write_ktgf_closure_file(manifest.path(settings.out), file);
    manifest.add_file(settings.out, "fitted KTGF closure file for the TFM");

    nlohmann::json forms_json = nlohmann::json::object();
    for (const auto& f : out.viscosity_forms)
        forms_json[f.form] = {{"c", f.c},
                              {"stderr", finite_or_null(f.c_se)},
                              {"phi_c", finite_or_null(f.phi_c)},
                              {"phi_c_stderr", finite_or_null(f.phi_c_se)},
                              {"reduced_chi2", finite_or_null(f.reduced_chi2)},
                              {"free_parameters", f.n_free},
                              {"n", f.n_points},
                              {"warnings", f.warnings}};
    const RestitutionFitResult& r = out.restitution;
    nlohmann::json corr = nlohmann::json::object();
    for (std::size_t i = 0; i < r.names.size(); ++i)
        for (std::size_t j = 0; j < r.names.size(); ++j)
            corr[r.names[i]][r.names[j]] = finite_or_null(r.covariance_ok ? r.correlation(i, j) : kNaN);
    nlohmann::json j{{"e_input", settings.e_input},
                     {"e_binary", settings.e_binary},
                     {"e_eff", r.e},
                     {"e_eff_stderr", finite_or_null(r.e_se)},
                     {"theta0", r.theta0},
                     {"restitution_correlation", corr},
                     {"restitution_reduced_chi2", r.reduced_chi2},
                     {"restitution_rms_rel_error", r.rms_rel_error},
                     {"restitution_warnings", r.warnings},
                     {"c_p", prefactor_json(out.pressure)},
                     {"c_mu", prefactor_json(out.viscosity)},
                     {"viscosity_form", settings.viscosity_form},
                     {"viscosity_forms", forms_json},
                     {"c_gamma", prefactor_json(out.dissipation)},
                     {"closure_file", settings.out}};
    write_file_atomic(manifest.path("ktgf_fit.json"), j.dump(2) + "\n");
    manifest.add_file("ktgf_fit.json", "KTGF fit: e_eff, prefactors, uncertainties, correlations");
    const std::vector<const std::vector<std::string>*> all_warnings{&r.warnings, &out.pressure.warnings,
                                                                    &out.viscosity.warnings, &out.dissipation.warnings};
    for (const auto* f : all_warnings)
        for (const auto& w : *f) manifest.add_warning("ktgf fit: " + w);
    manifest.set_derived("ktgf_e_eff", r.e);
    manifest.set_derived("ktgf_e_eff_stderr", finite_or_null(r.e_se));
    manifest.set_derived("ktgf_c_p", out.pressure.c);
    manifest.set_derived("ktgf_c_mu", chosen->c);
    manifest.set_derived("ktgf_viscosity_form", chosen->form);
    for (const auto& f : out.viscosity_forms)
        spdlog::info("ktgf fit: viscosity form {}: c_mu = {:.4g} +- {:.2g}{}, reduced chi2 = {:.3g}", f.form, f.c, f.c_se,
                     std::isfinite(f.phi_c) ? fmt::format(", phi_c = {:.4f} +- {:.2g}", f.phi_c, f.phi_c_se) : std::string(),
                     f.reduced_chi2);
    manifest.set_derived("ktgf_c_gamma", out.dissipation.c);
    return out;
}

}  // namespace mlf::fitting
