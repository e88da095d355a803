// Granular energy (docs/physics/tfm.md §5, OpenFOAM kineticTheoryModel form):
//   (3/2)[∂(ε_sρ_sΘ)/∂t + ∇·(ε_sρ_su_sΘ)] = (−p_sI + τ_s):∇u_s + ∇·(κ_s∇Θ) − γ_s − 3βΘ (+ J_slip)
// in the non-conservative form obtained with the discrete solids continuity, so that every sink
// is implicit and every explicit source is non-negative (the sign-split sources of MFiX): the new Θ
// solves an M-matrix system and cannot become negative. Convection is first-order upwind (explicit
// up to an inflow Courant number ½, Θ_c implicit beyond); diffusion is implicit; Johnson–Jackson
// walls add their slip production and (implicitly) their wall dissipation. The algebraic option replaces the PDE by the local
// equilibrium of closures/ktgf/algebraic_theta.hpp.
#include <algorithm>
#include <cmath>

#include "tfm/cell_system.hpp"
#include "tfm/tfm_steps.hpp"

namespace mlf::tfm::detail {

namespace {
double cell_beta(const grid::StaggeredGrid& g, const StepWork& w, int i, int k) {
    return 0.25 * (w.fx.beta[g.face(0, i, 0, k)] + w.fx.beta[g.face(0, i + 1, 0, k)] + w.fz.beta[g.face(2, i, 0, k)] +
                   w.fz.beta[g.face(2, i, 0, k + 1)]);
}

void algebraic_theta(const TfmSettings& s, const StepWork& w, TfmState& next) {
    const auto& g = s.grid;
    const ktgf::AlgebraicTheta alg{false};
    const double e = s.ktgf.coefficients.e;
    for (int k = 0; k < w.nz; ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t c = g.cell(i, 0, k);
            const double eps = next.eps_s[c];
            if (eps < 1e-6) {
                next.theta[c] = s.numerics.theta_min;
                continue;
            }
            const double div = w.dxx(i, k) + w.dzz(i, k);
            const double dd = w.dxx(i, k) * w.dxx(i, k) + w.dzz(i, k) * w.dzz(i, k) + 2 * w.dxz(i, k) * w.dxz(i, k);
            next.theta[c] = std::clamp(alg.theta(eps, w.g0(i, k), div, dd, s.phases.rho_s, s.phases.d, e),
                                       s.numerics.theta_min, s.numerics.theta_max);
        }
}
}  // namespace

void granular_energy(const TfmSettings& s, StepWork& w, double dt, const TfmState& old, TfmState& next) {
    if (s.theta_model == ThetaModel::Algebraic) return algebraic_theta(s, w, next);
    const auto& g = s.grid;
    const auto& set = s.ktgf;
    const double rho = s.phases.rho_s, V = g.cell_volume(), ax = g.face_area(0), az = g.face_area(2);
    const double th_min = s.numerics.theta_min;
    CellSystem& sys = w.theta_system;
    sys.reset(g);
    sys.px = w.px;
    sys.pz = w.pz;
    for (int k = 0; k < w.nz; ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t c = g.cell(i, 0, k);
            const double th = std::max(old.theta[c], th_min);
            const double m = 1.5 * rho * std::max(next.eps_s[c], 1e-6) * V / dt;
            const double dxx = w.dxx(i, k), dzz = w.dzz(i, k), dxz = w.dxz(i, k), div = dxx + dzz;
            double source = 2.0 * w.mu_kin(i, k) * (dxx * dxx + dzz * dzz + 2.0 * dxz * dxz) +
                            (w.lambda_s(i, k) - 2.0 / 3.0 * w.mu_kin(i, k)) * div * div;
            source = std::max(source, 0.0);
            double sink = 0.0;  // coefficient of Θ^{n+1}
            const double ps_over_theta = w.p_kin(i, k) / std::max(w.theta(i, k), th_min);
            if (div < 0.0) source -= w.p_kin(i, k) * div;
            else sink += ps_over_theta * div;
            const double gc = w.gamma_coef(i, k);
            if (gc >= 0.0) sink += gc;
            else source -= gc * th;
            if (s.drag_enabled) sink += set.damping.coefficient(cell_beta(g, w, i, k));
            if (set.use_slip_production && s.drag_enabled) {
                const double du = 0.5 * (w.gas.ux(i, k) - w.solids.ux(i, k) + w.gas.ux(i + 1, k) - w.solids.ux(i + 1, k));
                const double dw = 0.5 * (w.gas.uz(i, k) - w.solids.uz(i, k) + w.gas.uz(i, k + 1) - w.solids.uz(i, k + 1));
                source += set.slip_production.production(std::max(w.eps(i, k), 0.0), w.g0(i, k), th, du * du + dw * dw,
                                                          s.phases.mu_g, rho, s.phases.d);
            }
            sys.diag[c] = m + V * sink;
            sys.rhs[c] = m * th + V * source;
        }
    // Upwind convection Σ_in c (Θ_c − Θ_up) (the non-conservative form: the outflow part cancels with
    // the continuity): explicit, Θ_c and Θ_up both at the old level, where the inflow Courant number
    // C = Σ_in c/m of the cell is at most ½ (Θ^{n+1} is then a convex mix, ≥ 0); beyond that (solids
    // pouring into a nearly empty cell) Θ_c is implicit, which stays positive at any C but lags the
    // inflow by a step (at C = 0.3 that slowed homogeneous cooling in a translating box by 2.6 %).
    std::vector<double> c_in(g.cell_count(), 0.0), t_in(g.cell_count(), 0.0);
    auto convect = [&](std::size_t a, std::size_t b, double q) {  // q: volume flux a → b times area [m³/s]
        const double c = 1.5 * rho * std::abs(q);
        const std::size_t up = q > 0.0 ? a : b, down = q > 0.0 ? b : a;
        c_in[down] += c;
        t_in[down] += c * std::max(old.theta[up], th_min);
    };
    for (int k = 0; k < w.nz; ++k)
        for (int i = w.x0(); i < w.nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k), a = g.cell(w.wx(i - 1), 0, k), b = g.cell(i, 0, k);
            convect(a, b, ax * w.solids_flux_x[fi]);
            sys.cx[fi] = ax / w.dx * 0.5 * (w.kappa(i - 1, k) + w.kappa(i, k));
        }
    for (int k = w.z0(); k < w.nz; ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k), a = g.cell(i, 0, w.wz(k - 1)), b = g.cell(i, 0, k);
            convect(a, b, az * w.solids_flux_z[fi]);
            sys.cz[fi] = az / w.dz * 0.5 * (w.kappa(i, k - 1) + w.kappa(i, k));
        }
    for (std::size_t c = 0; c < c_in.size(); ++c) {
        const double m = 1.5 * rho * std::max(next.eps_s[c], 1e-6) * V / dt;
        if (c_in[c] <= 0.5 * m) {
            sys.rhs[c] += t_in[c] - c_in[c] * std::max(old.theta[c], th_min);
        } else {
            sys.diag[c] += c_in[c];
            sys.rhs[c] += t_in[c];
        }
    }
    if (s.solids_wall == SolidsWall::JohnsonJackson && !w.px)
        for (int k = 0; k < w.nz; ++k)
            for (int side = 0; side < 2; ++side) {
                const int i = side == 0 ? 0 : w.nx - 1;
                const std::size_t c = g.cell(i, 0, k);
                const double eps = std::max(w.eps(i, k), 0.0), g0 = w.g0(i, k), th = std::max(w.theta(i, k), th_min);
                const double slip = 0.5 * (w.solids.uz(i, k) + w.solids.uz(i, k + 1));
                const double loss = -s.jj_wall.theta_flux(eps, g0, th, 0.0, rho);
                const double gain = s.jj_wall.theta_flux(eps, g0, th, slip, rho) + loss;
                sys.rhs[c] += ax * gain;
                sys.diag[c] += ax * loss / th;
            }
    std::vector<double> x(old.theta.data);
    solve_cell_system(g, sys, x, s.numerics.linear_tolerance, "granular-energy");
    // Floor (round-off below θ_min) and the OpenFOAM cap Θ ≤ theta_max; a clearly negative value
    // is left for the step check to reject.
    for (std::size_t c = 0; c < x.size(); ++c) {
        double v = x[c];
        if (v < th_min && v > -1e-12) v = th_min;
        next.theta[c] = std::min(v, s.numerics.theta_max);
    }
}

}  // namespace mlf::tfm::detail
