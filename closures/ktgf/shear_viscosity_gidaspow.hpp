#pragma once
// Solids shear viscosity, Gidaspow (1994):
//   μ_s = [2μ_dil/((1+e)g₀)] [1 + (4/5)(1+e)g₀ε_s]² + (4/5) ε_s² ρ_s d g₀ (1+e) √(Θ/π),
//   μ_dil = (5/96) ρ_s d √(πΘ).
// Convention: dynamic viscosity [Pa s] of the solids phase (not per unit ε_s). Validity: rapid flow,
// moderately dense; the dilute term diverges as g₀ ε_s → 0 only through 1/g₀ (finite).
// Reference: Gidaspow, Multiphase Flow and Fluidization (1994); docs/physics/tfm.md §5.
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

// Shared by the Gidaspow and Kuipers-group forms: the dilute part scaled by `dilute_factor`.
template <class T>
T gidaspow_form_viscosity(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e,
                          double dilute_factor) {
    using std::sqrt;
    constexpr double pi = 3.14159265358979323846;
    const T mu_dil = dilute_factor * (5.0 / 96.0) * rho_s * d * sqrt(pi * theta);
    const T f = 1.0 + 0.8 * (1.0 + e) * g0 * eps;
    return 2.0 * mu_dil / ((1.0 + e) * g0) * f * f + 0.8 * eps * eps * rho_s * d * g0 * (1.0 + e) * sqrt(theta / pi);
}

struct ShearViscosityGidaspow {
    static constexpr KtgfModelInfo info{"gidaspow", "Gidaspow (1994) shear viscosity", "dynamic viscosity of the phase",
                                        "rapid flow", "Gidaspow, Multiphase Flow and Fluidization (1994)"};

    template <class T>
    T mu_s(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e) const {
        return gidaspow_form_viscosity(eps, g0, theta, rho_s, d, e, 1.0);
    }
};

}  // namespace mlf::ktgf
