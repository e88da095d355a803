// D3Q19 lattice and collision operators: weights, moments, conservation, opposite pairs.
#include <gtest/gtest.h>

#include <cmath>

#include "lbm/collision.hpp"

using namespace mlf::lbm;

TEST(D3Q19, WeightsAndIsotropy) {
    double w = 0, cxx = 0, cxy = 0, cxxxx = 0, cxxyy = 0, cx = 0;
    for (int i = 0; i < kQ; ++i) {
        w += kW[i];
        cx += kW[i] * kCx[i];
        cxx += kW[i] * kCx[i] * kCx[i];
        cxy += kW[i] * kCx[i] * kCy[i];
        cxxxx += kW[i] * std::pow(kCx[i], 4);
        cxxyy += kW[i] * kCx[i] * kCx[i] * kCy[i] * kCy[i];
    }
    EXPECT_NEAR(w, 1.0, 1e-15);
    EXPECT_NEAR(cx, 0.0, 1e-15);
    EXPECT_NEAR(cxx, kCs2, 1e-15);
    EXPECT_NEAR(cxy, 0.0, 1e-15);
    EXPECT_NEAR(cxxxx, 3 * kCs2 * kCs2, 1e-15);  // fourth-order isotropy
    EXPECT_NEAR(cxxyy, kCs2 * kCs2, 1e-15);
}

TEST(D3Q19, OppositePairs) {
    for (int i = 0; i < kQ; ++i) {
        const int o = opposite(i);
        EXPECT_EQ(kCx[o], -kCx[i]);
        EXPECT_EQ(kCy[o], -kCy[i]);
        EXPECT_EQ(kCz[o], -kCz[i]);
        EXPECT_EQ(opposite(o), i);
    }
}

TEST(D3Q19, EquilibriumMoments) {
    const double rho = 1.03, u[3] = {0.02, -0.01, 0.005};
    double m0 = 0, m1[3] = {0, 0, 0}, pxy = 0, pxx = 0;
    for (int i = 0; i < kQ; ++i) {
        const double f = equilibrium(i, rho, u[0], u[1], u[2]);
        m0 += f;
        m1[0] += f * kCx[i];
        m1[1] += f * kCy[i];
        m1[2] += f * kCz[i];
        pxy += f * kCx[i] * kCy[i];
        pxx += f * kCx[i] * kCx[i];
    }
    EXPECT_NEAR(m0, rho, 1e-14);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m1[k], rho * u[k], 1e-14);
    EXPECT_NEAR(pxy, rho * u[0] * u[1], 1e-14);
    EXPECT_NEAR(pxx, rho * (kCs2 + u[0] * u[0]), 1e-14);
}

// Every operator conserves mass and adds exactly g to the momentum (Guo forcing, half-force velocity).
class CollisionConservation : public ::testing::TestWithParam<std::string> {};

TEST_P(CollisionConservation, MassAndMomentum) {
    const CollisionModel model = make_collision(GetParam(), {0.8, 3.0 / 16.0});
    double f[kQ];
    for (int i = 0; i < kQ; ++i) f[i] = equilibrium(i, 1.01, 0.03, 0.01, -0.02) * (1.0 + 0.01 * std::sin(i));
    double rho0 = 0, j0[3] = {0, 0, 0};
    for (int i = 0; i < kQ; ++i) {
        rho0 += f[i];
        j0[0] += f[i] * kCx[i];
        j0[1] += f[i] * kCy[i];
        j0[2] += f[i] * kCz[i];
    }
    const double g[3] = {1e-4, -2e-4, 3e-5};
    std::visit([&](const auto& op) { op.collide(f, g[0], g[1], g[2]); }, model);
    double rho1 = 0, j1[3] = {0, 0, 0};
    for (int i = 0; i < kQ; ++i) {
        rho1 += f[i];
        j1[0] += f[i] * kCx[i];
        j1[1] += f[i] * kCy[i];
        j1[2] += f[i] * kCz[i];
    }
    EXPECT_NEAR(rho1, rho0, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(j1[k], j0[k] + g[k], 1e-15);
}

// At equilibrium with no force, collision leaves f unchanged.
TEST_P(CollisionConservation, EquilibriumIsFixedPoint) {
    const CollisionModel model = make_collision(GetParam(), {1.3, 0.25});
    double f[kQ], f0[kQ];
    for (int i = 0; i < kQ; ++i) f0[i] = f[i] = equilibrium(i, 0.99, -0.02, 0.04, 0.01);
    std::visit([&](const auto& op) { op.collide(f, 0, 0, 0); }, model);
    for (int i = 0; i < kQ; ++i) EXPECT_NEAR(f[i], f0[i], 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Operators, CollisionConservation, ::testing::Values("trt", "bgk", "mrt"));

TEST(CollisionRegistry, NamesAndErrors) {
    EXPECT_TRUE(collision_registry().contains("trt"));
    EXPECT_TRUE(collision_registry().contains("bgk"));
    EXPECT_TRUE(collision_registry().contains("mrt"));
    EXPECT_THROW(make_collision("trtt", {}), mlf::InputError);
    EXPECT_THROW(make_collision("bgk", {0.5, 0.1}), mlf::InputError);
    const auto trt = std::get<Trt>(make_collision("trt", {0.9, 3.0 / 16.0}));
    // Lambda = (1/w+ - 1/2)(1/w- - 1/2)
    EXPECT_NEAR((1 / trt.omega_plus() - 0.5) * (1 / trt.omega_minus() - 0.5), 3.0 / 16.0, 1e-14);
}
