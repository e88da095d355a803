// Momentum of both phases (docs/physics/tfm.md §5, Model A): an explicit predictor (flux-form TVD
// convection, stresses, explicit solids pressure, gravity) and the coupled 2×2 solve per face that
// makes the interphase drag implicit:
//   [M_g+D_g+β   −β       ] [u_g]   [r_g]   [ε_g]
//   [−β          M_s+D_s+β] [u_s] = [r_s] − [ε_s] ∂p/∂n,    M_k = ε*_kρ_k/Δt,
// giving u_k = a_k − b_k ∂p/∂n for the pressure equation (ε* the control volume's new fraction,
// convection()). For the gas, D_g is the part of the viscous operator's diagonal beyond the
// explicit limit ½M, taken point-implicitly (the gas viscosity rarely reaches it).
//
// The solids viscous force is integrated on its own over the step (solids_viscous_force):
// ε_sρ_s ∂u/∂t = ∇·τ_s from u^n by s stages of the first-order Runge–Kutta–Legendre method RKL1
// (Meyer, Balsara & Aslam, MNRAS 422:2102, 2012), stable up to (s² + s)/2 times the explicit
// limit, so s ≈ √(2r) stages for a stiffness r = DΔt/(½ε_sρ_s) instead of r sub-steps; the force
// passed to the face solve is ε_sρ_s(Y_s − u^n)/Δt. Every stage adds divergences of stresses with
// coefficients that sum to one, so the force cancels over the domain (D_s = 0 in the face solve).
// The frictional viscosity of packed zones (Schaeffer's μ_f, capped at 100 Pa s as in MFiX) is far
// beyond the explicit limit at the flow's step (r ≈ 6 on 1 cm cells at Δt = 1e-3 s, ≈ 25 on 5 mm
// cells). With that excess point-implicit instead, D_i(u^{n+1} − u^n) resists every acceleration
// of a packed plug, even a rigid one that has no stress, and does not cancel over the domain: the
// time-mean ΔP/W of the slugging column test rose from 0.997 at Δt ≈ 1e-4 s to 1.048 at 5e-4 s and
// 1.087 at 1e-3 s; with RKL1, 1.0004 at the flow's own step. Faces stiffer than the stage cap
// (viscous_stages_max: nearly empty faces next to a packed corner) have their rate scaled to the
// stable limit, the one part that is not conservative.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/grid/tvd.hpp"
#include "tfm/step_work.hpp"

