#pragma once
// Granular conductivity, Gidaspow (1994):
//   κ_s = [2κ_dil/((1+e)g₀)] [1 + (6/5)(1+e)g₀ε_s]² + 2 ε_s² ρ_s d g₀ (1+e) √(Θ/π),
//   κ_dil = (75/384) ρ_s d √(πΘ).
// Convention: the flux of fluctuation energy is −κ_s ∇Θ in the (3/2)ε_sρ_sΘ equation.
// Validity: rapid flow. Reference: Gidaspow, Multiphase Flow and Fluidization (1994); docs/physics/tfm.md §5.
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

template <class T>
T gidaspow_form_conductivity(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e,
                             double dilute_factor) {
    using std::sqrt;
    constexpr double pi = 3.14159265358979323846;
    const T k_dil = dilute_factor * (75.0 / 384.0) * rho_s * d * sqrt(pi * theta);
    const T f = 1.0 + 1.2 * (1.0 + e) * g0 * eps;
    return 2.0 * k_dil / ((1.0 + e) * g0) * f * f + 2.0 * eps * eps * rho_s * d * g0 * (1.0 + e) * sqrt(theta / pi);
}

struct ConductivityGidaspow {
    static constexpr KtgfModelInfo info{"gidaspow", "Gidaspow (1994) granular conductivity", "flux = -kappa grad Theta",
                                        "rapid flow", "Gidaspow, Multiphase Flow and Fluidization (1994)"};

    template <class T>
    T kappa_s(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e) const {
        return gidaspow_form_conductivity(eps, g0, theta, rho_s, d, e, 1.0);
    }
};

}  // namespace mlf::ktgf
