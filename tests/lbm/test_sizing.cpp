// Sizing from physical input: box, exact phi, tau, Mach limit, errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "lbm/drag_point.hpp"

using namespace mlf::lbm;

TEST(Sizing, SimpleCubicBoxAndPhi) {
    DragPointSpec s;
    s.phi = 0.125;
    s.d = 16;
    const LatticeSizing z = size_drag_point(s);
    // L = d / chi with chi = (6 phi/pi)^(1/3) = 0.6204: 25.8 -> 26 cells.
    EXPECT_EQ(z.box, 26);
    EXPECT_NEAR(M_PI * std::pow(z.diameter, 3) / 6 / std::pow(z.box, 3), 0.125, 1e-12);
    EXPECT_NEAR(z.diameter, 16, 0.5);
    EXPECT_DOUBLE_EQ(z.tau, 1.5);
}

TEST(Sizing, TargetReKeepsMachBelowLimit) {
    DragPointSpec s;
    s.phi = 0.3;
    s.d = 16;
    s.re = 100;
    const LatticeSizing z = size_drag_point(s);
    EXPECT_LE(z.mach_estimate, s.mach_max * (1 + 1e-12));
    EXPECT_NEAR(z.u_target * z.diameter / z.nu, 100, 1e-9);
    EXPECT_GT(z.tau, 0.5);
    EXPECT_LT(z.tau, 1.5);
    // Low Re keeps the default tau (U_s = 0.5 nu/d is below the Mach limit).
    s.re = 0.5;
    EXPECT_DOUBLE_EQ(size_drag_point(s).tau, 1.5);
}

TEST(Sizing, BadInputNamesTheValue) {
    DragPointSpec s;
    s.phi = 0.6;  // above SC touching
    EXPECT_THROW(size_drag_point(s), mlf::InputError);
    s.phi = 0.2;
    s.d = 2;
    EXPECT_THROW(size_drag_point(s), mlf::InputError);
    s.d = 16;
    s.collision = "bgkk";
    EXPECT_THROW(size_drag_point(s), mlf::InputError);
    s.collision = "bgk";
    s.tau = 0.51;
    s.re = 1000;  // fixed tau, U_s above the Mach limit
    EXPECT_THROW(size_drag_point(s), mlf::InputError);
}

TEST(Sizing, RandomBox) {
    DragPointSpec s;
    s.kind = ArrayKind::Random;
    s.phi = 0.3;
    s.spheres = 20;
    s.d = 10;
    const LatticeSizing z = size_drag_point(s);
    EXPECT_EQ(z.spheres, 20);
    EXPECT_NEAR(z.spheres * M_PI * std::pow(z.diameter, 3) / 6 / std::pow(z.box, 3), 0.3, 1e-12);
}

// The resolution stable_resolution() names reaches the stable tau margin at the Mach limit (the
// box rounding moves the diameter by under one cell), and half of it does not.
TEST(Sizing, StableResolutionReachesTheTauMargin) {
    DragPointSpec s;
    s.kind = ArrayKind::Random;
    s.spheres = 8;
    s.phi = 0.5;
    s.re = 100;
    const double d = stable_resolution(s);
    EXPECT_NEAR(d, kStableTauMargin * 100 / (3 * s.mach_max * 0.5 * std::sqrt(1.0 / 3.0) / 3), 1e-9);
    s.d = std::ceil(d) + 1;
    EXPECT_GE(size_drag_point(s).tau - 0.5, kStableTauMargin);
    s.d = 0.5 * d;
    EXPECT_LT(size_drag_point(s).tau - 0.5, kStableTauMargin);
    s.re = 0;
    EXPECT_EQ(stable_resolution(s), 0.0);
}
