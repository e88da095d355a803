#pragma once
// Collisional dissipation in the Jenkins–Savage form used by the Kuipers group:
//   γ_s = 3(1 − e²) ε_s² ρ_s g₀ Θ [(4/d)√(Θ/π) − ∇·u_s]
// It equals the Lun form when ∇·u_s = 0 and adds a compression term. Convention: as DissipationLun.
// Reference: Jenkins & Savage, JFM 130:187 (1983); Kuipers et al., CES 47:1913 (1992);
// docs/physics/tfm.md §5.
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct DissipationJenkinsSavage {
    static constexpr KtgfModelInfo info{"jenkins_savage", "3(1-e^2) eps^2 rho g0 Theta [(4/d) sqrt(Theta/pi) - div u]",
                                        "sink of the (3/2) eps rho Theta equation", "rapid flow",
                                        "Jenkins & Savage, JFM 130:187 (1983); Kuipers et al., CES 47:1913 (1992)"};

    template <class T>
    T gamma_over_theta(const T& eps, const T& g0, const T& theta, const T& div_u, double rho_s, double d,
                       double e) const {
        using std::sqrt;
        return 3.0 * (1.0 - e * e) * eps * eps * rho_s * g0 *
               ((4.0 / d) * sqrt(theta / 3.14159265358979323846) - div_u);
    }
    template <class T>
    T gamma_s(const T& eps, const T& g0, const T& theta, const T& div_u, double rho_s, double d, double e) const {
        return gamma_over_theta(eps, g0, theta, div_u, rho_s, d, e) * theta;
    }
};

}  // namespace mlf::ktgf
