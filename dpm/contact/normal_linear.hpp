#pragma once
// Normal family "linear": the linear spring–dashpot (Cundall & Strack 1979, Géotechnique 29:47).
//
//   F_n = −(k_n δ + η_n v_n) n,   δ the overlap, v_n = (v_a − v_b)·n > 0 approaching, n from a to b
//
// η_n follows from the normal restitution e_n and the pair's effective mass (dpm/contact_model.hpp,
// either contact end), t_c = π/√(k_n/m_eff − β²), β = η_n/(2 m_eff). The tangential spring of this
// model is k_t = k_t_ratio k_n, η_t = eta_t_ratio η_n (MFiX defaults 2/7 and 1/2).
// Clip = true is the force-based contact end (Schwager & Pöschel 2007): F_n never attracts.
// Validity: any impact speed at which δ stays small against d (the run stops above max_overlap);
// the restitution is independent of the impact speed, unlike real spheres (see normal_hertz.hpp).
#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

template <bool Clip>
struct NormalLinear {
    static inline NormalForce force(const ContactCoefficients& c, double delta, double vn) {
        NormalForce f;
        f.elastic = c.k_n * delta;
        double fn = c.k_n * delta + c.eta_n * vn;
        if constexpr (Clip) fn = fn > 0.0 ? fn : 0.0;
        f.fn = fn;
        f.k_t = c.k_t;
        f.eta_t = c.eta_t;
        return f;
    }
    // Elastic energy of the normal spring, J.
    static inline double energy(const ContactCoefficients& c, double delta) { return 0.5 * c.k_n * delta * delta; }
    // Tangential stiffness at this overlap (for the stored energy of the tangential spring).
    static inline double tangential_stiffness(const ContactCoefficients& c, double) { return c.k_t; }
};

}  // namespace mlf::dpm
