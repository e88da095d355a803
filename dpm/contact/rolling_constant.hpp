#pragma once
// Rolling family "constant": constant directional torque (model A of Ai, Chen, Rotter & Ooi 2011,
// Powder Technol. 206:269; LIGGGHTS' `rolling_friction cdt`).
//
//   M_r,a = −μ_r R* |F_n| ω_rel/|ω_rel|,  M_r,b = −M_r,a,  ω_rel = ω_a − ω_b (ω_b = 0 at a wall)
//
// μ_r the (dimensionless) rolling friction coefficient, R* the effective radius. The torque acts
// against the relative rotation; so that it cannot reverse ω_rel within one step (the chatter of a
// discontinuous torque about ω_rel = 0), its magnitude is capped at |ω_rel|/(Δt (1/I_a + 1/I_b)),
// which brings a pair to relative rest in one step instead. Validity: a resistance that does not
// depend on the rolling speed (Ai et al.'s model A); it has no elastic part, so a pile at rest
// keeps ω_rel = 0 only through the cap.
#include <cmath>

#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

struct RollingConstant {
    // Torque on a in m (on b: −m); with Measure adds the energy it took out, −M·ω_rel Δt ≥ 0.
    template <bool Measure>
    static inline void torque(const ContactCoefficients& c, double fn, const double* wa, const double* wb,
                              double inv_ia, double inv_ib, double dt, double* m, double& dissipated) {
        const double rx = wa[0] - wb[0], ry = wa[1] - wb[1], rz = wa[2] - wb[2];
        const double w = std::sqrt(rx * rx + ry * ry + rz * rz);
        if (!(w > 0.0)) {
            m[0] = m[1] = m[2] = 0.0;
            return;
        }
        const double cap = w / (dt * (inv_ia + inv_ib));
        const double mag = std::fmin(c.mu_r * c.r_eff * std::fabs(fn), cap);
        const double s = -mag / w;
        m[0] = s * rx, m[1] = s * ry, m[2] = s * rz;
        if constexpr (Measure) dissipated += mag * w * dt;
    }
};

}  // namespace mlf::dpm
