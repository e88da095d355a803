#pragma once
// Gas–particle terms of the granular energy equation (docs/physics/tfm.md §5):
//   damping:          J_vis = −3βΘ      (fluctuations relax against the gas through the mean drag β)
//   slip production:  J_slip = +81 ε_s μ_g² |u_g − u_s|² / (g₀ d³ ρ_s √(πΘ))     (Koch & Sangani 1999)
// Convention: β = 18μφ(1−φ)F_d/d² (docs/physics/conventions.md §1, Model A); both are sources of the
// (3/2)[∂(ε_sρ_sΘ)/∂t + ...] equation. Validity: the slip term is the Stokes-flow result for
// dense suspensions (Re ≪ 1, ε_s ≳ 0.1). Reference: Koch & Sangani, JFM 400:229 (1999);
// Gidaspow (1994) for the damping form.
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct GasDamping {
    static constexpr KtgfModelInfo info{"damping", "viscous damping -3 beta Theta", "beta = 18 mu phi (1-phi) F_d / d^2",
                                        "any", "Gidaspow, Multiphase Flow and Fluidization (1994)"};
    // Coefficient of Θ (the term is −coefficient·Θ), for an implicit sink.
    template <class T>
    T coefficient(const T& beta) const {
        return 3.0 * beta;
    }
};

struct SlipProductionKochSangani {
    static constexpr KtgfModelInfo info{"koch_sangani", "slip production 81 eps mu^2 |u_g-u_s|^2/(g0 d^3 rho sqrt(pi Theta))",
                                        "source of the (3/2) eps rho Theta equation", "Stokes flow, dense suspensions",
                                        "Koch & Sangani, JFM 400:229 (1999)"};

    template <class T>
    T production(const T& eps, const T& g0, const T& theta, const T& slip2, double mu_g, double rho_s,
                 double d) const {
        using std::sqrt;
        return 81.0 * eps * mu_g * mu_g * slip2 / (g0 * d * d * d * rho_s * sqrt(3.14159265358979323846 * theta));
    }
};

}  // namespace mlf::ktgf
