// KTGF fits (fitting/ktgf_fit.hpp): synthetic Haff cooling curves with known e and noise must give
// e back within the reported uncertainty (and the uncertainty must be calibrated over many noise
// draws); prefactors of synthetic groups likewise; a fit to real DEM cooling output
// (dpm/granular_scenes.hpp) gives e_eff within 0.01 of the binary-collision e of the integrator;
// the closure file round-trips.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "closures/ktgf/closure_file.hpp"
#include "core/errors.hpp"
#include "dpm/granular_scenes.hpp"
#include "fitting/ktgf_fit.hpp"

using namespace mlf;
using namespace mlf::fitting;

namespace {

CoolingCurve synthetic_curve(double phi, double e, double theta0, double noise, std::uint64_t seed, int n = 60) {
    const double d = 1e-3;
    CoolingCurve c;
    c.solid_fraction = phi;
    c.diameter = d;
    const double inv_tau = dpm::haff_inverse_time(phi, d, theta0, e);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, noise);
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * i / (n - 1) / inv_tau;
        c.t.push_back(t);
        c.theta.push_back(dpm::haff_theta(t, theta0, inv_tau) * (1.0 + g(rng)));
    }
    return c;
}

}  // namespace

TEST(RestitutionFit, SyntheticHaffRecoversE) {
    const double e_true = 0.85;
    const RestitutionFitResult r = fit_restitution({synthetic_curve(0.1, e_true, 0.01, 0.03, 7)}, 0.95);
    std::printf("synthetic Haff: e = %.5f +- %.5f (true %.2f), Theta0 = %.6f +- %.6f, corr = %.3f, chi2_red = %.3f\n",
                r.e, r.e_se, e_true, r.theta0[0], r.theta0_se[0], r.correlation(0, 1), r.reduced_chi2);
    ASSERT_TRUE(r.covariance_ok);
    EXPECT_LT(std::fabs(r.e - e_true), 3.0 * r.e_se);
    EXPECT_GT(r.e_se, 0.0);
    EXPECT_LT(r.e_se, 0.02);
    EXPECT_NEAR(r.reduced_chi2, 0.03 * 0.03, 0.5 * 0.03 * 0.03) << "relative residual variance = noise²";
    EXPECT_EQ(r.correlation.rows(), 2);
}

// Calibration: over 40 noise draws the true e lies within 1σ in about 68% of the fits and
// within 2σ in about 95% (binomial limits for 40 draws: ≥ 50% and ≥ 85%).
TEST(RestitutionFit, UncertaintyIsCalibrated) {
    int in1 = 0, in2 = 0;
    const int draws = 40;
    for (int k = 0; k < draws; ++k) {
        const RestitutionFitResult r = fit_restitution(
            {synthetic_curve(0.05, 0.9, 0.01, 0.03, 100 + k), synthetic_curve(0.2, 0.9, 0.02, 0.03, 500 + k)}, 0.8);
        const double z = std::fabs(r.e - 0.9) / r.e_se;
        in1 += z < 1.0, in2 += z < 2.0;
    }
    std::printf("calibration: %d/%d within 1 sigma, %d/%d within 2 sigma\n", in1, draws, in2, draws);
    EXPECT_GE(in1, draws / 2);
    EXPECT_GE(in2, static_cast<int>(0.85 * draws));
}

TEST(RestitutionFit, BadInputIsRejected) {
    EXPECT_THROW(fit_restitution({}), InputError);
    CoolingCurve c = synthetic_curve(0.1, 0.9, 0.01, 0.0, 1, 5);
    c.theta[2] = -1.0;
    EXPECT_THROW(fit_restitution({c}), InputError);
}

