// Validation of the LBM drag on simple cubic arrays in Stokes flow (REFERENCE.md §3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/drag_point.hpp"

using namespace mlf::lbm;

namespace {
// Zick & Homsy 1982, Table 2, SC column: K = F_t.
double zick_homsy(double phi) {
    if (phi == 0.027) return 2.008;
    if (phi == 0.064) return 2.810;
    if (phi == 0.125) return 4.292;
    if (phi == 0.216) return 7.442;
    if (phi == 0.343) return 15.4;
    if (phi == 0.45) return 28.1;
    return NAN;
}

DragPointSpec sc(double phi, double d, const std::string& collision = "trt", const std::string& boundary = "bouzidi") {
    DragPointSpec s;
    s.kind = ArrayKind::SimpleCubic;
    s.phi = phi;
    s.d = d;
    s.collision = collision;
    s.boundary = boundary;
    return s;
}
}  // namespace

TEST(LbmValidation, ZickHomsySimpleCubic) {
    for (double phi : {0.125, 0.343, 0.45}) {
        const DragResult r = run_drag_point(sc(phi, 16));
        const double ref = zick_homsy(phi);
        const double err = r.F_t / ref - 1;
        std::printf("SC phi=%.3f d=16: F_t=%.5f Z&H=%.3f err=%+.3f%% steps=%ld wall=%.1fs\n", phi, r.F_t, ref, 100 * err,
                    r.steps, r.wall_s);
        ASSERT_TRUE(r.converged);
        EXPECT_LT(std::abs(err), phi <= 0.343 ? 0.01 : 0.02) << "phi = " << phi;
    }
}
