// Solids continuity ∂ε_s/∂t + ∇·(ε_s u_s) = 0 with bounded TVD face fractions, followed by the
// implicit solids-pressure correction that keeps ε_s below packing (docs/physics/tfm.md §5 failure
// table: "implicit dP*/dε"). The correction solves, by Newton passes on P(ε) = p_s + p_f at the
// frozen Θ^n (until the ε change of a pass is below solids_pressure_tolerance),
//     Δ_c + (Δt/V) Σ_f (A_f/h) D_f (Q_c − Q_nb) = 0,   Q = P(ε^{n+1}) − P(ε^n),   D_f = ε̃_s/A_s,
// i.e. the solids flux change −ε̃_s ∇Q/A_s of a solids force whose mixture flux is compensated by
// the gas (A_s from tfm_momentum.cpp). Written for y = P′Δ the system is symmetric positive
// definite. The new ε_s is taken from the corrected face fluxes, so each phase's mass is conserved
// to round-off whatever the linear-solver residual.
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

#include "tfm/cell_system.hpp"
#include "tfm/tfm_steps.hpp"

namespace mlf::tfm::detail {

namespace {
struct Fluxes {
    std::vector<double> x, z;  // solids volume flux ε̃_s u_s per face [m/s]
};

std::vector<double> apply_fluxes(const grid::StaggeredGrid& g, const StepWork& w, const std::vector<double>& eps0,
                                 const Fluxes& f, double dt) {
    std::vector<double> eps = eps0;
    const double vx = dt / g.h(0), vz = dt / g.h(2);
    const int nx = g.n(0), nz = g.n(2);
    for (int k = 0; k < nz; ++k)
        for (int i = w.x0(); i < nx; ++i) {
            const double q = vx * f.x[g.face(0, i, 0, k)];
            eps[g.cell(w.wx(i - 1), 0, k)] -= q;
            eps[g.cell(i, 0, k)] += q;
        }
    for (int k = w.z0(); k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            const double q = vz * f.z[g.face(2, i, 0, k)];
            eps[g.cell(i, 0, w.wz(k - 1))] -= q;
            eps[g.cell(i, 0, k)] += q;
        }
    return eps;
}
}  // namespace

void solids_continuity(const TfmSettings& s, StepWork& w, double dt, const TfmState& old, TfmState& next) {
    const auto& g = s.grid;
    const int nx = w.nx, nz = w.nz;
    Fluxes f{std::vector<double>(g.face_count(0), 0.0), std::vector<double>(g.face_count(2), 0.0)};
    const int i0 = w.x0(), k0 = w.z0();
    for (int k = 0; k < nz; ++k)
        for (int i = i0; i < nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            f.x[fi] = w.fx.eps_t[fi] * next.u_s[0][fi];
        }
    for (int k = k0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            f.z[fi] = w.fz.eps_t[fi] * next.u_s[2][fi];
        }
    const std::vector<double> eps_star = apply_fluxes(g, w, old.eps_s.data, f, dt);
    std::vector<double> P0, dP0, P, dP;
    solids_pressure(s, old.eps_s.data, w, P0, dP0);

    // Newton passes: ε_k → ε_{k+1} = ε_k + y/P′(ε_k).
    const double V = g.cell_volume(), ax = g.face_area(0), az = g.face_area(2);
    CellSystem& sys = w.solids_system;
    sys.reset(g);
    sys.px = w.px;
    sys.pz = w.pz;
    for (int k = 0; k < nz; ++k)
        for (int i = i0; i < nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            sys.cx[fi] = ax / w.dx * w.fx.eps_t[fi] / w.fx.A_s[fi];
        }
    for (int k = k0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            sys.cz[fi] = az / w.dz * w.fz.eps_t[fi] / w.fz.A_s[fi];
        }
    std::vector<double> eps = eps_star, y(g.cell_count(), 0.0), Q(g.cell_count(), 0.0);
    const int max_passes = std::max(1, s.numerics.solids_pressure_iterations);
    double change = 0.0;
    for (int pass = 0; pass < max_passes; ++pass) {
        solids_pressure(s, eps, w, P, dP);
        std::vector<double> S(g.cell_count());
        for (std::size_t c = 0; c < S.size(); ++c) S[c] = P[c] - P0[c];
        for (std::size_t c = 0; c < S.size(); ++c) {
            const double dp = std::max(dP[c], 1e-12);
            dP[c] = dp;
            sys.diag[c] = V / dt / dp;
            sys.rhs[c] = -V / dt * (eps[c] - eps_star[c]);
        }
        // −Σ C_f (S_c − S_nb): the explicit part of the pressure difference.
        for (int k = 0; k < nz; ++k)
            for (int i = i0; i < nx; ++i) {
                const std::size_t a = g.cell(w.wx(i - 1), 0, k), b = g.cell(i, 0, k);
                const double q = sys.cx[g.face(0, i, 0, k)] * (S[a] - S[b]);
                sys.rhs[a] -= q;
                sys.rhs[b] += q;
            }
        for (int k = k0; k < nz; ++k)
            for (int i = 0; i < nx; ++i) {
                const std::size_t a = g.cell(i, 0, w.wz(k - 1)), b = g.cell(i, 0, k);
                const double q = sys.cz[g.face(2, i, 0, k)] * (S[a] - S[b]);
                sys.rhs[a] -= q;
                sys.rhs[b] += q;
            }
        std::fill(y.begin(), y.end(), 0.0);
        solve_cell_system(g, sys, y, s.numerics.linear_tolerance, "solids-pressure correction");
        change = 0.0;
        for (std::size_t c = 0; c < eps.size(); ++c) {
            eps[c] += y[c] / dP[c];
            Q[c] = S[c] + y[c];
            change = std::max(change, std::abs(y[c] / dP[c]));
        }
        // Newton on the convex P(ε) converges fast once inside the frictional branch; stop when
        // the last pass moved no cell by more than the tolerance.
        if (change < s.numerics.solids_pressure_tolerance) break;
    }
    if (change >= s.numerics.solids_pressure_tolerance)
        throw SolverError(fmt::format("solids-pressure correction: Newton did not converge in {} passes (last change "
                                      "{:.3g} in eps_s); reduce the time step",
                                      max_passes, change));
    // Face corrections from the final Q; the gas takes the opposite volume flux.
    for (int k = 0; k < nz; ++k)
        for (int i = i0; i < nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            const double du = -(Q[g.cell(i, 0, k)] - Q[g.cell(w.wx(i - 1), 0, k)]) / (w.dx * w.fx.A_s[fi]);
            const double et = w.fx.eps_t[fi];
            next.u_s[0][fi] += du;
            next.u_g[0][fi] -= et * du / std::max(1.0 - et, 1e-3);
            f.x[fi] += et * du;
        }
    for (int k = k0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            const double du = -(Q[g.cell(i, 0, k)] - Q[g.cell(i, 0, w.wz(k - 1))]) / (w.dz * w.fz.A_s[fi]);
            const double et = w.fz.eps_t[fi];
            next.u_s[2][fi] += du;
            next.u_g[2][fi] -= et * du / std::max(1.0 - et, 1e-3);
            f.z[fi] += et * du;
        }
    for (auto* u : {&next.u_g, &next.u_s}) copy_periodic(g, w, &(*u)[0], &(*u)[2]);
    copy_periodic(g, w, &f.x, &f.z);
    next.eps_s.data = apply_fluxes(g, w, old.eps_s.data, f, dt);
    // The Newton passes stop at an ε_s change of solids_pressure_tolerance, so a nearly empty cell
    // under a packed plug can end that far below zero: round-off of the iteration, not transport.
    // Such values are set to zero (a solids mass change below tolerance × cell volume); anything
    // more negative is left for the step check to reject.
    for (double& e : next.eps_s.data)
        if (e < 0.0 && e > -s.numerics.solids_pressure_tolerance) e = 0.0;
    w.solids_flux_x = std::move(f.x);
    w.solids_flux_z = std::move(f.z);
}

}  // namespace mlf::tfm::detail
