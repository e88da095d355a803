// Statistics against constructed exact cases: granular temperature of a known velocity
// distribution, the bin bias of a resolved shear and its correction, the two definitions, and
// bubble detection on a drawn porosity field.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "dem_fixture.hpp"
#include "dpm/statistics.hpp"

using namespace mlf;
using namespace mlf::dpm;

namespace {
Particles particles_with(int n, const std::function<void(int, double&, double&, double&, double&, double&, double&)>& f) {
    Particles p;
    const Species s = test::glass();
    for (int i = 0; i < n; ++i) {
        double x, y, z, u, v, w;
        f(i, x, y, z, u, v, w);
        p.add(s, 0, x, y, z, u, v, w);
    }
    return p;
}
}  // namespace

TEST(GranularTemperature, GaussianFluctuationsAboutAMeanFlow) {
    grid::StaggeredGrid g({2, 1, 2}, {0.01, 0.01, 0.01});
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.1);
    std::uniform_real_distribution<double> pos(0.0, 0.02);
    auto p = particles_with(20000, [&](int, double& x, double& y, double& z, double& u, double& v, double& w) {
        x = pos(rng), y = 0.005, z = pos(rng);
        u = 0.5 + noise(rng), v = noise(rng), w = -0.3 + noise(rng);
    });
    GranularTemperature t(g);
    t.sample(p);
    for (double th : t.ensemble(false)) EXPECT_NEAR(th / 0.01, 1.0, 0.05);
    for (double th : t.single_particle(false)) EXPECT_NEAR(th / 0.01, 1.0, 0.05);
}

TEST(GranularTemperature, ShearBinBiasIsRemoved) {
    // u_x = γ̇ z, no fluctuation: the raw θ is ⅓ (γ̇ Δ)²/12 in every interior cell, the corrected ≈ 0.
    const double gamma = 10.0, h = 0.01;
    grid::StaggeredGrid g({1, 1, 8}, {h, h, h});
    auto p = particles_with(8000, [&](int i, double& x, double& y, double& z, double& u, double& v, double& w) {
        x = 0.005, y = 0.005, z = (i + 0.5) * 0.08 / 8000.0;
        u = gamma * z, v = 0.0, w = 0.0;
    });
    GranularTemperature t(g);
    t.sample(p);
    const double expected = (gamma * h) * (gamma * h) / 36.0;
    const auto raw = t.ensemble(false), fixed = t.ensemble(true);
    for (int k = 1; k < 7; ++k) {
        EXPECT_NEAR(raw[k] / expected, 1.0, 0.01);
        EXPECT_LT(fixed[k], 0.01 * expected);
    }
}

TEST(GranularTemperature, EnsembleAndSingleParticleDefinitionsDiffer) {
    // One cell whose particles all move at +U in one sample and −U in the next: no fluctuation
    // about the instantaneous mean (θ_e = 0) but θ_s = U²/3 about the time mean.
    grid::StaggeredGrid g({1, 1, 1}, {0.01, 0.01, 0.01});
    GranularTemperature t(g);
    for (double U : {1.0, -1.0}) {
        auto p = particles_with(10, [&](int i, double& x, double& y, double& z, double& u, double& v, double& w) {
            x = 0.001 * (i + 0.5), y = 0.005, z = 0.005, u = 0.0, v = 0.0, w = U;
        });
        t.sample(p);
    }
    EXPECT_NEAR(t.ensemble(false)[0], 0.0, 1e-12);
    EXPECT_NEAR(t.single_particle(false)[0], 1.0 / 3.0, 1e-12);
}

// The instantaneous ensemble θ_e that the DPM writes beside the TFM's Θ (fields.h5 "theta_e"):
// a synthetic set whose cell means and fluctuations are known gives the exact value.
//   cell 0: 6 equal particles at ū ± a e_x, ū ± b e_y, ū ± c e_z → θ_e = (a² + b² + c²)/9;
//   cell 1: masses m₁, m₂ at v₁, v₂ along z → θ_e = m₁m₂(v₁ − v₂)²/(3(m₁ + m₂)²) (mass weighting);
//   cell 2: one particle → 0; cell 3: empty → NaN.
TEST(GranularTemperature, InstantaneousEnsembleThetaIsExact) {
    const double h = 0.01;
    grid::StaggeredGrid g({4, 1, 1}, {h, h, h});
    Particles p;
    const Species small = test::glass(1e-3), large = test::glass(2e-3);
    const double ux = 0.7, uy = -0.2, uz = 1.3, a = 0.05, b = 0.11, c = 0.02;
    const double dv[6][3] = {{a, 0, 0}, {-a, 0, 0}, {0, b, 0}, {0, -b, 0}, {0, 0, c}, {0, 0, -c}};
    for (int k = 0; k < 6; ++k)
        p.add(small, 0, 0.001 + 0.0015 * k, 0.005, 0.005, ux + dv[k][0], uy + dv[k][1], uz + dv[k][2]);
    const double v1 = 0.4, v2 = -0.1;
    p.add(small, 0, h + 0.003, 0.005, 0.005, 0.0, 0.0, v1);
    p.add(large, 1, h + 0.007, 0.005, 0.005, 0.0, 0.0, v2);
    p.add(small, 0, 2 * h + 0.005, 0.005, 0.005, 3.0, 1.0, -2.0);
    const std::vector<double> t = ensemble_theta(g, p);
    ASSERT_EQ(t.size(), 4u);
    EXPECT_NEAR(t[0], (a * a + b * b + c * c) / 9.0, 1e-15);
    const double m1 = small.mass(), m2 = large.mass();
    EXPECT_NEAR(t[1], m1 * m2 * (v1 - v2) * (v1 - v2) / (3.0 * (m1 + m2) * (m1 + m2)), 1e-14);
    EXPECT_EQ(t[2], 0.0);
    EXPECT_TRUE(std::isnan(t[3]));
    // The time-averaged field of the same sample is the same θ_e (theta_e_mean of averages.h5).
    GranularTemperature avg(g);
    avg.sample(p);
    const auto mean = avg.ensemble(false);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(mean[k], t[k]);
}
