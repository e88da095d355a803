#pragma once
// Runs a tfm scene from a case file the way tfm/series.csv samples it, recording every accepted
// step and the pressure drop at every output time (the robustness tests).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/case_file.hpp"
#include "tfm/tfm_scene.hpp"

namespace mlf::tfm::testing {

inline TfmScene scene(const std::string& file) {
    CaseSchema schema;
    add_tfm_schema(schema);
    return tfm_scene_from_case(read_case(file, schema).root.table("tfm"));
}

// The pressure drop of tfm/series.csv: inlet-face pressure (extrapolated from the two bottom rows)
// minus the outlet pressure minus the gas head.
inline double pressure_drop(const TfmSolver& solver) {
    const auto& s = solver.settings();
    const double p_inlet = 1.5 * solver.row_pressure(0) - 0.5 * solver.row_pressure(1);
    return p_inlet - s.bc.face(2, 1).pressure - s.phases.rho_g * s.phases.gravity * s.grid.length(2);
}

struct SceneRun {
    std::vector<double> sample_dp;  // at every output time (what series.csv records)
    std::vector<double> dt;         // every accepted step
    double step_dp_min = 1e300;     // ΔP after every accepted step
    double mean_dp = 0.0;           // over the samples after t_mean
    double median_dt() const {
        std::vector<double> d = dt;
        std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
        return d[d.size() / 2];
    }
    double min_dt() const { return *std::min_element(dt.begin(), dt.end()); }
    double min_sample_dp() const { return *std::min_element(sample_dp.begin(), sample_dp.end()); }
};

inline SceneRun run_scene(const TfmScene& sc, double interval, double t_mean = 0.0) {
    TfmSolver solver(sc.settings);
    solver.set_state(initial_bed(sc.settings, sc.bed_height, sc.eps_bed, sc.settings.bc.face(2, 0).background_velocity > 0));
    SceneRun r;
    double sum = 0.0;
    int n = 0;
    const int samples = static_cast<int>(std::ceil(sc.end_time / interval - 1e-9));
    for (int j = 1; j <= samples; ++j) {
        solver.advance_to(std::min(sc.end_time, j * interval), [&](const TfmSolver& s) {
            r.dt.push_back(s.stats().last_dt);
            r.step_dp_min = std::min(r.step_dp_min, pressure_drop(s));
        });
        r.sample_dp.push_back(pressure_drop(solver));
        if (solver.state().time > t_mean) sum += r.sample_dp.back(), ++n;
    }
    r.mean_dp = n > 0 ? sum / n : 0.0;
    return r;
}

inline void record(const SceneRun& r) {
    ::testing::Test::RecordProperty("min_sample_dp_Pa", std::to_string(r.min_sample_dp()));
    ::testing::Test::RecordProperty("min_step_dp_Pa", std::to_string(r.step_dp_min));
    ::testing::Test::RecordProperty("min_dt_over_median", std::to_string(r.min_dt() / r.median_dt()));
    ::testing::Test::RecordProperty("median_dt_s", std::to_string(r.median_dt()));
    ::testing::Test::RecordProperty("steps", std::to_string(r.dt.size()));
}

}  // namespace mlf::tfm::testing
