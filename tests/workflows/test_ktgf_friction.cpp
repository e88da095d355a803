// Effective restitution of frictional spheres from the DEM (workflows/ktgf_friction_sweep.hpp, the
// cooling scenes and Haff fit of the "ktgf" stage) against Chialvo & Sundaresan (2013),
// e_eff = e − (3/2)μ exp(−3μ), evaluated at the head-on e of the integrator.
//
// Tolerance: three standard errors of a 3-seed mean. The seed-to-seed standard deviation of e_eff
// measured in docs/validation/ktgf_friction_sweep.csv (500 particles, φ = 0.1 and 0.2, 6 seeds,
// e = 0.9) is 0.0037 at μ = 0.1 and 0.0078 at μ = 0.3, so 3σ/√3 = 0.0064 and 0.0135.
// The long test compares every point of the sweep (e = 0.9 and 0.97, μ up to 0.5, 6 seeds) with the
// same 3-standard-error criterion (docs/validation/ktgf.md states where it holds).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "closures/ktgf/effective_restitution.hpp"
#include "workflows/ktgf_friction_sweep.hpp"

namespace mlf {
namespace {

void expect_chialvo_sundaresan(double e, double mu, int seeds, double tolerance) {
    FrictionSweepSettings s;
    s.seeds = seeds;
    const FrictionSweepPoint p = friction_sweep_point(e, mu, s);
    std::printf("e = %.2f, mu = %.2f: e_eff = %.4f +- %.4f (%d seeds), Chialvo-Sundaresan %.4f, difference %.4f, "
                "tolerance %.4f\n",
                e, mu, p.e_eff, p.e_eff_se, seeds, p.e_cs, p.e_eff - p.e_cs, tolerance);
    EXPECT_NEAR(p.e_eff, p.e_cs, tolerance);
    EXPECT_NEAR(p.e_cs, ktgf::effective_restitution_chialvo_sundaresan(p.e_binary, mu), 1e-15);
}

TEST(KtgfFriction, EffectiveRestitutionMatchesChialvoSundaresan) {
    expect_chialvo_sundaresan(0.9, 0.1, 3, 0.0064);
    expect_chialvo_sundaresan(0.9, 0.3, 3, 0.0135);
}

TEST(KtgfFriction, FormulasAtKnownPoints) {
    // Chialvo–Sundaresan at the quickstart's spheres: 0.97 − 0.15 e^{−0.3} = 0.85888.
    EXPECT_NEAR(ktgf::effective_restitution_chialvo_sundaresan(0.97, 0.1), 0.97 - 0.15 * std::exp(-0.3), 1e-15);
    EXPECT_NEAR(ktgf::effective_restitution_chialvo_sundaresan(0.97, 0.1), 0.85888, 5e-6);
    // Jenkins–Zhang: e − πμ/2 + 9μ²/2; both agree to O(μ²) up to 3/2 against π/2.
    EXPECT_NEAR(ktgf::effective_restitution_jenkins_zhang(0.9, 0.1), 0.9 - 0.05 * M_PI + 0.045, 1e-15);
    EXPECT_EQ(ktgf::effective_restitution_chialvo_sundaresan(0.9, 0.0), 0.9);
}

}  // namespace
}  // namespace mlf
