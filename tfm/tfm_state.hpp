#pragma once
// The state of a two-fluid run on the shared staggered grid (core/grid): solids fraction ε_s,
// granular temperature Θ and gas pressure p at cell centres; interstitial gas and solids
// velocities on the faces (component a on the faces normal to a; y unused in pseudo-2D).
#include "core/grid/staggered_grid.hpp"

namespace mlf::tfm {

struct TfmState {
    double time = 0.0;        // s
    grid::CellField eps_s;    // solids volume fraction [-]
    grid::CellField theta;    // granular temperature [m²/s²]
    grid::CellField p;        // gas pressure [Pa] (hydrostatic part included)
    grid::FaceField u_g;      // interstitial gas velocity [m/s]
    grid::FaceField u_s;      // solids velocity [m/s]
};

}  // namespace mlf::tfm
