// Robustness of the two-fluid model on the scenes where it used to misbehave: the TFM stage of the
// quickstart (a jet that opens and closes) and the twin of OpenFOAM's fluidisedBed tutorial (a
// bubbling bed with packed zones), the latter on a coarser grid. Every sampled pressure drop (what
// tfm/series.csv records) must be non-negative, and no step may fall below 1 % of the median step
// (no sliver steps, no collapse of the step controller). The instant a jet closes, the
// incompressible gas takes a pressure impulse in the next step; the tests record the smallest
// per-step ΔP too (docs/validation/tfm.md explains it). tests/tfm/test_tfm_robustness_long.cpp
// runs the full twin.
#include <gtest/gtest.h>

#include "tests/tfm/robustness_run.hpp"

namespace mlf::tfm {
namespace {

using testing::run_scene;
using testing::scene;
using testing::SceneRun;

TEST(TfmRobustness, QuickstartJetSceneKeepsPressureDropAndStep) {
    // Samples every 5 ms as well as every 10 ms: more output times, more chances for a sliver.
    for (double interval : {0.01, 0.005}) {
        const SceneRun r = run_scene(scene("tests/tfm/quickstart_tfm_scene.toml"), interval);
        testing::record(r);
        EXPECT_GE(r.min_sample_dp(), 0.0) << "interval " << interval;
        EXPECT_GE(r.min_dt(), 0.01 * r.median_dt()) << "interval " << interval << ", median " << r.median_dt();
    }
}

TEST(TfmRobustness, OpenFoamTwinCoarseKeepsPressureDropAndStep) {
    TfmScene sc = scene("tests/tfm/openfoam_twin_reduced.toml");
    const SceneRun r = run_scene(sc, 0.002, 0.1);
    testing::record(r);
    EXPECT_GE(r.min_sample_dp(), 0.0);
    EXPECT_GE(r.min_dt(), 0.01 * r.median_dt()) << "median " << r.median_dt();
    // The step is set by the flow (Courant number, dt_max), not by Θ relaxing in packed cells:
    // the median step is at least half of dt_max (the Courant limit of this bed is larger).
    EXPECT_GE(r.median_dt(), 0.5 * sc.settings.numerics.dt_max);
    // The bed weight (solids minus buoyancy, per area) is what the gas carries on average.
    const auto& s = sc.settings;
    const double W = sc.eps_bed * sc.bed_height * (s.phases.rho_s - s.phases.rho_g) * s.phases.gravity;
    RecordProperty("mean_dp_over_weight", std::to_string(r.mean_dp / W));
    EXPECT_NEAR(r.mean_dp / W, 1.0, 0.05);
}

}  // namespace
}  // namespace mlf::tfm
