#pragma once
// Solids (kinetic + collisional) pressure, Lun et al. (1984):
//   p_s = ε_s ρ_s Θ [1 + 2(1+e) ε_s g₀]
//   ∂p_s/∂ε_s |_Θ = ρ_s Θ [1 + ε_s(1+e)(4g₀ + 2g₀′ε_s)]
// Convention: Θ = ⅓⟨c·c⟩ [m²/s²], e = normal restitution coefficient; the result is multiplied by
// the closure set's prefactor c_p (1 for the theory; a fitted value from a closure file).
// Validity: rapid granular flow, ε_s below the frictional regime. Reference: Lun, Savage, Jeffrey
// & Chepurniy, JFM 140:223 (1984); docs/physics/tfm.md §5. (Syamlal's form keeps only the collisional part.)
#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct SolidsPressureLun {
    static constexpr KtgfModelInfo info{"lun", "kinetic + collisional solids pressure", "Theta = <c.c>/3",
                                        "rapid flow, below the frictional regime",
                                        "Lun, Savage, Jeffrey & Chepurniy, JFM 140:223 (1984)"};

    template <class T>
    T p_s(const T& eps, const T& g0, const T& theta, double rho_s, double e) const {
        return eps * rho_s * theta * (1.0 + 2.0 * (1.0 + e) * eps * g0);
    }
    template <class T>
    T dp_s_deps(const T& eps, const T& g0, const T& dg0, const T& theta, double rho_s, double e) const {
        return rho_s * theta * (1.0 + eps * (1.0 + e) * (4.0 * g0 + 2.0 * dg0 * eps));
    }
};

}  // namespace mlf::ktgf
