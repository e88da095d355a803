#pragma once
// The sparse elliptic solve of a pressure-correction scheme on a StaggeredGrid, shared by the dpm
// gas phase and the two-fluid model. For every cell c it solves the finite-volume equation
//
//     Σ_{faces f of c}  A_f K_f / δ_f · (p_c − p_nb(f)) = b_c
//
// where K_f is a face coefficient supplied by the caller (e.g. ε_f² Δt/(ε_f ρ + β_f Δt) for a
// variable-porosity projection), A_f the face area, δ_f the centre distance (h, or h/2 to a
// Dirichlet face) and p_nb the neighbour cell or the fixed face pressure of a pressure outlet.
// Walls and inlets are Neumann faces (the caller fixes the flux there) and contribute nothing.
// Along a periodic axis of `bc` the first and last cells are neighbours through the boundary face,
// with K of that face (the caller gives faces 0 and n the same K).
// The matrix is symmetric positive (semi-)definite: conjugate gradients with a diagonal
// preconditioner by default, BiCGSTAB on request, or a direct band Cholesky factorisation
// (core/grid/banded_cholesky.hpp) where the system is definite (some pressure outlet) and its
// bandwidth in the natural cell order is small (a pseudo-2D grid: nx); otherwise "direct" falls
// back to conjugate gradients. With no Dirichlet face the level of p is free: the right-hand side
// is made mean-free and the solution shifted to zero mean.
// A solve that does not reach the tolerance throws SolverError saying what to change.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/grid/banded_cholesky.hpp"
#include "core/grid/boundary.hpp"
#include "core/grid/staggered_grid.hpp"

namespace mlf::grid {

enum class LinearSolverKind { ConjugateGradient, BiCgStab, Direct };
LinearSolverKind linear_solver_from_string(const std::string& name);  // "cg" | "bicgstab" | "direct"

struct PressureSolverSettings {
    LinearSolverKind kind = LinearSolverKind::ConjugateGradient;
    double tolerance = 1e-10;  // relative residual |r|/|b|
    int max_iterations = 2000;
};

struct PressureSolveReport {
    int iterations = 0;
    double relative_residual = 0.0;
};

class PressureSolver {
public:
    PressureSolver(const StaggeredGrid& grid, PressureSolverSettings settings = {});

    // K: face coefficients (only components of active axes are read); dirichlet faces are the
    // pressure outlets of `bc` with their p_out. `p` holds the initial guess and receives the answer.
    PressureSolveReport solve(const FaceField& K, const CellField& rhs, const BoundaryConditions& bc, CellField& p);

    const PressureSolverSettings& settings() const { return settings_; }

private:
    // Factors the assembled band matrix_ and solves it for b into x.
    PressureSolveReport solve_direct(std::span<const double> b, std::span<double> x);
    StaggeredGrid grid_;
    PressureSolverSettings settings_;
    BandedCholesky matrix_, factor_;  // direct solves: the assembled band and its factor
    std::vector<double> work_;
};

}  // namespace mlf::grid
