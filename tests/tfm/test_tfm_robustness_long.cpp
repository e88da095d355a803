// The robustness checks of test_tfm_robustness.cpp on the full twin of OpenFOAM's fluidisedBed
// tutorial (cases/tfm_openfoam_fluidised_bed.toml: 30 x 200 cells) to 2 s: every sampled ΔP
// non-negative and no step below 1 % of the median. The time-mean ΔP over 1-2 s is checked
// against the bed weight (5 %) on the same bed with cold air (1.2 kg/m³, 1.8e-5 Pa s, 0.25 m/s):
// there the bed bubbles gently and the no-slip walls carry little of it, while the twin's hot gas
// (0.515 m/s) makes it slug wall to wall and the walls carry about 6 % of it through the solids
// viscosity (time-mean ΔP/W 0.943, half-window means 0.905 and 0.981; docs/benchmarks.md). A few
// minutes each.
#include <gtest/gtest.h>

#include "tests/tfm/robustness_run.hpp"

namespace mlf::tfm {
namespace {

double weight(const TfmScene& sc) {
    const auto& s = sc.settings;
    return sc.eps_bed * sc.bed_height * (s.phases.rho_s - s.phases.rho_g) * s.phases.gravity;
}

TEST(TfmRobustnessLong, OpenFoamTwinToTwoSeconds) {
    TfmScene sc = testing::scene("cases/tfm_openfoam_fluidised_bed.toml");
    sc.end_time = 2.0;
    const testing::SceneRun r = testing::run_scene(sc, 0.01, 1.0);
    testing::record(r);
    RecordProperty("mean_dp_over_weight_1_2s", std::to_string(r.mean_dp / weight(sc)));
    EXPECT_GE(r.min_sample_dp(), 0.0);
    EXPECT_GE(r.min_dt(), 0.01 * r.median_dt()) << "median " << r.median_dt();
}

TEST(TfmRobustnessLong, OpenFoamTwinWithColdAirCarriesTheBedWeight) {
    TfmScene sc = testing::scene("cases/tfm_openfoam_fluidised_bed.toml");
    sc.end_time = 2.0;
    sc.settings.phases.rho_g = 1.2;
    sc.settings.phases.mu_g = 1.8e-5;
    sc.background_velocity = sc.settings.bc.face(2, 0).background_velocity = 0.25;
    const testing::SceneRun r = testing::run_scene(sc, 0.01, 1.0);
    testing::record(r);
    RecordProperty("mean_dp_over_weight_1_2s", std::to_string(r.mean_dp / weight(sc)));
    EXPECT_GE(r.min_sample_dp(), 0.0);
    EXPECT_GE(r.min_dt(), 0.01 * r.median_dt()) << "median " << r.median_dt();
    EXPECT_NEAR(r.mean_dp / weight(sc), 1.0, 0.05);
}

}  // namespace
}  // namespace mlf::tfm
