#pragma once
// Granular conductivity as used by the Kuipers group: the Gidaspow grouping with the dilute
// conductivity multiplied by 1.02513 (second-Sonine Enskog value at e = 1):
//   κ_s = [2·1.02513 κ_dil/((1+e)g₀)] [1 + (6/5)(1+e)g₀ε_s]² + 2 ε_s² ρ_s d g₀ (1+e) √(Θ/π).
// Reference: Goldschmidt, Kuipers & van Swaaij, CES 56:571 (2001), Table 2 (verify against the
// paper, docs/physics/tfm.md §5).
#include "closures/ktgf/conductivity_gidaspow.hpp"

namespace mlf::ktgf {

struct ConductivityKuipers {
    static constexpr KtgfModelInfo info{"kuipers", "Enskog-consistent conductivity (dilute part x1.02513)",
                                        "flux = -kappa grad Theta", "rapid flow",
                                        "Goldschmidt, Kuipers & van Swaaij, CES 56:571 (2001)"};
    static constexpr double kDiluteFactor = 1.02513;

    template <class T>
    T kappa_s(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e) const {
        return gidaspow_form_conductivity(eps, g0, theta, rho_s, d, e, kDiluteFactor);
    }
};

}  // namespace mlf::ktgf
