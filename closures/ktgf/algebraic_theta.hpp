#pragma once
// Algebraic (local-equilibrium) granular temperature: production = dissipation with convection,
// diffusion and gas terms neglected (docs/physics/tfm.md §5). With
//   p_s = (K₁ε_s + ρ_s)ε_sΘ,  λ_s = K₂ε_s√Θ,  μ_s = K₃ε_s√Θ,  γ_s = K₄ε_s²Θ^(3/2),
//   K₁ = 2(1+e)ρ_s g₀,   K₄ = 12(1−e²)ρ_s g₀/(d√π),
//   K₃ = ½dρ_s[(√π/(3(3−e)))(f + 0.4(1+e)(3e−1)ε_s g₀) + 1.6ε_s g₀(1+e)/√π],
//   K₂ = 4dρ_s(1+e)ε_s g₀/(3√π) − ⅔K₃,
//   √Θ = [−(K₁ε_s+ρ_s')trD + √((K₁ε_s+ρ_s')²tr²D + 4K₄ε_s(K₂tr²D + 2K₃tr(D²)))]/(2K₄ε_s),
// where ρ_s' = ρ_s keeps the kinetic pressure with f = 1 (OpenFOAM form) and ρ_s' = 0 drops it with
// f = ½(3e+1) (MFiX ALGEBRAIC form). Validity: dense, slowly varying flows where production and
// dissipation balance locally. Reference: Syamlal, Rogers & O'Brien, MFIX documentation (1993);
// van Wachem et al., AIChE J. 47:1035 (2001).
#include <algorithm>
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct AlgebraicTheta {
    static constexpr KtgfModelInfo info{"algebraic", "local equilibrium Theta (production = dissipation)",
                                        "tr D = div u_s, tr(D^2) = D:D", "dense, slowly varying flow",
                                        "Syamlal, Rogers & O'Brien, MFIX documentation (1993)"};
    bool mfix_form = false;  // false: OpenFOAM (kinetic pressure kept, f = 1); true: MFiX (dropped, f = (3e+1)/2)

    template <class T>
    T theta(const T& eps, const T& g0, const T& tr_d, const T& tr_d2, double rho_s, double d, double e) const {
        using std::sqrt;
        constexpr double sqrt_pi = 1.7724538509055160273;
        const double f = mfix_form ? 0.5 * (3.0 * e + 1.0) : 1.0;
        const double rho_kin = mfix_form ? 0.0 : rho_s;
        const T K1 = 2.0 * (1.0 + e) * rho_s * g0;
        const T K4 = 12.0 * (1.0 - e * e) * rho_s * g0 / (d * sqrt_pi);
        const T K3 = 0.5 * d * rho_s *
                     ((sqrt_pi / (3.0 * (3.0 - e))) * (f + 0.4 * (1.0 + e) * (3.0 * e - 1.0) * eps * g0) +
                      1.6 * eps * g0 * (1.0 + e) / sqrt_pi);
        const T K2 = 4.0 * d * rho_s * (1.0 + e) * eps * g0 / (3.0 * sqrt_pi) - (2.0 / 3.0) * K3;
        const T a = K1 * eps + rho_kin;
        const T disc = a * a * tr_d * tr_d + 4.0 * K4 * eps * (K2 * tr_d * tr_d + 2.0 * K3 * tr_d2);
        const T root = (-a * tr_d + sqrt(disc > 0.0 ? disc : T(0.0))) / (2.0 * K4 * eps);
        return root * root;
    }
};

}  // namespace mlf::ktgf
