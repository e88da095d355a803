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
