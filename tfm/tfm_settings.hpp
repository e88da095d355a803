#pragma once
// Everything a two-fluid run needs, in SI units: the shared staggered grid and boundary
// descriptors of core/grid, the phase properties, the drag law and KTGF closure set (by name or
// from a closure file), and the numerical knobs (convection scheme, time-step control, the
// packing limit that counts as failure).
#include <limits>
#include <string>

#include "closures/ktgf/ktgf_set.hpp"
#include "core/enum_names.hpp"
#include "core/grid/boundary.hpp"
#include "core/grid/staggered_grid.hpp"
#include "core/grid/tvd.hpp"

namespace mlf::tfm {

struct PhaseProperties {
    double rho_g = 1.2;      // gas density [kg/m³] (incompressible gas)
    double mu_g = 1.8e-5;    // gas viscosity [Pa s]
    double rho_s = 2500.0;   // particle density [kg/m³]
    double d = 5e-4;         // particle diameter [m]
    double gravity = 9.81;   // along −z [m/s²]
};

enum class ThetaModel { Pde, Algebraic };
// Solids boundary condition on the side walls (x faces); the gas uses the BoundaryConditions kind.
enum class SolidsWall { NoSlip, FreeSlip, JohnsonJackson };

const EnumNames<ThetaModel>& theta_model_names();  // "pde", "algebraic"
const EnumNames<SolidsWall>& solids_wall_names();  // "no_slip", "free_slip", "johnson_jackson"
ThetaModel theta_model_from_string(const std::string& name);
SolidsWall solids_wall_from_string(const std::string& name);

struct Numerics {
    grid::Limiter convection = grid::Limiter::VanLeer;
    bool implicit_drag = true;          // coupled 2×2 solve per face; false: explicit drag (for tests)
    bool adaptive = true;               // adaptive dt with rejection; false: fixed dt, a failed step is fatal
    double cfl = 0.3;                   // max |u| dt / h of either phase
    double dt_initial = 1e-4;           // s
    double dt_max = 1e-3;               // s
    double dt_min = 1e-8;               // s; below it the solver gives up (SolverError)
    double max_theta_change = 0.1;      // relative Θ change per step that limits the next dt (0 = off)
    double eps_s_limit = 0.645;         // ε_s above this is a failed step (beyond random close packing)
    double theta_min = 1e-10;           // floor of Θ [m²/s²]
    double theta_initial = 1e-4;        // m²/s²
    double theta_max = 100.0;           // cap of Θ [m²/s²] (OpenFOAM kineticTheory clamps to [0, 100])
    int viscous_stages_max = 16;        // cap of the RKL1 stages of the solids viscous force (tfm_momentum.cpp)
    int solids_pressure_iterations = 30;    // max Newton passes of the implicit solids-pressure correction
    double solids_pressure_tolerance = 1e-9; // ε_s change of the last Newton pass that counts as converged
    double linear_tolerance = 1e-10;    // relative residual of the sparse solves
};

struct TfmSettings {
    grid::StaggeredGrid grid;           // pseudo-2D: ny = 1, x–z
    grid::BoundaryConditions bc;        // x faces walls; z_min wall or inlet; z_max wall or pressure outlet
    PhaseProperties phases;
    std::string drag = "gidaspow";      // drag-law name (closures/drag_law.hpp)
    bool drag_enabled = true;           // false: no gas–particle coupling (granular gas alone)
    ktgf::KtgfSet ktgf;                 // KTGF closure set (names resolved, coefficients checked)
    ThetaModel theta_model = ThetaModel::Pde;
    SolidsWall solids_wall = SolidsWall::FreeSlip;
    ktgf::JohnsonJacksonWall jj_wall;   // used when solids_wall = JohnsonJackson
    Numerics numerics;
};

// Checks the settings a TfmSolver relies on; throws InputError naming the problem.
void validate(const TfmSettings& s);

}  // namespace mlf::tfm
