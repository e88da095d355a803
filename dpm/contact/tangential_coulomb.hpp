#pragma once
// Tangential family "coulomb": a Coulomb-limited linear spring with history (Cundall & Strack
// 1979) plus a tangential dashpot.
//
//   F_t = −k_t ξ − η_t v_t,  |F_t| ≤ μ |F_n|;  sliding: F_t = μ|F_n| F_t/|F_t|, ξ = −(F_t + η_t v_t)/k_t
//
// ξ is the tangential spring, advanced with the half-step relative contact velocity,
// ξ(t+Δt) = R ξ(t) + Δt v_t(t+Δt/2), R rotating it into the current tangent plane at fixed length;
// v_t in the dashpot is the velocity predicted at t+Δt (dpm/dem_system.hpp). k_t and η_t come from
// the normal family (linear: k_t = k_t_ratio k_n; hertz: Mindlin's k_t ∝ δ^{1/2}). ξ lives with the
// pair's neighbour-list entry (3 doubles) and survives list rebuilds; it is zeroed when the pair
// separates. Validity: quasi-static Coulomb friction with a constant μ; the spring length scale
// μ F_n/k_t must stay small against d.
#include <cmath>

#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

struct TangentialCoulomb {
    // `vh`: relative contact velocity of a with respect to b at the half step; `vp`: predicted at
    // t+Δt; `vn` = vp·n. Returns the force on a in ft; with Measure, adds the energy the dashpot
    // and the sliding took out of the pair over this step to `dissipated`.
    template <bool Measure>
    static inline void force(const ContactCoefficients& c, const NormalForce& nf, double nx, double ny, double nz,
                             const double* vh, const double* vp, double vn, double dt, double* h, double* ft,
                             double& dissipated) {
        const double vtx = vp[0] - vn * nx, vty = vp[1] - vn * ny, vtz = vp[2] - vn * nz;
        const double vhn = vh[0] * nx + vh[1] * ny + vh[2] * nz;
        const double shx = vh[0] - vhn * nx, shy = vh[1] - vhn * ny, shz = vh[2] - vhn * nz;
        // Rotate the spring into the current tangent plane, keeping its length.
        double hx = h[0], hy = h[1], hz = h[2];
        const double h2 = hx * hx + hy * hy + hz * hz;
        if (h2 > 0.0) {
            const double hn = hx * nx + hy * ny + hz * nz;
            hx -= hn * nx, hy -= hn * ny, hz -= hn * nz;
            const double p2 = hx * hx + hy * hy + hz * hz;
            if (p2 > 0.0) {
                const double s = std::sqrt(h2 / p2);
                hx *= s, hy *= s, hz *= s;
            }
        }
        const double rx = hx, ry = hy, rz = hz;  // ξ(t) in the current tangent plane
        hx += shx * dt, hy += shy * dt, hz += shz * dt;
        const double k_t = nf.k_t, eta_t = nf.eta_t;
        double ftx = -k_t * hx - eta_t * vtx, fty = -k_t * hy - eta_t * vty, ftz = -k_t * hz - eta_t * vtz;
        const double limit = c.mu * std::fabs(nf.fn);
        const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
        if (ft2 > limit * limit) {
            if (limit > 0.0 && k_t > 0.0) {
                const double s = limit / std::sqrt(ft2);
                ftx *= s, fty *= s, ftz *= s;
                hx = -(ftx + eta_t * vtx) / k_t;
                hy = -(fty + eta_t * vty) / k_t;
                hz = -(ftz + eta_t * vtz) / k_t;
            } else {
                ftx = fty = ftz = 0.0;
                hx = hy = hz = 0.0;
            }
        }
        if constexpr (Measure) {
            // Work of F_t over the step minus the change of the spring energy, with the spring part
            // of F_t taken at the step's midpoint, −k (ξ(t) + ξ(t+Δt))/2 (velocity Verlet applies the
            // force on both sides of the step): exactly η_t v_t·v_t Δt while sticking, the slip
            // work k ξ̄·(ξ_trial − ξ(t+Δt)) while sliding.
            const double e_new = 0.5 * k_t * (hx * hx + hy * hy + hz * hz);
            const double gx = ftx - 0.5 * k_t * (rx - hx), gy = fty - 0.5 * k_t * (ry - hy), gz = ftz - 0.5 * k_t * (rz - hz);
            dissipated += -(gx * shx + gy * shy + gz * shz) * dt - (e_new - 0.5 * k_t * h2);
        }
        h[0] = hx, h[1] = hy, h[2] = hz;
        ft[0] = ftx, ft[1] = fty, ft[2] = ftz;
    }
    // Elastic energy of the spring ξ at stiffness k_t, J.
    static inline double energy(double k_t, const double* h) { return 0.5 * k_t * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]); }
};

}  // namespace mlf::dpm
