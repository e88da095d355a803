// Ghost filling, strain rate, KTGF closure fields and drag coefficients of one tfm step.
#include <algorithm>
#include <cmath>

#include "closures/drag_law.hpp"
#include "core/grid/tvd.hpp"
#include "tfm/step_work.hpp"

namespace mlf::tfm::detail {

namespace {
// g₀ is evaluated at min(ε_s, 0.63): Ma–Ahmadi and Lun–Savage diverge at packing, and beyond 0.63
// the frictional pressure carries the load (docs/physics/tfm.md §5 failure table).
constexpr double kG0Cap = 0.63;
constexpr double kDilute = 1e-3;

// Cell ghosts: mirrored at walls (zero normal gradient), wrapped along periodic axes.
void mirror_cells(Padded& a, bool px = false, bool pz = false) {
    const int ni = a.ni(), nk = a.nk();
    for (int k = 0; k < nk; ++k) {
        a(-1, k) = a(px ? ni - 1 : 0, k);
        a(-2, k) = a(px ? ni - 2 : std::min(1, ni - 1), k);
        a(ni, k) = a(px ? 0 : ni - 1, k);
        a(ni + 1, k) = a(px ? 1 : std::max(ni - 2, 0), k);
    }
    for (int i = -2; i < ni + 2; ++i) {
        a(i, -1) = a(i, pz ? nk - 1 : 0);
        a(i, -2) = a(i, pz ? nk - 2 : std::min(1, nk - 1));
        a(i, nk) = a(i, pz ? 0 : nk - 1);
        a(i, nk + 1) = a(i, pz ? 1 : std::max(nk - 2, 0));
    }
}

// Ghost factor r (ghost = r · interior) of a tangential velocity at a face of the box.
double tangential_factor(const grid::FaceBoundary& f, bool solids, SolidsWall sw) {
    using grid::BoundaryKind;
    if (f.kind == BoundaryKind::PressureOutlet) return 1.0;
    if (f.kind == BoundaryKind::Inlet) return solids ? 1.0 : -1.0;
    if (solids) return sw == SolidsWall::NoSlip ? -1.0 : 1.0;
    return f.kind == BoundaryKind::FreeSlipWall ? 1.0 : -1.0;
}

}  // namespace

void fill_velocity_ghosts(const TfmSettings& s, bool solids, const StepWork& w, Phase& ph) {
    const int nx = w.nx, nz = w.nz;
    const auto& bc = s.bc;
    Padded& U = ph.ux;
    Padded& W = ph.uz;
    // U: normal to the side walls (antisymmetric), tangential at bottom/top; wrapped when periodic.
    for (int k = 0; k < nz; ++k) {
        if (w.px) {
            U(-1, k) = U(nx - 1, k);
            U(-2, k) = U(nx - 2, k);
            U(nx + 1, k) = U(1, k);
            U(nx + 2, k) = U(std::min(2, nx), k);
            continue;
        }
        U(-1, k) = -U(1, k);
        U(-2, k) = -U(std::min(2, nx), k);
        U(nx + 1, k) = -U(nx - 1, k);
        U(nx + 2, k) = -U(std::max(nx - 2, 0), k);
    }
    const double rb = tangential_factor(bc.face(2, 0), solids, s.solids_wall);
    const double rt = tangential_factor(bc.face(2, 1), solids, s.solids_wall);
    for (int i = -2; i <= nx + 2; ++i) {
        if (w.pz) {
            U(i, -1) = U(i, nz - 1);
            U(i, -2) = U(i, nz - 2);
            U(i, nz) = U(i, 0);
            U(i, nz + 1) = U(i, 1);
            continue;
        }
        U(i, -1) = rb * U(i, 0);
        U(i, -2) = rb * U(i, std::min(1, nz - 1));
        U(i, nz) = rt * U(i, nz - 1);
        U(i, nz + 1) = rt * U(i, std::max(nz - 2, 0));
    }
    // W: tangential at the side walls (Johnson–Jackson for the solids per cell), normal at bottom/top.
    for (int k = 0; k <= nz; ++k) {
        if (w.px) {
            W(-1, k) = W(nx - 1, k);
            W(-2, k) = W(nx - 2, k);
            W(nx, k) = W(0, k);
            W(nx + 1, k) = W(1, k);
            continue;
        }
        for (int side = 0; side < 2; ++side) {
            const int inner = side == 0 ? 0 : nx - 1, ghost = side == 0 ? -1 : nx;
            const int inner2 = side == 0 ? std::min(1, nx - 1) : std::max(nx - 2, 0), ghost2 = side == 0 ? -2 : nx + 1;
            double r = tangential_factor(bc.face(0, side), solids, s.solids_wall);
            if (solids && s.solids_wall == SolidsWall::JohnsonJackson) {
                const int kc = std::min(k, nz - 1);
                const double c = s.jj_wall.slip_coefficient(std::max(w.eps(inner, kc), 1e-6), w.g0(inner, kc),
                                                            std::max(w.theta(inner, kc), 1e-12),
                                                            std::max(w.mu_s(inner, kc), 1e-12), s.phases.rho_s);
                const double half = 0.5 * c * w.dx;
                r = (1.0 - half) / (1.0 + half);
            }
            W(ghost, k) = r * W(inner, k);
            W(ghost2, k) = r * W(inner2, k);
        }
    }
    const bool inlet = bc.face(2, 0).kind == grid::BoundaryKind::Inlet;
    const bool outlet = bc.face(2, 1).kind == grid::BoundaryKind::PressureOutlet;
    for (int i = -2; i < nx + 2; ++i) {
        if (w.pz) {
            W(i, -1) = W(i, nz - 1);
            W(i, -2) = W(i, nz - 2);
            W(i, nz + 1) = W(i, 1);
            W(i, nz + 2) = W(i, std::min(2, nz));
            continue;
        }
        W(i, -1) = inlet ? W(i, 0) : -W(i, 1);
        W(i, -2) = inlet ? W(i, 0) : -W(i, std::min(2, nz));
        W(i, nz + 1) = outlet ? W(i, nz) : -W(i, nz - 1);
        W(i, nz + 2) = outlet ? W(i, nz) : -W(i, std::max(nz - 2, 0));
    }
}

void StepWork::resize(const grid::StaggeredGrid& g) {
    nx = g.n(0);
    nz = g.n(2);
    dx = g.h(0);
    dz = g.h(2);
    for (Padded* p : {&eps, &theta, &g0, &p_kin, &dp_kin, &P, &dP, &mu_kin, &mu_s, &lambda_s, &kappa, &gamma_coef,
                      &mu_gas, &dxx, &dzz, &dxz})
        *p = Padded(nx, nz);
    for (Phase* ph : {&gas, &solids}) {
        ph->ux = Padded(nx + 1, nz);
        ph->uz = Padded(nx, nz + 1);
        ph->mx = Padded(nx + 1, nz);
        ph->mz = Padded(nx, nz + 1);
    }
    fx.resize(g.face_count(0));
    fz.resize(g.face_count(2));
    inflow.assign(nx, 0.0);
}

void copy_periodic(const grid::StaggeredGrid& g, const StepWork& w, std::vector<double>* x_faces,
                   std::vector<double>* z_faces) {
    if (w.px && x_faces)
        for (int k = 0; k < w.nz; ++k) (*x_faces)[g.face(0, w.nx, 0, k)] = (*x_faces)[g.face(0, 0, 0, k)];
    if (w.pz && z_faces)
        for (int i = 0; i < w.nx; ++i) (*z_faces)[g.face(2, i, 0, w.nz)] = (*z_faces)[g.face(2, i, 0, 0)];
}

void fill_padded(const TfmSettings& s, const TfmState& st, double t, StepWork& w) {
    const auto& g = s.grid;
    w.px = s.bc.periodic(0);
    w.pz = s.bc.periodic(2);
    for (int k = 0; k < w.nz; ++k)
        for (int i = 0; i < w.nx; ++i) {
            const std::size_t c = g.cell(i, 0, k);
            w.eps(i, k) = st.eps_s[c];
            w.theta(i, k) = st.theta[c];
        }
    mirror_cells(w.eps, w.px, w.pz);
    mirror_cells(w.theta, w.px, w.pz);
    // Ghosts before the closures (the strain rate needs them); compute_closures refills them with
    // the Johnson–Jackson slip evaluated from this step's closures.
    for (int i = 0; i < w.nx; ++i)
        w.inflow[i] = s.bc.inflow(2, 0, g.face_position(0, i), g.face_position(0, i + 1), 0.0, g.length(1), t);
    for (Phase* ph : {&w.gas, &w.solids}) {
        const grid::FaceField& u = ph == &w.gas ? st.u_g : st.u_s;
        for (int k = 0; k < w.nz; ++k)
            for (int i = 0; i <= w.nx; ++i) ph->ux(i, k) = u[0][g.face(0, i, 0, k)];
        for (int k = 0; k <= w.nz; ++k)
            for (int i = 0; i < w.nx; ++i) ph->uz(i, k) = u[2][g.face(2, i, 0, k)];
        fill_velocity_ghosts(s, ph == &w.solids, w, *ph);
    }
}

void compute_strain_rate(StepWork& w) {
    const Padded& U = w.solids.ux;
    const Padded& W = w.solids.uz;
    auto shear = [&](int i, int k) { return (U(i, k) - U(i, k - 1)) / w.dz + (W(i, k) - W(i - 1, k)) / w.dx; };
    for (int k = 0; k < w.nz; ++k)
        for (int i = 0; i < w.nx; ++i) {
            w.dxx(i, k) = (U(i + 1, k) - U(i, k)) / w.dx;
            w.dzz(i, k) = (W(i, k + 1) - W(i, k)) / w.dz;
            w.dxz(i, k) = 0.125 * (shear(i, k) + shear(i + 1, k) + shear(i, k + 1) + shear(i + 1, k + 1));
        }
}

void compute_closures(const TfmSettings& s, StepWork& w) {
    const auto& set = s.ktgf;
    const auto& c = set.coefficients;
    const double rho = s.phases.rho_s, d = s.phases.d, e = c.e;
    const int nx = w.nx, nz = w.nz;
    std::visit(
        [&](const auto& rdf) {
            for (int k = 0; k < nz; ++k)
                for (int i = 0; i < nx; ++i) w.g0(i, k) = rdf.g0(std::clamp(w.eps(i, k), 0.0, kG0Cap));
        },
        set.rdf);
    auto visc = [&](const auto& mu_model, const auto& k_model, const auto& diss, const auto& fric) {
        for (int k = 0; k < nz; ++k)
            for (int i = 0; i < nx; ++i) {
                const double eps = std::max(w.eps(i, k), 0.0), g0 = w.g0(i, k), th = std::max(w.theta(i, k), 0.0);
                const double div = w.dxx(i, k) + w.dzz(i, k);
                w.p_kin(i, k) = c.c_p * set.pressure.p_s(eps, g0, th, rho, e);
                // The dilute parts of μ_s and κ_s stay finite as ε_s → 0, so μ_s/(ε_sρ_s) diverges in
                // empty cells; below kDilute they fade out quadratically (a numerical choice that
                // leaves every cell with ε_s ≥ 1e-3 untouched).
                const double ramp = eps < kDilute ? (eps / kDilute) * (eps / kDilute) : 1.0;
                w.mu_kin(i, k) = ramp * c.c_mu * mu_model.mu_s(eps, g0, th, rho, d, e);
                w.lambda_s(i, k) = c.c_lambda * set.bulk.lambda_s(eps, g0, th, rho, d, e);
                w.kappa(i, k) = ramp * c.c_kappa * k_model.kappa_s(eps, g0, th, rho, d, e);
                w.gamma_coef(i, k) = c.c_gamma * diss.gamma_over_theta(eps, g0, th, div, rho, d, e);
                const double i2d = ktgf::second_invariant_deviatoric_2d(w.dxx(i, k), w.dzz(i, k), w.dxz(i, k));
                w.mu_s(i, k) = w.mu_kin(i, k) + fric.mu_f(eps, i2d);
                w.mu_gas(i, k) = (1.0 - eps) * s.phases.mu_g;
            }
    };
    std::visit(visc, set.viscosity, set.conductivity, set.dissipation, set.friction);
    std::vector<double> eps(static_cast<std::size_t>(nx) * nz), P, dP;
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) eps[i + nx * k] = w.eps(i, k);
    solids_pressure(s, eps, w, P, dP);
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            w.P(i, k) = P[i + nx * k];
            w.dP(i, k) = dP[i + nx * k];
        }
    for (Padded* p : {&w.g0, &w.p_kin, &w.P, &w.dP, &w.mu_kin, &w.mu_s, &w.lambda_s, &w.kappa, &w.gamma_coef, &w.mu_gas})
        mirror_cells(*p, w.px, w.pz);
    fill_velocity_ghosts(s, false, w, w.gas);
    fill_velocity_ghosts(s, true, w, w.solids);
}