TEST(PrefactorFit, WeightedSyntheticGroups) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<GroupPoint> pts;
    for (double phi : {0.1, 0.2, 0.3, 0.4}) {
        GroupPoint p;
        p.solid_fraction = phi;
        p.standard = viscosity_group_standard(phi, 0.9);
        p.sigma = 0.02 * 1.2 * p.standard;
        p.value = 1.2 * p.standard + p.sigma * g(rng);
        pts.push_back(p);
    }
    const PrefactorFitResult r = fit_prefactor("mu", pts);
    std::printf("synthetic c_mu = %.4f +- %.4f (true 1.2), chi2_red = %.3f\n", r.c, r.c_se, r.reduced_chi2);
    ASSERT_TRUE(r.covariance_ok);
    EXPECT_TRUE(r.weighted);
    EXPECT_LT(std::fabs(r.c - 1.2), 3.0 * r.c_se);
    // σ of a weighted mean of 4 points with 2 % each: 1.2 · 0.02/√4.
    EXPECT_NEAR(r.c_se, 1.2 * 0.02 / 2.0, 0.05 * 1.2 * 0.02 / 2.0);
}

TEST(PrefactorFit, StandardGroupsMatchClosures) {
    // p/(ε ρ Θ) = 1 + 2(1+e)ε g₀; at ε = 0.3, e = 0.9: g₀ = 2.4781, so 1 + 3.8·0.3·2.4781.
    EXPECT_NEAR(pressure_group_standard(0.3, 0.9), 1.0 + 3.8 * 0.3 * 0.85 / (0.7 * 0.7 * 0.7), 1e-12);
    EXPECT_NEAR(dissipation_group_standard(0.3, 0.9), 12 * 0.19 * 0.09 * 0.85 / 0.343 / std::sqrt(M_PI), 1e-12);
    // Dilute limit of the Gidaspow viscosity: 2 μ_dil/(1+e) with μ_dil = (5/96) √π ρ d √Θ.
    EXPECT_NEAR(viscosity_group_standard(1e-9, 0.9), 2.0 * 5.0 / 96.0 * std::sqrt(M_PI) / 1.9, 1e-6);
}

TEST(KtgfClosureFile, FittedValuesRoundTrip) {
    RestitutionFitResult e;
    e.e = 0.8931, e.e_se = 0.002;
    PrefactorFitResult p, mu, ga;
    p.c = 1.05, mu.c = 0.93, ga.c = 0.97;
    const auto f = fitted_closure_file(e, p, mu, ga, "test");
    const auto path = std::filesystem::temp_directory_path() / "mlf_test_ktgf_closures.toml";
    ktgf::write_ktgf_closure_file(path, f);
    const auto back = ktgf::read_ktgf_closure_file(path);
    EXPECT_DOUBLE_EQ(back.coefficients.e, 0.8931);
    EXPECT_DOUBLE_EQ(back.coefficients.c_p, 1.05);
    EXPECT_DOUBLE_EQ(back.coefficients.c_mu, 0.93);
    EXPECT_DOUBLE_EQ(back.coefficients.c_gamma, 0.97);
    EXPECT_DOUBLE_EQ(back.coefficients.c_lambda, 1.0);
    EXPECT_EQ(back.names.viscosity, "gidaspow");
    std::filesystem::remove(path);
}

// Real DEM output: the cooling scene at φ = 0.05 and 0.1 (N = 1000, input e = 0.9). The fitted
// e_eff must lie within 0.01 of the binary-collision e of the same integrator (the many-body
// effects the fit absorbs — velocity correlations, g₀ beyond Carnahan–Starling, contact duration —
// are small at these fractions).
TEST(RestitutionFit, RealCoolingCurves) {
    dpm::GranularMaterial m;
    m.e_n = 0.9;
    const double e_b = dpm::binary_restitution(m, 0.2);
    std::vector<CoolingCurve> curves;
    for (double phi : {0.05, 0.1}) {
        dpm::CoolingSettings s;
        s.solid_fraction = phi;
        s.samples = 40;
        const dpm::CoolingResult c = dpm::run_cooling(m, s);
        curves.push_back({phi, m.diameter, c.t, c.theta});
    }
    const RestitutionFitResult r = fit_restitution(curves, 0.8);
    std::printf("DEM cooling fit: e_eff = %.5f +- %.5f (binary %.5f, input %.2f), corr(e, Theta0_1) = %.3f, "
                "rms rel. error %.4f\n",
                r.e, r.e_se, e_b, m.e_n, r.correlation(0, 1), r.rms_rel_error);
    EXPECT_NEAR(r.e, e_b, 0.01);
    EXPECT_LT(r.rms_rel_error, 0.05);
}

