#pragma once
// The "levels" stage: the verdict of the DPM against the TFM on the same scene, for the TFM with
// the fitted closures and with the standard ones (docs/workflows.md, "The verdict").
//
// Ensemble: the DPM scene again with seeds seed+1 … seed+seeds−1 (levels/dpm_seed_N/, no snapshots
// or checkpoints), and each TFM (fitted, standard) on two more grids (levels/tfm_<set>_<nx>x<nz>/):
// half and double the cell counts of the DPM's grid when both are even (ratio r = 2), else a third and
// three times when both divide by 3 (r = 3), else double and four times (r = 2) — nested with the DPM
// grid, so the TFM can start from its bed. Runs go `threads` at a
// time (each DPM run on one DEM thread).
//
// Metrics, every level with time counted from the jet opening (derived.dpm.jet_opening; the TFM's
// time 0), over the averaging window [average_start, end_time] of [dpm]:
//   bubble_diameter_t1/_t2  the largest bed bubble's own equivalent diameter (core/grid/bubbles.hpp:
//                           the jet channel cut off) at the sample nearest t1 = 0.1 s and t2 = 0.2 s,
//                           or t_end/2 and t_end when the scene ends before 0.2 s (levels.json says);
//   rise_velocity           least-squares slope of that bubble's centroid height over [t1, t2];
//   bed_expansion           mean bed height (twice the solids' mean height) over the window / its value
//                           at the jet opening, minus 1;
//   dp_mean, dp_std         pressure drop over the window;
//   eps_profile_rms         RMS over the rows holding solids of the time-averaged, width-averaged ε_s
//                           minus the DPM's (seed mean), on the DPM's rows;
//   theta_log_rms           RMS of ln(Θ_TFM/θ_DPM) over the DPM cells with time-mean ε_s > 0.05, the DPM's
//                           ensemble θ_e (dpm_theta_map) and the TFM's time-mean Θ mapped onto its grid.
// Uncertainty: DPM — the sample standard deviation over the seeds (for the two field metrics: the
// RMS of each seed about the seed mean); TFM — Richardson extrapolation over the three grids
// (richardson()) where it converges monotonically, the uncertainty of the DPM-grid value then being
// its distance from the extrapolated value; elsewhere the spread of the three grids, labelled.
// For each metric the closure set whose |TFM − DPM| is smaller is "closer"; the difference counts as
// resolved when it exceeds the combined TFM uncertainties of both sets.
//
// Writes levels/levels.json, levels/levels_table.csv (the report's table) and the runs' folders.
#include <filesystem>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "core/manifest.hpp"
#include "workflows/stages.hpp"

namespace mlf {

void add_levels_schema(CaseSchema& schema);
void run_levels_stage(const Case& c, Manifest& m, const RunOptions& o);

// Richardson extrapolation of f on three grids refined by a constant ratio r (f_coarse, f_medium,
// f_fine): converged when the differences shrink monotonically, 0 < R = (f_fine − f_medium) /
// (f_medium − f_coarse) < 1; then order p = −ln R / ln r and f_0 = f_fine + (f_fine − f_medium)/(r^p − 1).
struct Richardson {
    bool converged = false;
    std::string status;  // "monotone", "oscillatory" (R < 0), "divergent" (R >= 1), "grid-independent"
    double order = 0.0, extrapolated = 0.0;
};
Richardson richardson(double f_coarse, double f_medium, double f_fine, double ratio);

// The DPM's granular temperature on its own grid for the comparison (plots/levels_compare.py
// DPM_THETA_FIELD names the same field for the charts): today the time-averaged
// ensemble θ_e of averages.h5 (bin bias removed). The one place that reads it.
std::vector<double> dpm_theta_map(const std::filesystem::path& dpm_dir);

}  // namespace mlf
