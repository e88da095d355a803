#pragma once
// A scene gets no more model than it needs (docs/design.md §6). Before a pipeline runs, the
// stages downstream of the DPM are sized from the DPM scene, and every such choice is logged in
// the manifest with its reason and the case key that overrides it:
//   - the LBM campaign's (φ, Re) points are picked from the force-weighted density of the DPM scene
//     (where its drag impulse |F_drag| Δt lies, dpm/drag_coverage.hpp) when [lbm] does not give
//     `phi` / `re` itself: from a short first DPM pass with a stand-in law (a fluidised scene,
//     whose density an a-priori estimate cannot place), or from the a-priori range
//     (dpm::estimate_phi_re_range, a fixed bed); docs/workflows.md, "Sizing the LBM campaign";
//   - the TFM runs on the DPM's scene (box, gas grid, particles, gas, inflow, jets, drag law, end
//     time, restitution) for every [tfm] key the case does not set, so the levels are comparable.
// After the DPM has run, check_visited_range warns when its particles left the LBM table's range
// (the fitted law was then extrapolated there).
#include <filesystem>
#include <vector>

#include "core/case_binding.hpp"
#include "core/manifest.hpp"

namespace mlf {

// A force-weighted density in (φ, log10 Re): cells of uniform weight (a cell of zero width is a
// point), e.g. the bins of a DPM run's drag_coverage.csv.
struct ForceDensity {
    struct Cell {
        double phi_lo, phi_hi, log10re_lo, log10re_hi, weight;
    };
    std::vector<Cell> cells;
    double total() const;
    // The value below which `fraction` of the weight lies, of φ or of log10 Re; for log10 Re, of
    // the weight in the band phi_from <= φ < phi_to (weight spread uniformly over each cell).
    double phi_quantile(double fraction) const;
    double log10re_quantile(double fraction, double phi_from = -1e300, double phi_to = 1e300) const;
};
// Reads a drag_coverage.csv (columns phi_lo, phi_hi, log10re_lo, log10re_hi, impulse).
ForceDensity force_density_from_csv(const std::filesystem::path& file);

struct CampaignSizing {
    int phi_points = 4, re_points = 1;  // re_points: finite Re per φ (the top one and below it)
    double re_quantile = 0.98;          // Re top of each φ band: this force-weighted quantile
    double phi_tail = 0.02;             // φ from this quantile ...
    double phi_top = 0.999;             // ... to this one (the bed's packing)
    double phi_cap = 0.6, re_cap = 2000;
    double coverage_goal = 0.9;
};
struct SizedCampaign {
    std::vector<double> phi, re, re_limit;  // as the [lbm] keys (re includes the Stokes point 0)
    double coverage = 0;                    // predicted: the density's fraction inside the table's hull
    double re_quantile = 0, phi_tail = 0;   // the quantiles finally used
};
// Picks the points (widening the quantiles while the predicted coverage misses the goal).
SizedCampaign size_campaign(const ForceDensity& density, const CampaignSizing& rule);
// The fraction of the density inside the hull (closures/drag/drag_span.hpp) of the points
// φ[j] x {Re in re, Re <= re_limit[j]} ∪ {re_limit[j]}.
double predicted_coverage(const ForceDensity& density, const std::vector<double>& phi, const std::vector<double>& re,
                          const std::vector<double>& re_limit);

// The [workflow] keys that steer the sizing.
struct SceneSizingSettings {
    int lbm_phi_points = 4;
    int lbm_re_points = 1;
    double lbm_re_max = 300.0;
    std::string lbm_sizing = "auto";  // "auto" | "first_pass" | "estimate"
    double lbm_first_pass_s = 0.0;
    double lbm_coverage_goal = 0.9;
    double lbm_re_quantile = 0.98;
    double lbm_budget_s = 0.0;
    std::string tfm_scene = "dpm";  // "dpm" | "own"
};
void bind_scene_sizing_keys(TableBinding<SceneSizingSettings>& workflow);

// Checks, before anything is written, that what size_scenes would derive can be derived.
void check_scene_inputs(const Case& c);

// Adjusts the resolved case in place (before stage hashes are taken).
void size_scenes(Case& c, Manifest& manifest);

// After the dpm stage: compares the (φ, Re) range its particles visited with the LBM campaign's.
void check_visited_range(const Case& c, const std::filesystem::path& dpm_manifest, Manifest& manifest);

}  // namespace mlf
