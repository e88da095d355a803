// Validation of the CFD-DEM coupling on fluidisation physics (docs/physics/dpm.md §4): a packed bed of
// 1200 glass spheres (2.5 mm, 2526 kg/m³) in a 40 × 10 mm column with the Ergun drag law.
//   below U_mf: ΔP = H [150 (1−ε)² μ U/(ε³ d²) + 1.75 (1−ε) ρ U²/(ε³ d)] at the measured ε, ±10 %
//   above U_mf: ΔP = buoyant bed weight / area, ±3 %
//   U_mf: where the fixed-bed branch through the measured points meets the measured plateau,
//         against Ergun's U_mf at the measured ε (docs/physics/dpm.md §4: compare at the measured ε), ±10 %
// Softer springs than a production run (k_n = 2000 N/m; overlaps stay below 1 %) keep it short.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "cfd_fixture.hpp"
#include "core/constants.hpp"
#include "dpm/bed_builder.hpp"

using namespace mlf;
using namespace mlf::dpm;
using namespace mlf::dpm::test;

namespace {
constexpr double kD = 2.5e-3, kRhoS = 2526.0, kRhoG = 1.2, kMu = 1.8e-5;

double ergun_dp_per_length(double eps, double U) {
    return 150.0 * (1 - eps) * (1 - eps) * kMu * U / (eps * eps * eps * kD * kD) +
           1.75 * (1 - eps) * kRhoG * U * U / (eps * eps * eps * kD);
}

class PackedBed : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        CfdChoice c;
        c.contact.k_n = 2000.0;
        c.contact.e_n = 0.9;
        c.contact.friction = 0.1;
        // Frictionless walls: in a column 4 d deep, wall friction would carry part of the weight
        // (Janssen), and ΔP = weight/area holds only for the part the gas carries.
        c.contact.wall_friction = 0.0;
        c.inlet_velocity = 0.0;
        sim_ = make_cfd(c).release();
        LatticeFill fill;
        fill.lo = {0, 0, 0};
        fill.hi = {0.04, 0.01, 0.15};
        fill.count = 1200;
        fill.seed = 11;
        fill_lattice(sim_->dem(), fill);
        sim_->initialise();
        while (sim_->time() < 0.12) sim_->step();
    }
    static void TearDownTestSuite() { delete sim_; }

    // Runs `settle` seconds at U, then returns ΔP averaged over `average` seconds and, in
    // `momentum_rate`, the bed's mean rate of change of vertical momentum per area over the same
    // window, M Δv̄_z/(A T) (a slugging bed needs it: ⟨ΔP⟩ = W/A + M Δv̄_z/(A T) + wall support).
    static double mean_pressure_drop(double U, double settle, double average, double* momentum_rate = nullptr) {
        sim_->gas().boundaries().face(2, 0).background_velocity = U;
        const double t0 = sim_->time();
        while (sim_->time() < t0 + settle) sim_->step();
        const double p0 = momentum(sim_->dem().particles(), 2), ts = sim_->time();
        double sum = 0.0;
        long n = 0;
        while (sim_->time() < t0 + settle + average) {
            sim_->step();
            sum += sim_->pressure_drop();
            ++n;
        }
        const auto& g = sim_->gas().grid();
        if (momentum_rate)
            *momentum_rate = (momentum(sim_->dem().particles(), 2) - p0) / ((sim_->time() - ts) * g.length(0) * g.length(1));
        return sum / n;
    }
    static double measured_porosity() {
        const auto& g = sim_->gas().grid();
        const double vs = sim_->dem().particles().size() * kPi * kD * kD * kD / 6.0;
        return 1.0 - vs / (g.length(0) * g.length(1) * sim_->bed_height());
    }
    static CfdDem* sim_;
};
CfdDem* PackedBed::sim_ = nullptr;
}  // namespace

TEST_F(PackedBed, ErgunBelowAndBedWeightAboveMinimumFluidisation) {
    const double weight = sim_->bed_weight_per_area();
    const double us[2] = {0.4, 0.8};
    double dp[2], eps[2], H[2];
    for (int k = 0; k < 2; ++k) {
        dp[k] = mean_pressure_drop(us[k], 0.02, 0.02);
        eps[k] = measured_porosity();
        H[k] = sim_->bed_height();
        const double ergun = H[k] * ergun_dp_per_length(eps[k], us[k]);
        std::printf("U = %.2f m/s: dP = %.1f Pa, Ergun at eps = %.4f, H = %.4f m: %.1f Pa (%+.2f%%)\n", us[k], dp[k],
                    eps[k], H[k], ergun, 100 * (dp[k] / ergun - 1));
        EXPECT_NEAR(dp[k] / ergun, 1.0, 0.10);
    }
    // Fixed-bed branch a U + b U² through the two points; U_mf where it reaches the bed weight.
    const double det = us[0] * us[1] * us[1] - us[1] * us[0] * us[0];
    const double a = (dp[0] * us[1] * us[1] - dp[1] * us[0] * us[0]) / det;
    const double b = (us[0] * dp[1] - us[1] * dp[0]) / det;
    const double umf_sweep = (-a + std::sqrt(a * a + 4 * b * weight)) / (2 * b);
    // Ergun's own U_mf at the measured porosity: H Ergun(ε, U) = weight.
    const double e = eps[1], h = H[1];
    double lo = 0.0, hi = 10.0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (h * ergun_dp_per_length(e, mid) > weight ? hi : lo) = mid;
    }
    const double umf_ergun = 0.5 * (lo + hi);

    double rate = 0.0;
    const double dp_raw = mean_pressure_drop(2.0, 0.1, 0.3, &rate);
    const double dp_fluid = dp_raw - rate;
    std::printf("U = 2.00 m/s: <dP> = %.1f Pa, bed momentum rate %.1f Pa, gas-carried %.1f Pa; bed weight/area "
                "%.1f Pa (%+.2f%%)\n", dp_raw, rate, dp_fluid, weight, 100 * (dp_fluid / weight - 1));
    std::printf("U_mf: sweep %.3f m/s, Ergun at eps %.4f: %.3f m/s (%+.2f%%), Wen-Yu (docs/physics/dpm.md §4) 1.263 m/s "
                "(%+.2f%%)\n", umf_sweep, e, umf_ergun, 100 * (umf_sweep / umf_ergun - 1),
                100 * (umf_sweep / 1.263 - 1));
    EXPECT_NEAR(dp_fluid / weight, 1.0, 0.03);
    EXPECT_NEAR(umf_sweep / umf_ergun, 1.0, 0.10);
    std::printf("porosity floor hits: %ld, max overlap %.3f%% of d\n", sim_->coupling().floor_hits(),
                100 * sim_->dem().counters().max_overlap_fraction);
}
