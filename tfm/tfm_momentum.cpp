// Momentum of both phases (REFERENCE.md §5, Model A): an explicit predictor (TVD convection,
// stresses with a point-implicit diagonal, explicit solids pressure, gravity) and the coupled 2×2
// solve per face that makes the interphase drag implicit:
//   [M_g+D_g+β   −β       ] [u_g]   [r_g]   [ε_g]
//   [−β          M_s+D_s+β] [u_s] = [r_s] − [ε_s] ∂p/∂n,    M_k = ε_kρ_k/Δt,
// giving u_k = a_k − b_k ∂p/∂n for the pressure equation. D_k is the diagonal of the viscous
// operator: taking it implicitly (with the explicit off-diagonal part) keeps the viscous update
// stable for any Δt, so the dilute-limit μ_s/(ε_sρ_s) → ∞ does not force Δt → 0.
#include <algorithm>
#include <cmath>

#include "core/grid/tvd.hpp"
#include "tfm/step_work.hpp"

namespace mlf::tfm::detail {

namespace {
constexpr double kEpsFloor = 1e-6;  // solids inertia floor in (nearly) empty cells

// Advective derivative v·∇F of the staggered quantity F at (i, k), from the velocities on the four
// faces of its control volume: ∇·(vF̃) − F∇·v with TVD face values F̃.
double advective(const Padded& F, int i, int k, double ue, double uw, double vn, double vs, grid::Limiter l, double dx,
                 double dz) {
    const double fe = grid::tvd_upwinded(l, ue, F(i - 1, k), F(i, k), F(i + 1, k), F(i + 2, k));
    const double fw = grid::tvd_upwinded(l, uw, F(i - 2, k), F(i - 1, k), F(i, k), F(i + 1, k));
    const double fn = grid::tvd_upwinded(l, vn, F(i, k - 1), F(i, k), F(i, k + 1), F(i, k + 2));
    const double fs = grid::tvd_upwinded(l, vs, F(i, k - 2), F(i, k - 1), F(i, k), F(i, k + 1));
    return (ue * fe - uw * fw) / dx + (vn * fn - vs * fs) / dz - F(i, k) * ((ue - uw) / dx + (vn - vs) / dz);
}

struct Stress {
    const Padded &U, &W, &mu, &lambda;
    double dx, dz;
    bool has_lambda;
    double lam(int i, int k) const { return has_lambda ? lambda(i, k) : 0.0; }
    double normal_xx(int i, int k) const {
        const double dxx = (U(i + 1, k) - U(i, k)) / dx, dzz = (W(i, k + 1) - W(i, k)) / dz;
        return 2.0 * mu(i, k) * dxx + (lam(i, k) - 2.0 / 3.0 * mu(i, k)) * (dxx + dzz);
    }
    double normal_zz(int i, int k) const {
        const double dxx = (U(i + 1, k) - U(i, k)) / dx, dzz = (W(i, k + 1) - W(i, k)) / dz;
        return 2.0 * mu(i, k) * dzz + (lam(i, k) - 2.0 / 3.0 * mu(i, k)) * (dxx + dzz);
    }
    double mu_corner(int i, int k) const { return 0.25 * (mu(i - 1, k - 1) + mu(i, k - 1) + mu(i - 1, k) + mu(i, k)); }
    double shear(int i, int k) const {
        return mu_corner(i, k) * ((U(i, k) - U(i, k - 1)) / dz + (W(i, k) - W(i - 1, k)) / dx);
    }
    double bulk(int i, int k) const { return 4.0 / 3.0 * mu(i, k) + lam(i, k); }
    // Divergence of τ at the x face (i, k) and the diagonal coefficient of u there.
    double div_x(int i, int k, double& diag) const {
        diag = (bulk(i, k) + bulk(i - 1, k)) / (dx * dx) + (mu_corner(i, k + 1) + mu_corner(i, k)) / (dz * dz);
        return (normal_xx(i, k) - normal_xx(i - 1, k)) / dx + (shear(i, k + 1) - shear(i, k)) / dz;
    }
    double div_z(int i, int k, double& diag) const {
        diag = (bulk(i, k) + bulk(i, k - 1)) / (dz * dz) + (mu_corner(i + 1, k) + mu_corner(i, k)) / (dx * dx);
        return (normal_zz(i, k) - normal_zz(i, k - 1)) / dz + (shear(i + 1, k) - shear(i, k)) / dx;
    }
};

struct FaceInput {
    double eps, beta, rho_g, rho_s, dt;
    double ug, us, conv_g, conv_s, visc_g, visc_s, diag_g, diag_s, dp_s, gravity;
};

// Solves the 2×2 face system; stores a, b of both phases at face index fi.
void solve_face(const FaceInput& in, bool implicit_drag, bool solids_fixed, FaceCoefficients& fc, std::size_t fi) {
    const double eg = 1.0 - in.eps, es = in.eps;
    const double Mg = eg * in.rho_g / in.dt + in.diag_g;
    const double Ms = std::max(es, kEpsFloor) * in.rho_s / in.dt + in.diag_s;
    double rg = eg * in.rho_g * (in.ug / in.dt - in.conv_g - in.gravity) + in.visc_g + in.diag_g * in.ug;
    double rs = std::max(es, kEpsFloor) * in.rho_s * in.us / in.dt - es * in.rho_s * (in.conv_s + in.gravity) +
                in.visc_s + in.diag_s * in.us - in.dp_s;
    if (solids_fixed) {  // solids held at rest on this face (a solids wall that lets gas through)
        const double A = Mg + in.beta;
        fc.a_g[fi] = rg / A;
        fc.b_g[fi] = eg / A;
        fc.a_s[fi] = fc.b_s[fi] = 0.0;
        return;
    }
    if (!implicit_drag) {
        const double f = in.beta * (in.ug - in.us);
        fc.a_g[fi] = (rg - f) / Mg;
        fc.b_g[fi] = eg / Mg;
        fc.a_s[fi] = (rs + f) / Ms;
        fc.b_s[fi] = es / Ms;
        return;
    }
    const double b = in.beta, Ag = Mg + b, As = Ms + b;
    const double det = Ag * As - b * b;
    fc.a_g[fi] = (As * rg + b * rs) / det;
    fc.b_g[fi] = (As * eg + b * es) / det;
    fc.a_s[fi] = (b * rg + Ag * rs) / det;
    fc.b_s[fi] = (b * eg + Ag * es) / det;
}

// Coefficient of the implicit solids-pressure correction (tfm_solids.cpp): the solids velocity
// change per unit solids force when the mixture volume flux is held fixed,
// A_s = ε_sρ_s/Δt + ε_s²ρ_g/(ε_gΔt) + β/ε_g².
double correction_coefficient(double eps, double beta, double rho_g, double rho_s, double dt) {
    const double es = std::max(eps, kEpsFloor), eg = std::max(1.0 - eps, 0.05);
    return es * rho_s / dt + es * es * rho_g / (eg * dt) + beta / (eg * eg);
}
}  // namespace

void momentum_predictor(const TfmSettings& s, double dt, StepWork& w) {
    const auto& g = s.grid;
    const auto& ph = s.phases;
    const auto lim = s.numerics.convection;
    const Phase &G = w.gas, &S = w.solids;
    const Stress sg{G.ux, G.uz, w.mu_gas, w.mu_gas, w.dx, w.dz, false};
    const Stress ss{S.ux, S.uz, w.mu_s, w.lambda_s, w.dx, w.dz, true};
    const bool implicit = s.numerics.implicit_drag;
    for (int k = 0; k < w.nz; ++k)
        for (int i = 1; i < w.nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            FaceInput in{w.fx.eps_f[fi], w.fx.beta[fi], ph.rho_g, ph.rho_s, dt, G.ux(i, k), S.ux(i, k), 0, 0, 0, 0, 0, 0,
                         (w.P(i, k) - w.P(i - 1, k)) / w.dx, 0.0};
            for (const Phase* p : {&G, &S}) {
                const Padded &U = p->ux, &W = p->uz;
                const double c = advective(U, i, k, 0.5 * (U(i, k) + U(i + 1, k)), 0.5 * (U(i - 1, k) + U(i, k)),
                                           0.5 * (W(i - 1, k + 1) + W(i, k + 1)), 0.5 * (W(i - 1, k) + W(i, k)), lim,
                                           w.dx, w.dz);
                (p == &G ? in.conv_g : in.conv_s) = c;
            }
            in.visc_g = sg.div_x(i, k, in.diag_g);
            in.visc_s = ss.div_x(i, k, in.diag_s);
            solve_face(in, implicit, false, w.fx, fi);

            w.fx.A_s[fi] = correction_coefficient(in.eps, in.beta, ph.rho_g, ph.rho_s, dt);
        }
    const bool outlet = s.bc.face(2, 1).kind == grid::BoundaryKind::PressureOutlet;
    for (int k = 1; k <= (outlet ? w.nz : w.nz - 1); ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            const bool top = k == w.nz;
            FaceInput in{w.fz.eps_f[fi], w.fz.beta[fi], ph.rho_g, ph.rho_s, dt, G.uz(i, k), S.uz(i, k), 0, 0, 0, 0, 0, 0,
                         top ? 0.0 : (w.P(i, k) - w.P(i, k - 1)) / w.dz, ph.gravity};
            for (const Phase* p : {&G, &S}) {
                const Padded &U = p->ux, &W = p->uz;
                const double c = advective(W, i, k, 0.5 * (U(i + 1, k - 1) + U(i + 1, k)), 0.5 * (U(i, k - 1) + U(i, k)),
                                           0.5 * (W(i, k) + W(i, k + 1)), 0.5 * (W(i, k - 1) + W(i, k)), lim, w.dx, w.dz);
                (p == &G ? in.conv_g : in.conv_s) = c;
            }
            in.visc_g = sg.div_z(i, k, in.diag_g);
            in.visc_s = ss.div_z(i, k, in.diag_s);
            solve_face(in, implicit, top, w.fz, fi);

            w.fz.A_s[fi] = correction_coefficient(in.eps, in.beta, ph.rho_g, ph.rho_s, dt);
        }
}

int update_face_fractions(const TfmSettings& s, const grid::FaceField& u_s, StepWork& w) {
    const auto& g = s.grid;
    const auto lim = s.numerics.convection;
    int changed = 0;
    auto set = [&](double& target, double value) {
        if (std::abs(target - value) > 1e-14) ++changed;
        target = value;
    };
    for (int k = 0; k < w.nz; ++k)
        for (int i = 1; i < w.nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            set(w.fx.eps_t[fi],
                grid::tvd_upwinded(lim, u_s[0][fi], w.eps(i - 2, k), w.eps(i - 1, k), w.eps(i, k), w.eps(i + 1, k)));
        }
    for (int k = 1; k <= w.nz; ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            set(w.fz.eps_t[fi], k == w.nz ? w.eps(i, k - 1)
                                          : grid::tvd_upwinded(lim, u_s[2][fi], w.eps(i, k - 2), w.eps(i, k - 1),
                                                               w.eps(i, k), w.eps(i, k + 1)));
        }
    return changed;
}

}  // namespace mlf::tfm::detail
