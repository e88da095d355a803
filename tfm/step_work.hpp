#pragma once
// Working arrays of one tfm time step (internal to tfm/): ghost-padded copies of the state, the
// closure fields at cell centres, and the per-face coefficients of the coupled momentum solve.
// Each step is a sequence of named passes over these arrays (tfm_solver.cpp lists them).
#include <vector>

#include "closures/drag_law.hpp"
#include "tfm/cell_system.hpp"
#include "tfm/padded_field.hpp"
#include "tfm/tfm_settings.hpp"
#include "tfm/tfm_state.hpp"

namespace mlf::tfm::detail {

struct Phase {
    Padded ux, uz;  // velocity with ghosts: x faces (nx+1, nz), z faces (nx, nz+1)
    Padded mx, mz;  // cell-face volume fluxes ε̃u of the phase (momentum convection, tfm_momentum.cpp)
};

struct FaceCoefficients {
    // Indexed by the grid's face index of the axis; u = a − b ∂p/∂n after the coupled solve.
    // eps_f: solids fraction of the face momentum equations (mean of the two cells); eps_d: TVD
    // value upwinded by the old solids velocity (drag, old volume fluxes); eps_t: TVD value upwinded
    // by the new solids velocity (pressure equation, solids continuity).
    std::vector<double> beta, eps_f, eps_d, eps_t, a_g, b_g, a_s, b_s, A_s;
    void resize(std::size_t n) {
        for (auto* v : {&beta, &eps_f, &eps_d, &eps_t, &a_g, &b_g, &a_s, &b_s, &A_s}) v->assign(n, 0.0);
    }
};

struct StepWork {
    int nx = 0, nz = 0;
    double dx = 0, dz = 0;
    // Periodic axes (core/grid BoundaryConditions::periodic): face 0 ≡ face n along them, so the
    // face loops start at 0 (x0(), z0()), neighbours wrap (wx(), wz()) and every face quantity
    // computed at face 0 is copied to face n (copy_periodic).
    bool px = false, pz = false;
    int x0() const { return px ? 0 : 1; }
    int z0() const { return pz ? 0 : 1; }
    int wx(int i) const { return (i + nx) % nx; }
    int wz(int k) const { return (k + nz) % nz; }
    Padded eps, theta;                          // ε_s^n, Θ^n with mirrored ghosts
    Phase gas, solids;                          // old velocities with boundary ghosts
    Padded g0, p_kin, dp_kin, P, dP;            // g₀; kinetic p_s and ∂/∂ε; total (with friction) P, P′
    Padded mu_kin, mu_s, lambda_s, kappa, gamma_coef, mu_gas;  // viscosities, conductivity, γ/Θ
    Padded dxx, dzz, dxz;                       // solids strain rate at cell centres
    FaceCoefficients fx, fz;                    // x faces and z faces
    std::vector<double> inflow;                 // superficial gas inflow per z_min face [m/s]
    std::vector<double> solids_flux_x, solids_flux_z;  // final ε̃_s u_s per face (for the Θ transport)
    CellSystem solids_system, theta_system;     // implicit solids pressure, granular energy (kept storage)
    void resize(const grid::StaggeredGrid& g);
};

// Face n ← face 0 along the periodic axes, for x-face and z-face arrays indexed by the grid.
void copy_periodic(const grid::StaggeredGrid& g, const StepWork& w, std::vector<double>* x_faces,
                   std::vector<double>* z_faces);

// Passes of a step (each in its own translation unit, each a readable unit on its own).
void fill_padded(const TfmSettings& s, const TfmState& st, double t, StepWork& w);
// Ghost values of one phase's padded velocities from the boundary conditions (walls, inlet, outlet,
// periodic axes; Johnson–Jackson slip from the step's closures for the solids).
void fill_velocity_ghosts(const TfmSettings& s, bool solids, const StepWork& w, Phase& ph);
void compute_strain_rate(StepWork& w);
void compute_closures(const TfmSettings& s, StepWork& w);
void compute_drag(const TfmSettings& s, const DragLaw& law, StepWork& w);
void momentum_predictor(const TfmSettings& s, double dt, StepWork& w);
// TVD face fractions ε̃_s upwinded by the sign of `u_s`; returns how many faces changed.
int update_face_fractions(const TfmSettings& s, const grid::FaceField& u_s, StepWork& w);
// Evaluates total solids pressure P and P′ for the cell values `eps` at the frozen Θ^n.
void solids_pressure(const TfmSettings& s, const std::vector<double>& eps, const StepWork& w,
                     std::vector<double>& P, std::vector<double>& dP);

}  // namespace mlf::tfm::detail
