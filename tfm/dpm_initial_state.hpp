#pragma once
// A TFM start from the DPM's bed at the moment its jet opens ([tfm] initial_state = "@dpm" in a
// pipeline, or the path of a DPM run's jet_state.h5).
//
// jet_state.h5 (written by the DPM, dpm/dpm_scene.hpp): root attributes time_s (DPM time of the
// moment), box_m (W, D, H), cells (n_x, n_y, n_z); datasets eps_s [n_z][n_y][n_x], u_s
// [n_z][n_y][n_x][3] (mass-weighted cell mean, m/s) and theta [n_z][n_y][n_x] (the ensemble θ_e
// of that moment, m²/s², dpm/statistics.hpp), on the DPM's gas grid.
//
// Mapping onto the TFM grid (x–z, one cell through the depth): the DPM fields are averaged over y,
// then each TFM cell takes the overlap-weighted mean of the DPM cells it covers — ε_s by volume,
// u_s and θ by solids volume (ε_s-weighted), so the solids mass and momentum are carried over
// exactly. The box must be the TFM's (to 1e-9 relative), and the grids nested along x and z (one
// cell count a whole multiple of the other), so that no DPM cell is split between two TFM cells;
// otherwise InputError (exit 2) naming both. The solids velocity on a face is the solids-weighted
// mean of its two cells (zero on the walls and the distributor). Θ is floored at theta_floor
// (a settled bed's θ_e is at the level of the sampling noise of a few particles per cell; the
// floor keeps the TFM's relative-Θ step limit from collapsing dt on it); cells without solids take
// theta_initial. Pressure and gas velocity as tfm::initial_state (a fluidised start). TFM time 0 is
// the moment of the file.
#include <filesystem>

#include "tfm/tfm_solver.hpp"

namespace mlf::tfm {

inline constexpr double kDpmThetaFloor = 1e-6;  // m²/s², (1 mm/s)²

struct DpmStart {
    TfmState state;
    double dpm_time = 0.0;  // s, the DPM time of the moment (the TFM's time 0)
};

DpmStart state_from_dpm(const TfmSettings& settings, const std::filesystem::path& jet_state,
                        double theta_floor = kDpmThetaFloor);

}  // namespace mlf::tfm