// The viscosity group of the quickstart's KTGF stage (Lees–Edwards shear of 500 frictional
// spheres, e = 0.97, μ = 0.1; mean ± block-average σ of μ/(ρ_s d √Θ)), fitted by every viscosity
// form at e_eff = 0.859. A constant prefactor on Gidaspow's form leaves the dense branch (the
// measured group rises from 0.975 to 1.22 times it between ε_s = 0.1 and 0.4: χ²_red 19.6);
// Chialvo & Sundaresan's form, whose g diverges at a fitted jamming fraction, follows the dense
// branch (χ²_red 11.7; residuals +3.9, −2.5, −1.2, +0.6σ against Gidaspow's +5.8, +0.1, −2.2,
// −4.6σ: what is left is the dilute point, which lies below both forms) and must find a
// jamming fraction of frictional spheres: between random loose packing (0.55) and random close
// packing (0.64) within its standard error (fitted 0.62 ± 0.02).
TEST(ViscosityForms, ChialvoSundaresanFollowsTheDenseBranch) {
    const std::vector<GroupPoint> pts = {
        {0.1, 0.1165, 0.0024, 0}, {0.2, 0.2069, 0.0032, 0}, {0.3, 0.4107, 0.0060, 0}, {0.4, 0.9441, 0.0223, 0}};
    const auto fits = fit_viscosity_forms(pts, 0.859);
    const ViscosityFormFit *gid = nullptr, *cs = nullptr;
    for (const auto& f : fits) {
        std::printf("viscosity form %s: c = %.4f +- %.4f, phi_c = %.4f +- %.4f, reduced chi2 = %.3f\n", f.form.c_str(),
                    f.c, f.c_se, f.phi_c, f.phi_c_se, f.reduced_chi2);
        if (f.form == "gidaspow") gid = &f;
        if (f.form == "chialvo_sundaresan") cs = &f;
    }
    ASSERT_TRUE(gid && cs);
    EXPECT_GT(gid->reduced_chi2, 4.0);
    EXPECT_LT(cs->reduced_chi2, gid->reduced_chi2 / 1.5);
    EXPECT_GT(cs->phi_c + cs->phi_c_se, 0.55);
    EXPECT_LT(cs->phi_c - cs->phi_c_se, 0.64);
}

// Garzó–Dufty's viscosity at e = 1 is the elastic Enskog viscosity
// η₀[1/g + (16/5)ε + (64/25)(1 + 12/π)ε² g], η₀ = (5√π/96)ρ d √Θ; far from jamming Chialvo &
// Sundaresan's g is the set's g₀.
TEST(ViscosityForms, ChialvoSundaresanIsEnskogForElasticSpheres) {
    for (double eps : {0.05, 0.2, 0.4}) {
        const double g = ktgf::CarnahanStarling{}.g0(eps);
        const double eta0 = 5.0 * std::sqrt(M_PI) / 96.0;
        const double enskog = eta0 * (1.0 / g + 3.2 * eps + 64.0 / 25.0 * (1.0 + 12.0 / M_PI) * eps * eps * g);
        EXPECT_NEAR(ktgf::chialvo_sundaresan_viscosity(eps, g, 1.0, 1.0, 1.0, 1.0, 1e9), enskog, 1e-12 * enskog);
    }
    // The jamming term: g = g₀ + 0.58 ε²/(φ_c − ε)^{3/2}.
    const double eps = 0.4, g0 = ktgf::CarnahanStarling{}.g0(eps), g = g0 + 0.58 * 0.16 / std::pow(0.2, 1.5);
    EXPECT_NEAR(ktgf::chialvo_sundaresan_viscosity(eps, g0, 1.0, 1.0, 1.0, 1.0, 0.6),
                ktgf::chialvo_sundaresan_viscosity(eps, g, 1.0, 1.0, 1.0, 1.0, 1e9), 1e-12);
}
