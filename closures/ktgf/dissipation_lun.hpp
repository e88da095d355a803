#pragma once
// Collisional dissipation of granular energy, Lun et al. (1984) / Gidaspow (1994):
//   γ_s = 12(1 − e²) ε_s² ρ_s g₀ Θ^(3/2) / (d√π)      [W/m³]
// Convention: a sink in (3/2)[∂(ε_sρ_sΘ)/∂t + ...]. With it a homogeneous cooling state follows
// Haff's law Θ = Θ₀/(1+t/t₀)², 1/t₀ = 4(1−e²)ε_s g₀ √Θ₀/(d√π) (docs/physics/tfm.md §5).
// Reference: Lun et al., JFM 140:223 (1984); Gidaspow (1994).
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct DissipationLun {
    static constexpr KtgfModelInfo info{"lun", "collisional dissipation 12(1-e^2) eps^2 rho g0 Theta^1.5/(d sqrt(pi))",
                                        "sink of the (3/2) eps rho Theta equation", "rapid flow",
                                        "Lun et al., JFM 140:223 (1984); Gidaspow (1994)"};

    // γ_s/Θ, so that a solver can treat the sink implicitly (γ = coefficient·Θ).
    template <class T>
    T gamma_over_theta(const T& eps, const T& g0, const T& theta, const T& /*div_u*/, double rho_s, double d,
                       double e) const {
        using std::sqrt;
        return 12.0 * (1.0 - e * e) * eps * eps * rho_s * g0 * sqrt(theta) / (d * 1.7724538509055160273);
    }
    template <class T>
    T gamma_s(const T& eps, const T& g0, const T& theta, const T& div_u, double rho_s, double d, double e) const {
        return gamma_over_theta(eps, g0, theta, div_u, rho_s, d, e) * theta;
    }
};

}  // namespace mlf::ktgf
