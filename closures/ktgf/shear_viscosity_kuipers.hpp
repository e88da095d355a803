#pragma once
// Solids shear viscosity as used by the Kuipers group (Goldschmidt et al. 2001, Table 2): the
// Gidaspow grouping with the dilute viscosity multiplied by 1.01600, the second-Sonine (Enskog)
// correction, so that at e = 1 the expression is the Enskog value:
//   μ_s = [2·1.016 μ_dil/((1+e)g₀)] [1 + (4/5)(1+e)g₀ε_s]² + (4/5) ε_s² ρ_s d g₀ (1+e) √(Θ/π),
//   μ_dil = (5/96) ρ_s d √(πΘ).
// Convention, validity: as Gidaspow. Reference: Goldschmidt, Kuipers & van Swaaij, CES 56:571
// (2001), Table 2 (grouping to verify against the paper, docs/physics/tfm.md §5).
#include "closures/ktgf/shear_viscosity_gidaspow.hpp"

namespace mlf::ktgf {

struct ShearViscosityKuipers {
    static constexpr KtgfModelInfo info{"kuipers", "Enskog-consistent shear viscosity (dilute part x1.016)",
                                        "dynamic viscosity of the phase", "rapid flow",
                                        "Goldschmidt, Kuipers & van Swaaij, CES 56:571 (2001)"};
    static constexpr double kDiluteFactor = 1.01600;

    template <class T>
    T mu_s(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e) const {
        return gidaspow_form_viscosity(eps, g0, theta, rho_s, d, e, kDiluteFactor);
    }
};

}  // namespace mlf::ktgf
