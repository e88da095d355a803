// The robustness checks of test_tfm_robustness.cpp on the full twin of OpenFOAM's fluidisedBed
// tutorial (cases/tfm_openfoam_fluidised_bed.toml: 30 x 200 cells) to 2 s: every sampled ΔP
// non-negative, no step below 1 % of the median, and the time-mean ΔP over 1-2 s within 5 % of the
// bed weight. A few minutes.
#include <gtest/gtest.h>

#include "tests/tfm/robustness_run.hpp"

namespace mlf::tfm {
namespace {

TEST(TfmRobustnessLong, OpenFoamTwinToTwoSeconds) {
    TfmScene sc = testing::scene("cases/tfm_openfoam_fluidised_bed.toml");
    sc.end_time = 2.0;
    const testing::SceneRun r = testing::run_scene(sc, 0.01, 1.0);
    testing::record(r);
    EXPECT_GE(r.min_sample_dp(), 0.0);
    EXPECT_GE(r.min_dt(), 0.01 * r.median_dt()) << "median " << r.median_dt();
    const auto& s = sc.settings;
    const double W = sc.eps_bed * sc.bed_height * (s.phases.rho_s - s.phases.rho_g) * s.phases.gravity;
    RecordProperty("mean_dp_over_weight_1_2s", std::to_string(r.mean_dp / W));
    EXPECT_NEAR(r.mean_dp / W, 1.0, 0.05);
}

}  // namespace
}  // namespace mlf::tfm
