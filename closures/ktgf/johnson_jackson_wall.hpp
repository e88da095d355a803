#pragma once
// Johnson–Jackson partial-slip wall for the solids (specularity φ′, wall restitution e_w):
//   slip:  ∂u_t/∂n = −u_t · π ε_s g₀ φ′ √(3Θ) / (6 ν_s ε_s,max),   ν_s = μ_s/ρ_s
//   Θ:     κ_s ∂Θ/∂n = (π√3/6) φ′ ρ_s ε_s g₀ √Θ |u_sl|² / ε_s,max − (π√3/4)(1 − e_w²) ρ_s ε_s g₀ Θ^(3/2) / ε_s,max
// n is the outward normal of the flow domain (pointing into the wall), as in OpenFOAM's
// JohnsonJacksonParticleSlip/Theta; ν_s = μ_s/ρ_s follows from the stress balance
// μ_s ∂u/∂n = −(π/6)φ′ρ_s ε_s g₀ √(3Θ) u/ε_max. Validity: φ′ = 0 is free slip, φ′ → 1 approaches
// no slip for dense flow. Reference: Johnson & Jackson, JFM 176:67 (1987); docs/physics/tfm.md §5.
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct JohnsonJacksonWall {
    static constexpr KtgfModelInfo info{"johnson_jackson", "partial-slip wall with specularity and wall restitution",
                                        "d/dn outward normal", "0 <= specularity <= 1",
                                        "Johnson & Jackson, JFM 176:67 (1987)"};
    double specularity = 0.5;
    double e_w = 0.9;
    double eps_max = 0.63;

    // c in ∂u_t/∂n = −c u_t  [1/m].
    template <class T>
    T slip_coefficient(const T& eps, const T& g0, const T& theta, const T& mu_s, double rho_s) const {
        using std::sqrt;
        const T nu = mu_s / rho_s;
        return 3.14159265358979323846 * eps * g0 * specularity * sqrt(3.0 * theta) / (6.0 * nu * eps_max);
    }
    // κ_s ∂Θ/∂n [W/m²]: production by wall slip minus wall dissipation.
    template <class T>
    T theta_flux(const T& eps, const T& g0, const T& theta, const T& slip_speed, double rho_s) const {
        using std::sqrt;
        const double c = 3.14159265358979323846 * std::sqrt(3.0);
        return c / 6.0 * specularity * rho_s * eps * g0 * sqrt(theta) * slip_speed * slip_speed / eps_max -
               c / 4.0 * (1.0 - e_w * e_w) * rho_s * eps * g0 * theta * sqrt(theta) / eps_max;
    }
};

}  // namespace mlf::ktgf
