#pragma once
// A scene gets no more model than it needs (docs/design.md §6). Before a pipeline runs, the
// stages downstream of the DPM are sized from the DPM scene, and every such choice is logged in
// the manifest with its reason and the case key that overrides it:
//   - the LBM campaign covers the (φ, Re) range the DPM scene will visit (dpm::estimate_phi_re_range)
//     when [lbm] does not give `phi` / `re` itself, capped at what the LBM resolves;
//   - the TFM runs on the DPM's scene (box, gas grid, particles, gas, inflow, jets, drag law, end
//     time, restitution) for every [tfm] key the case does not set, so the levels are comparable.
// After the DPM has run, check_visited_range warns when its particles left the LBM table's range
// (the fitted law was then extrapolated there).
#include <filesystem>

#include "core/case_file.hpp"
#include "core/manifest.hpp"

namespace mlf {

// The [workflow] keys that steer the sizing.
void add_scene_sizing_schema(TableSpec& workflow);

// Checks, before anything is written, that what size_scenes would derive can be derived.
void check_scene_inputs(const Case& c);

// Adjusts the resolved case in place (before stage hashes are taken).
void size_scenes(Case& c, Manifest& manifest);

// After the dpm stage: compares the (φ, Re) range its particles visited with the LBM campaign's.
void check_visited_range(const Case& c, const std::filesystem::path& dpm_manifest, Manifest& manifest);

}  // namespace mlf
