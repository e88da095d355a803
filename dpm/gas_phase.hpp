#pragma once
// The volume-averaged gas phase of CFD-DEM (Deen et al. 2006, eqs. 5–6, Model A of
// docs/physics/conventions.md §1) on the staggered grid of core/grid, for an incompressible gas (ρ_g
// constant, low Mach number):
//
//   ∂ε/∂t + ∇·(ε u) = 0
//   ε ρ_g (∂u/∂t + u·∇u) = −ε ∇p + μ_g ε ∇²u − (B u − S) + ε ρ_g g
//
// u is the interstitial velocity on the faces; B u − S is the particle drag sink of eq. 7, with
// B = Σ_i w_if γ_i / V_f and S = Σ_i w_if γ_i v_i / V_f assembled by dpm/coupling.hpp.
// (The momentum equation is written in its non-conservative form using the continuity equation;
// the viscous term keeps only ε μ ∇²u, the part that matters at bed Reynolds numbers.)
//
// Pressure correction (one projection per step, the drag treated implicitly):
//   u* = [ερ uⁿ/Δt − ερ (uⁿ·∇)uⁿ + εμ∇²uⁿ + ερg + S − ε∇pⁿ] / (ερ/Δt + B)
//   u  = u* − A ∇p',  A = ε/(ερ/Δt + B)
//   ∇·(ε A ∇p') = ∇·(ε u*) + (εⁿ⁺¹ − εⁿ)/Δt     (the last term switchable: continuity_ddt)
// solved by grid::PressureSolver; p = pⁿ + p'. Convection is first-order upwind; the step refuses
// to run (SolverError) when the convective Courant number exceeds 1.
#include <array>
#include <cstdint>
#include <string>

#include "core/grid/boundary.hpp"
#include "core/grid/pressure_solver.hpp"
#include "core/grid/staggered_grid.hpp"

namespace mlf {
class Hdf5File;
}

namespace mlf::dpm {

struct GasSettings {
    double density = 1.2;     // kg/m³ (air)
    double viscosity = 1.8e-5;  // Pa s
    double dt = 1e-4;         // s, Deen et al.'s (2006) gas step (Table 1)
    std::array<double, 3> gravity{0, 0, -9.81};
    bool continuity_ddt = true;  // keep ∂ε/∂t in the continuity equation
    bool convection = true;
    grid::PressureSolverSettings solver{};
};

class GasPhase {
public:
    GasPhase(grid::StaggeredGrid grid, grid::BoundaryConditions bc, GasSettings settings);

    const grid::StaggeredGrid& grid() const { return grid_; }
    const grid::BoundaryConditions& boundaries() const { return bc_; }
    // Inlet velocities and jets may change during a run (velocity sweeps); the face kinds may not.
    grid::BoundaryConditions& boundaries() { return bc_; }
    const GasSettings& settings() const { return settings_; }

    // Porosity: `eps` is εⁿ⁺¹ (set by the coupling before step()), eps_old εⁿ.
    grid::CellField eps, eps_old, p;
    grid::FaceField u;     // interstitial velocity, m/s
    grid::FaceField B, S;  // drag sink coefficients, kg/(m³ s) and kg/(m² s²)

    // True for faces whose velocity the momentum equation solves (interior + pressure outlets).
    bool solved(int axis, int index_along_axis) const;
    // Control-volume volume of a face (half cells on the boundary).
    double face_volume(int axis, int index_along_axis) const;

    // Sets the boundary-face velocities at time t (inlets: ε_f u_f = U_inlet).
    void apply_boundary_velocities(double t);
    // One step of Δt from t to t + Δt; returns the pressure-solve iterations.
    int step(double t);

    // Pressure gradient along `axis` at face (i, j, k) of a solved face.
    double pressure_gradient(int axis, int i, int j, int k) const;
    // Momentum sink the gas feels from the particles, integrated over the domain: Σ_f V_f (S − B u).
    double drag_momentum(int axis) const;
    // Max |u| Δt / h over the faces.
    double courant() const;

    // Checkpoints (dpm/checkpoint.cpp): ε, εⁿ, p, u and the inlet velocities.
    void save(Hdf5File& file, const std::string& group) const;
    void load(const Hdf5File& file, const std::string& group);

private:
    double explicit_terms(int axis, const std::array<int, 3>& f) const;
    double ghost_tangential(int axis, int normal_axis, int side, double value) const;
    double face_eps(int axis, const std::array<int, 3>& f) const;

    grid::StaggeredGrid grid_;
    grid::BoundaryConditions bc_;
    GasSettings settings_;
    grid::PressureSolver solver_;
    grid::FaceField A_;
    grid::CellField p_corr_;
};

}  // namespace mlf::dpm
