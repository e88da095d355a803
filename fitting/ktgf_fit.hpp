#pragma once
// Ceres fits of KTGF closures to granular DEM statistics (docs/physics/tfm.md §5, "Extraction from DEM",
// "Ceres 2.1"), with the same uncertainty treatment as the drag fits (fitting/drag_fit.hpp):
// ceres::Covariance with DENSE_SVD, scaled by 2·cost/(N−P) when the data carry no σ, the
// correlation matrix, and a warning for |corr| > 0.95. A fit that does not end with
// CONVERGENCE throws SolverError.
//
//   effective restitution e_eff from homogeneous-cooling curves: one e shared by every curve and
//     one Θ₀ per curve in Haff's law Θ(t) = Θ₀/(1 + t/τ)², 1/τ = 4(1−e²)ε_s g₀ √Θ₀/(d√π)
//     (g₀ Carnahan–Starling); relative residuals (Θ_model − Θ)/Θ.
//   prefactors c of the dimensionless groups against ε_s, each measured group = c × standard:
//     pressure     p/(ε_s ρ_s Θ)      standard 1 + 2(1+e)ε_s g₀               (Lun 1984)
//     viscosity    μ/(ρ_s d √Θ)       standard Gidaspow μ_s/(ρ_s d √Θ)         (Gidaspow 1994)
//     dissipation  γ d/(ρ_s Θ^{3/2})  standard 12(1−e²)ε_s² g₀/√π              (Lun 1984)
//     residuals (c·s_i − y_i)/σ_i with the block-average σ_i of each point.
// The fitted e and prefactors go into a closure file (closures/ktgf/closure_file.hpp) whose model
// names are the standard set the prefactors are relative to.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "closures/ktgf/closure_file.hpp"

namespace mlf {
class Manifest;
}

namespace mlf::fitting {

struct CoolingCurve {
    double solid_fraction = 0;
    double diameter = 0;           // m
    std::vector<double> t, theta;  // s, m²/s²
};

struct RestitutionFitResult {
    double e = 0, e_se = 0;
    std::vector<double> theta0, theta0_se;  // one per curve
    std::vector<std::string> names;         // e, theta0_1, ...
    Eigen::MatrixXd covariance, correlation;
    bool covariance_ok = false;
    int n_points = 0, n_free = 0, iterations = 0;
    double cost = 0, reduced_chi2 = 0, rms_rel_error = 0;
    std::vector<std::string> warnings;
};

RestitutionFitResult fit_restitution(const std::vector<CoolingCurve>& curves, double e_initial = 0.9);

// Standard groups at solids fraction φ and restitution e.
double pressure_group_standard(double phi, double e);
double viscosity_group_standard(double phi, double e);
double dissipation_group_standard(double phi, double e);

struct GroupPoint {
    double solid_fraction = 0;
    double value = 0, sigma = 0;  // measured group and its standard error (0: unknown)
    double standard = 0;          // the standard closure's group at this point
};

struct PrefactorFitResult {
    std::string group;
    double c = 1, c_se = 0;
    bool weighted = false, covariance_ok = false;
    int n_points = 0, iterations = 0;
    double cost = 0, reduced_chi2 = 0;
    std::vector<std::string> warnings;
};

PrefactorFitResult fit_prefactor(const std::string& group, const std::vector<GroupPoint>& points);

// The viscosity group against every shear-viscosity form of the registry
// (closures/ktgf/ktgf_set.hpp): measured μ/(ρ_s d √Θ) = c × the form's group at e. For
// "chialvo_sundaresan" its jamming fraction φ_c is fitted too (bounded to [max ε_s + 0.02, 0.74]);
// for the others phi_c is NaN. Weighted by the block-average σ of each point.
struct ViscosityFormFit {
    std::string form;
    double c = 1, c_se = 0, phi_c = 0, phi_c_se = 0, reduced_chi2 = 0;
    int n_points = 0, n_free = 0;
    std::vector<std::string> warnings;
    double group(double phi, double e) const;  // the fitted c × form's group
};
std::vector<ViscosityFormFit> fit_viscosity_forms(const std::vector<GroupPoint>& points, double e);

// The closure file of a fit: standard model names, e = e_eff, c_p, c_mu, c_gamma (the others 1),
// and the standard errors and quality figures in [ktgf.meta].
ktgf::KtgfClosureFile fitted_closure_file(const RestitutionFitResult& e_fit, const PrefactorFitResult& p_fit,
                                          const PrefactorFitResult& mu_fit, const PrefactorFitResult& gamma_fit,
                                          const std::string& source);

// The fit half of the "ktgf" stage. Reads cooling_curves.csv and shear_stats.csv from the
// manifest's folder (written by dpm/granular_campaign.hpp, or by the user in the same columns),
// fits e_eff and the prefactors, and writes there: `out` (the closure file), ktgf_groups.csv
// (measured groups against ε_s with σ, the standard closures at the input e and at e_eff, the
// fitted ones), ktgf_cooling_fit.csv (Θ(t) and the fitted Haff curve) and ktgf_fit.json. The
// closure file records in [ktgf.fitted_for] the solids-fraction range of all fitted scenes and the
// particles (d, ρ, input e, μ) it was fitted for.
struct KtgfFitSettings {
    double e_input = 0.9;    // the spring–dashpot's input e (for the "standard" curves)
    double e_binary = 0.9;   // binary-collision e of the integrator (reported beside e_eff)
    double diameter = 0.0;   // m, of the cooling curves
    double density = 0.0;    // kg/m³ of the particles (recorded in [ktgf.fitted_for]; 0: no record)
    double friction = 0.0;   // their Coulomb μ (recorded in [ktgf.fitted_for])
    std::string viscosity_form = "gidaspow";  // the closure file's viscosity (fit_viscosity_forms)
    std::string out = "closures.toml";
};

struct KtgfFitStageResult {
    RestitutionFitResult restitution;
    PrefactorFitResult pressure, viscosity, dissipation;  // viscosity: against Gidaspow's
    std::vector<ViscosityFormFit> viscosity_forms;        // every form; the closure file uses settings' one
};

KtgfFitStageResult run_ktgf_fit_stage(const KtgfFitSettings& settings, Manifest& manifest);

}  // namespace mlf::fitting