void solids_pressure(const TfmSettings& s, const std::vector<double>& eps, const StepWork& w, std::vector<double>& P,
                     std::vector<double>& dP) {
    const auto& set = s.ktgf;
    const double rho = s.phases.rho_s, e = set.coefficients.e, cp = set.coefficients.c_p;
    P.resize(eps.size());
    dP.resize(eps.size());
    std::visit(
        [&](const auto& rdf, const auto& fric) {
            for (int k = 0; k < w.nz; ++k)
                for (int i = 0; i < w.nx; ++i) {
                    const std::size_t c = static_cast<std::size_t>(i + w.nx * k);
                    const double ep = std::max(eps[c], 0.0), eg = std::min(ep, kG0Cap);
                    const double th = std::max(w.theta(i, k), 0.0);
                    const double g0 = rdf.g0(eg), dg0 = ep < kG0Cap ? rdf.dg0(eg) : 0.0;
                    P[c] = cp * set.pressure.p_s(ep, g0, th, rho, e) + fric.p_f(ep);
                    dP[c] = cp * set.pressure.dp_s_deps(ep, g0, dg0, th, rho, e) + fric.dp_f_deps(ep);
                }
        },
        set.rdf, set.friction);
}

// Face fractions and drag of the momentum equations. The staggered momentum control volume is
// made of the two half cells on either side of the face: its fraction is their mean (whose
// continuity is the mean of the two cells' continuity, which with the flux-form convection of
// tfm_momentum.cpp makes the update conservative) and its drag coefficient the mean of the two
// half cells' β at the face slip (at a settled bed's surface the face then carries the drag of the
// half cell that holds solids, and none from the empty one). eps_d, the TVD value upwinded by the
// old solids velocity, gives the old volume fluxes of the convection. Measured on the 4 × 80
// slugging column at U = 0.35 m/s (time-mean ΔP/W over 3 s, van Leer): 1.052 with the TVD value
// everywhere and advective convection, 1.007 with these choices.
void compute_drag(const TfmSettings& s, const DragLaw& law, StepWork& w) {
    const auto& g = s.grid;
    const auto lim = s.numerics.convection;
    const auto& ph = s.phases;
    const Padded &ugx = w.gas.ux, &ugz = w.gas.uz, &usx = w.solids.ux, &usz = w.solids.uz;
    law.visit([&](const auto& f) {
        auto beta = [&](double phi, double du, double dw) {
            if (!s.drag_enabled || phi <= 0.0) return 0.0;
            phi = std::min(phi, 0.7);
            const double slip = std::sqrt(du * du + dw * dw);
            const double re = ph.rho_g * ph.d * (1.0 - phi) * slip / ph.mu_g;
            return beta_from_F_d(f.F_d(phi, re), phi, ph.mu_g, ph.d);
        };
        for (int k = 0; k < w.nz; ++k)
            for (int i = w.x0(); i < w.nx; ++i) {
                const std::size_t fi = g.face(0, i, 0, k);
                const double phi =
                    grid::tvd_upwinded(lim, usx(i, k), w.eps(i - 2, k), w.eps(i - 1, k), w.eps(i, k), w.eps(i + 1, k));
                const double dw = 0.25 * (ugz(i - 1, k) - usz(i - 1, k) + ugz(i, k) - usz(i, k) + ugz(i - 1, k + 1) -
                                          usz(i - 1, k + 1) + ugz(i, k + 1) - usz(i, k + 1));
                w.fx.eps_d[fi] = phi;
                w.fx.eps_f[fi] = 0.5 * (w.eps(i - 1, k) + w.eps(i, k));
                const double du = ugx(i, k) - usx(i, k);
                w.fx.beta[fi] = 0.5 * (beta(w.eps(i - 1, k), du, dw) + beta(w.eps(i, k), du, dw));
            }
        for (int k = w.z0(); k <= (w.pz ? w.nz - 1 : w.nz); ++k)
            for (int i = 0; i < w.nx; ++i) {
                const std::size_t fi = g.face(2, i, 0, k);
                const double phi = k < w.nz ? grid::tvd_upwinded(lim, usz(i, k), w.eps(i, k - 2), w.eps(i, k - 1),
                                                                 w.eps(i, k), w.eps(i, k + 1))
                                            : w.eps(i, k - 1);
                const double du = 0.25 * (ugx(i, k - 1) - usx(i, k - 1) + ugx(i + 1, k - 1) - usx(i + 1, k - 1) +
                                          ugx(i, k) - usx(i, k) + ugx(i + 1, k) - usx(i + 1, k));
                w.fz.eps_d[fi] = phi;
                w.fz.eps_f[fi] = k < w.nz ? 0.5 * (w.eps(i, k - 1) + w.eps(i, k)) : phi;
                const double dw = ugz(i, k) - usz(i, k);
                w.fz.beta[fi] = k < w.nz ? 0.5 * (beta(w.eps(i, k - 1), du, dw) + beta(w.eps(i, k), du, dw))
                                         : beta(phi, du, dw);
            }
    });
    copy_periodic(g, w, &w.fx.eps_d, &w.fz.eps_d);
    copy_periodic(g, w, &w.fx.eps_f, &w.fz.eps_f);
    copy_periodic(g, w, &w.fx.beta, &w.fz.beta);
}

}  // namespace mlf::tfm::detail
