#pragma once
// The symmetric positive definite cell-centred systems of a tfm step besides the gas pressure (the
// implicit solids-pressure correction and the granular-energy diffusion):
//     diag_c x_c + Σ_{interior faces f of c} C_f (x_c − x_nb) = rhs_c,
// with C_f ≥ 0 on interior faces and nothing on boundary faces (closed for these quantities);
// along a periodic axis face 0 is interior (it links the last cell to the first).
// Solved directly by a band Cholesky factorisation (core/grid/banded_cholesky.hpp, band nx in the
// natural cell order) unless z is periodic; conjugate gradients with a Jacobi preconditioner
// where the direct solve does not apply or misses the tolerance. A solve that misses the
// tolerance throws SolverError (the step controller then retries with a smaller Δt).
#include <vector>

#include "core/grid/banded_cholesky.hpp"
#include "core/grid/staggered_grid.hpp"

namespace mlf::tfm {

struct CellSystem {
    std::vector<double> cx, cz;   // face coefficients, indexed by the grid's face index (x, z faces)
    std::vector<double> diag, rhs;  // per cell
    bool px = false, pz = false;    // periodic axes: face 0 links the first and last cell
    // Workspace of the solve, kept with the system so repeated solves reuse the storage.
    grid::BandedCholesky band;
    std::vector<double> residual;
    void reset(const grid::StaggeredGrid& g) {
        cx.assign(g.face_count(0), 0.0);
        cz.assign(g.face_count(2), 0.0);
        diag.assign(g.cell_count(), 0.0);
        rhs.assign(g.cell_count(), 0.0);
    }
};

// Solves in place: x holds the initial guess on entry. `what` names the system in messages.
void solve_cell_system(const grid::StaggeredGrid& g, CellSystem& sys, std::vector<double>& x, double tolerance,
                       const char* what);

}  // namespace mlf::tfm