namespace mlf::tfm::detail {

namespace {
constexpr double kEpsFloor = 1e-6;  // solids inertia floor in (nearly) empty cells
// The viscous force is explicit, div τ(u^n), as long as its diagonal D stays below this share of the
// inertia M = ερ/Δt (the checkerboard mode's amplification 1 − 2D/M stays in [0, 1]); only the excess
// D − ½M is made point-implicit, (M + D_i)u^{n+1} = … + D_i u^n. The implicit part adds D_i(u^{n+1} − u^n),
// which is not a divergence and does not cancel over the domain: with all of D implicit the time-mean
// ΔP/W of the slugging column test was 1.044 (van Leer), with this share 1.007.
constexpr double kExplicitViscousShare = 0.5;

// Momentum convection in flux form on the staggered control volume of the velocity F at (i, k):
//   C = (1/V) Σ_f m_f F̃_f − F (1/V) Σ_f m_f = ∇·(mF̃) − F ∇·m,
// with m_f the phase volume flux ε̃u through the control-volume face (the mean of the two cell-face
// fluxes it cuts, so Σ_f m_f is the mean of the two cells' continuity residuals) and F̃_f the TVD
// face value upwinded by m_f. The first sum telescopes over the domain (interior momentum fluxes
// cancel); the second, taken at u^{n+1} with the time derivative ε_f(u^{n+1} − u^n)/Δt (ε_f the
// mean of the two cells, tfm_fields.cpp), turns the update into the conservative
// ∂(εu)/∂t + ∇·(εuu) (docs/physics/tfm.md §5) up to the lag of m (old velocities) by one step; ρ
// multiplies C outside. The advective form ε_f(u·∇)u this replaces does not telescope and left the
// time-mean pressure drop of a slugging column 5 % above the bed weight with van Leer.
struct Convection {
    double flux_div;  // ∇·(mF̃)
    double mass_div;  // ∇·m
};
// me..ms: the volume fluxes through the east, west, north and south faces of the control volume.
Convection convection(const Padded& F, int i, int k, double me, double mw, double mn, double ms, grid::Limiter l,
                      double dx, double dz) {
    const double fe = grid::tvd_upwinded(l, me, F(i - 1, k), F(i, k), F(i + 1, k), F(i + 2, k));
    const double fw = grid::tvd_upwinded(l, mw, F(i - 2, k), F(i - 1, k), F(i, k), F(i + 1, k));
    const double fn = grid::tvd_upwinded(l, mn, F(i, k - 1), F(i, k), F(i, k + 1), F(i, k + 2));
    const double fs = grid::tvd_upwinded(l, ms, F(i, k - 2), F(i, k - 1), F(i, k), F(i, k + 1));
    return {(me * fe - mw * fw) / dx + (mn * fn - ms * fs) / dz, (me - mw) / dx + (mn - ms) / dz};
}

// Cell-face volume fluxes ε̃u of one phase (ε̃ the solids face fraction of the drag pass, the gas
// taking 1 − ε̃), with the ghost rows the flux-form convection of the outlet faces needs. Wall
// faces keep the zero flux StepWork::resize gave them.
void phase_fluxes(const StepWork& w, bool solids, Phase& ph) {
    const int nx = w.nx, nz = w.nz;
    auto frac = [solids](double es) { return solids ? es : 1.0 - es; };
    for (int k = 0; k <= nz; ++k)  // k = nz: ghost row above the top
        for (int i = w.x0(); i < nx; ++i) {
            const std::size_t fi = static_cast<std::size_t>(i + (nx + 1) * (w.pz ? w.wz(k) : std::min(k, nz - 1)));
            ph.mx(i, k) = frac(w.fx.eps_d[fi]) * ph.ux(i, k);
        }
    for (int k = 0; k <= nz + 1; ++k)
        for (int i = 0; i < nx; ++i) {
            // Inlet face: the gas enters at its superficial velocity (ε_s = 0 there); the top and the
            // ghost above it: the fraction of the top cell.
            const double es = w.pz     ? w.fz.eps_d[static_cast<std::size_t>(i + nx * w.wz(k))]
                              : k == 0 ? 0.0
                              : k >= nz ? w.eps(i, nz - 1)
                                        : w.fz.eps_d[static_cast<std::size_t>(i + nx * k)];
            ph.mz(i, k) = frac(es) * ph.uz(i, k);
        }
    if (w.px) {
        for (int k = -1; k <= nz + 1; ++k) {
            ph.mx(nx, k) = ph.mx(0, k);
            ph.mx(-1, k) = ph.mx(nx - 1, k);
            ph.mx(nx + 1, k) = ph.mx(1, k);
        }
        for (int k = -1; k <= nz + 1; ++k) {
            ph.mz(-1, k) = ph.mz(nx - 1, k);
            ph.mz(nx, k) = ph.mz(0, k);
        }
    }
    if (w.pz)
        for (int i = -1; i <= nx + 1; ++i) {
            ph.mx(i, -1) = ph.mx(i, nz - 1);
            ph.mz(i, -1) = ph.mz(i, nz - 1);
        }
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
    double ug, us;
    Convection conv_g, conv_s;
    double visc_g, visc_s, diag_g, diag_s, dp_s, gravity;
};

// Solves the 2×2 face system; stores a, b of both phases at face index fi.
void solve_face(FaceInput in, bool implicit_drag, bool solids_fixed, FaceCoefficients& fc, std::size_t fi) {
    const double eg = 1.0 - in.eps, es = in.eps;
    // Only the part of the viscous diagonal beyond the explicit limit is taken implicitly (see kExplicitViscousShare).
    in.diag_g = std::max(0.0, in.diag_g - kExplicitViscousShare * eg * in.rho_g / in.dt);
    in.diag_s = std::max(0.0, in.diag_s - kExplicitViscousShare * std::max(es, kEpsFloor) * in.rho_s / in.dt);
    // ε^n(u^{n+1} − u^n)/Δt + ∇·(mF̃) − u^{n+1}∇·m = (ε*u^{n+1} − ε^n u^n)/Δt + ∇·(mF̃), ε* = ε^n − Δt∇·m the
    // control volume's new fraction: the conservative update (convection()).
    const double eg_new = std::max(eg - in.dt * in.conv_g.mass_div, 0.05);
    const double es_new = std::max(es - in.dt * in.conv_s.mass_div, kEpsFloor);
    const double Mg = eg_new * in.rho_g / in.dt + in.diag_g;
    const double Ms = es_new * in.rho_s / in.dt + in.diag_s;
    double rg = in.rho_g * (eg * (in.ug / in.dt - in.gravity) - in.conv_g.flux_div) + in.visc_g + in.diag_g * in.ug;
    double rs = std::max(es, kEpsFloor) * in.rho_s * in.us / in.dt - in.rho_s * (es * in.gravity + in.conv_s.flux_div) +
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

namespace {
// The solids viscous force per face (x faces into fx_force, z faces into fz_force, indexed by the
// grid's face index), by s stages of RKL1 as described at the top of this file.
void solids_viscous_force(const TfmSettings& s, double dt, StepWork& w, std::vector<double>& fx_force,
                          std::vector<double>& fz_force) {
    const auto& g = s.grid;
    const double rho = s.phases.rho_s;
    const int kz_end = w.nz - 1;  // the outlet face holds the solids at rest (solve_face)
    const std::size_t nfx = g.face_count(0), nfz = g.face_count(2);
    auto inertia = [&](double eps_f) { return std::max(eps_f, kEpsFloor) * rho; };  // ε_sρ_s of a face
    // Stiffness per face, r = D·Δt/(½ε_sρ_s) (the explicit Euler step is monotone for r ≤ 1).
    std::vector<double> rx(nfx, 0.0), rz(nfz, 0.0);
    double r_max = 0.0;
    {
        const Stress st{w.solids.ux, w.solids.uz, w.mu_s, w.lambda_s, w.dx, w.dz, true};
        double d = 0.0;
        for (int k = 0; k < w.nz; ++k)
            for (int i = w.x0(); i < w.nx; ++i) {
                const std::size_t fi = g.face(0, i, 0, k);
                st.div_x(i, k, d);
                rx[fi] = d * dt / (kExplicitViscousShare * inertia(w.fx.eps_f[fi]));
                r_max = std::max(r_max, rx[fi]);
            }
        for (int k = w.z0(); k <= kz_end; ++k)
            for (int i = 0; i < w.nx; ++i) {
                const std::size_t fi = g.face(2, i, 0, k);
                st.div_z(i, k, d);
                rz[fi] = d * dt / (kExplicitViscousShare * inertia(w.fz.eps_f[fi]));
                r_max = std::max(r_max, rz[fi]);
            }
    }
    // RKL1 with s stages is stable up to r = (s² + s)/2 (Meyer, Balsara & Aslam 2012, with the
    // factor-2 margin of the explicit share); faces beyond the stage cap are slowed to that limit.
    int stages = 1;
    const int cap = std::max(1, s.numerics.viscous_stages_max);
    while (stages < cap && 0.5 * (stages * stages + stages) < r_max) ++stages;
    const double limit = 0.5 * (stages * stages + stages);
    auto scale = [limit](double r) { return r > limit ? limit / r : 1.0; };
    Phase prev = w.solids, cur = w.solids, next = w.solids;  // Y_{j−2}, Y_{j−1}, Y_j with ghosts
    const double mu_tilde_1 = 2.0 / (stages * stages + stages);
    for (int j = 1; j <= stages; ++j) {
        const double mu = (2.0 * j - 1.0) / j, nu = (1.0 - j) / j, mu_t = mu * mu_tilde_1;
        const Stress st{cur.ux, cur.uz, w.mu_s, w.lambda_s, w.dx, w.dz, true};
        double d = 0.0;
        for (int k = 0; k < w.nz; ++k)
            for (int i = w.x0(); i < w.nx; ++i) {
                const std::size_t fi = g.face(0, i, 0, k);
                const double rate = scale(rx[fi]) * st.div_x(i, k, d) / inertia(w.fx.eps_f[fi]);
                next.ux(i, k) = j == 1 ? cur.ux(i, k) + mu_tilde_1 * dt * rate
                                       : mu * cur.ux(i, k) + nu * prev.ux(i, k) + mu_t * dt * rate;
            }
        for (int k = w.z0(); k <= kz_end; ++k)
            for (int i = 0; i < w.nx; ++i) {
                const std::size_t fi = g.face(2, i, 0, k);
                const double rate = scale(rz[fi]) * st.div_z(i, k, d) / inertia(w.fz.eps_f[fi]);
                next.uz(i, k) = j == 1 ? cur.uz(i, k) + mu_tilde_1 * dt * rate
                                       : mu * cur.uz(i, k) + nu * prev.uz(i, k) + mu_t * dt * rate;
            }
        if (w.px)
            for (int k = 0; k < w.nz; ++k) next.ux(w.nx, k) = next.ux(0, k);
        if (w.pz)
            for (int i = 0; i < w.nx; ++i) next.uz(i, w.nz) = next.uz(i, 0);
        fill_velocity_ghosts(s, true, w, next);
        std::swap(prev, cur);
        std::swap(cur, next);
    }
    fx_force.assign(nfx, 0.0);
    fz_force.assign(nfz, 0.0);
    for (int k = 0; k < w.nz; ++k)
        for (int i = w.x0(); i < w.nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            fx_force[fi] = inertia(w.fx.eps_f[fi]) * (cur.ux(i, k) - w.solids.ux(i, k)) / dt;
        }
    for (int k = w.z0(); k <= kz_end; ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            fz_force[fi] = inertia(w.fz.eps_f[fi]) * (cur.uz(i, k) - w.solids.uz(i, k)) / dt;
        }
}
}  // namespace

void momentum_predictor(const TfmSettings& s, double dt, StepWork& w) {
    const auto& g = s.grid;
    const auto& ph = s.phases;
    const auto lim = s.numerics.convection;
    const Phase &G = w.gas, &S = w.solids;
    const Stress sg{G.ux, G.uz, w.mu_gas, w.mu_gas, w.dx, w.dz, false};
    const bool implicit = s.numerics.implicit_drag;
    phase_fluxes(w, false, w.gas);
    phase_fluxes(w, true, w.solids);
    std::vector<double> visc_x, visc_z;
    solids_viscous_force(s, dt, w, visc_x, visc_z);
    for (int k = 0; k < w.nz; ++k)
        for (int i = w.x0(); i < w.nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            FaceInput in{w.fx.eps_f[fi], w.fx.beta[fi], ph.rho_g, ph.rho_s, dt,
                         G.ux(i, k), S.ux(i, k), {}, {}, 0, 0, 0, 0, (w.P(i, k) - w.P(i - 1, k)) / w.dx, 0.0};
            for (const Phase* p : {&G, &S}) {
                const Padded &M = p->mx, &N = p->mz;
                const Convection c = convection(p->ux, i, k, 0.5 * (M(i, k) + M(i + 1, k)), 0.5 * (M(i - 1, k) + M(i, k)),
                                            0.5 * (N(i - 1, k + 1) + N(i, k + 1)), 0.5 * (N(i - 1, k) + N(i, k)), lim,
                                            w.dx, w.dz);
                (p == &G ? in.conv_g : in.conv_s) = c;
            }
            in.visc_g = sg.div_x(i, k, in.diag_g);
            in.visc_s = visc_x[fi];  // sub-cycled: nothing implicit left (diag_s = 0)
            solve_face(in, implicit, false, w.fx, fi);

            w.fx.A_s[fi] = correction_coefficient(in.eps, in.beta, ph.rho_g, ph.rho_s, dt);
        }
    const bool outlet = !w.pz && s.bc.face(2, 1).kind == grid::BoundaryKind::PressureOutlet;
    for (int k = w.z0(); k <= (outlet ? w.nz : w.nz - 1); ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            const bool top = k == w.nz;
            FaceInput in{w.fz.eps_f[fi], w.fz.beta[fi], ph.rho_g, ph.rho_s, dt, G.uz(i, k), S.uz(i, k), {}, {}, 0, 0, 0, 0,
                         top ? 0.0 : (w.P(i, k) - w.P(i, k - 1)) / w.dz, ph.gravity};
            for (const Phase* p : {&G, &S}) {
                const Padded &M = p->mx, &N = p->mz;
                const Convection c = convection(p->uz, i, k, 0.5 * (M(i + 1, k - 1) + M(i + 1, k)),
                                            0.5 * (M(i, k - 1) + M(i, k)), 0.5 * (N(i, k) + N(i, k + 1)),
                                            0.5 * (N(i, k - 1) + N(i, k)), lim, w.dx, w.dz);
                (p == &G ? in.conv_g : in.conv_s) = c;
            }
            in.visc_g = sg.div_z(i, k, in.diag_g);
            in.visc_s = visc_z[fi];
            solve_face(in, implicit, top, w.fz, fi);

            w.fz.A_s[fi] = correction_coefficient(in.eps, in.beta, ph.rho_g, ph.rho_s, dt);
        }
    using Member = std::vector<double> FaceCoefficients::*;
    for (Member v : {&FaceCoefficients::a_g, &FaceCoefficients::b_g, &FaceCoefficients::a_s, &FaceCoefficients::b_s,
                     &FaceCoefficients::A_s})
        copy_periodic(g, w, &(w.fx.*v), &(w.fz.*v));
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
        for (int i = w.x0(); i < w.nx; ++i) {
            const std::size_t fi = g.face(0, i, 0, k);
            set(w.fx.eps_t[fi],
                grid::tvd_upwinded(lim, u_s[0][fi], w.eps(i - 2, k), w.eps(i - 1, k), w.eps(i, k), w.eps(i + 1, k)));
        }
    for (int k = w.z0(); k <= (w.pz ? w.nz - 1 : w.nz); ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t fi = g.face(2, i, 0, k);
            set(w.fz.eps_t[fi], k == w.nz ? w.eps(i, k - 1)
                                          : grid::tvd_upwinded(lim, u_s[2][fi], w.eps(i, k - 2), w.eps(i, k - 1),
                                                               w.eps(i, k), w.eps(i, k + 1)));
        }
    copy_periodic(g, w, &w.fx.eps_t, &w.fz.eps_t);
    return changed;
}

}  // namespace mlf::tfm::detail
