#pragma once
// Solids bulk viscosity, Lun et al. (1984):
//   λ_s = (4/3) ε_s² ρ_s d g₀ (1+e) √(Θ/π)
// Convention: enters τ_s = 2μ_s D_s + (λ_s − ⅔μ_s)(∇·u_s) I (MFiX stores λ_s − ⅔μ_s instead).
// Validity: as the Lun pressure. Reference: Lun et al., JFM 140:223 (1984); docs/physics/tfm.md §5.
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct BulkViscosityLun {
    static constexpr KtgfModelInfo info{"lun", "collisional bulk viscosity", "tau = 2 mu D + (lambda - 2/3 mu) div u I",
                                        "rapid flow", "Lun, Savage, Jeffrey & Chepurniy, JFM 140:223 (1984)"};

    template <class T>
    T lambda_s(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e) const {
        using std::sqrt;
        return (4.0 / 3.0) * eps * eps * rho_s * d * g0 * (1.0 + e) * sqrt(theta / 3.14159265358979323846);
    }
};

}  // namespace mlf::ktgf
