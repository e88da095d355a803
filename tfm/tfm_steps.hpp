#pragma once
// The passes of one tfm step that produce the new state (internal to tfm/).
#include "core/grid/pressure_solver.hpp"
#include "tfm/step_work.hpp"

namespace mlf::tfm::detail {

// New velocities (interior and outlet faces) and gas pressure into `next` (next.p: guess in, answer
// out). With solve = false only the velocities from the pressure already in next.p (a prediction).
void pressure_correction(const TfmSettings& s, StepWork& w, grid::PressureSolver& solver, TfmState& next, bool solve);
// Solids continuity with TVD fluxes, then the implicit solids-pressure correction; writes
// next.eps_s and corrects next.u_s (and, to keep the mixture flux, next.u_g).
void solids_continuity(const TfmSettings& s, StepWork& w, double dt, const TfmState& old, TfmState& next);
// Granular temperature (PDE or algebraic) into next.theta.
void granular_energy(const TfmSettings& s, StepWork& w, double dt, const TfmState& old, TfmState& next);

}  // namespace mlf::tfm::detail
