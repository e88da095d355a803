#pragma once
// Frictional stress for dense zones, MFiX default: the P* pressure with Schaeffer's viscosity.
//   P* = A (ε_g* − ε_g)^n   for ε_g < ε_g*, else 0;   A = 10²⁴ Pa, n = 10, ε_g* = 0.4 (ε_s* = 0.6)
//   dP*/dε_s = n A (ε_g* − ε_g)^(n−1)
//   μ_f = P* sin φ_f / (2√I₂D), capped at μ_max = 100 Pa s (MFiX); I₂D = ½ D′:D′, D′ the deviator
// of D_s. Convention: p_f, μ_f add to the kinetic p_s, μ_s. Validity: quasi-static dense flow,
// ε_s ≥ ε_s*; the cap stands in for μ_f → ∞ when unsheared (docs/physics/tfm.md §5 failure table).
// Reference: Schaeffer, J. Diff. Eq. 66:19 (1987); Syamlal, Rogers & O'Brien, MFIX documentation
// (1993) for P*.
#include <algorithm>
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

// Second invariant of the deviatoric strain rate for a 2D (x–z) field, D_yy = 0:
//   I₂D = (1/6)[(Dxx−Dyy)² + (Dyy−Dzz)² + (Dzz−Dxx)²] + Dxz².
template <class T>
T second_invariant_deviatoric_2d(const T& dxx, const T& dzz, const T& dxz) {
    return ((dxx * dxx) + (dzz * dzz) + (dzz - dxx) * (dzz - dxx)) / 6.0 + dxz * dxz;
}

struct FrictionSchaeffer {
    static constexpr KtgfModelInfo info{"schaeffer", "MFiX P* = 1e24 (eps_g* - eps_g)^10 Pa + Schaeffer viscosity (capped)",
                                        "adds to p_s and mu_s", "quasi-static dense flow, eps_s >= eps_s*",
                                        "Schaeffer, J. Diff. Eq. 66:19 (1987); MFIX documentation (1993)"};
    double A = 1e24;                 // Pa
    double n = 10.0;
    double eps_g_star = 0.4;         // onset of friction (eps_s* = 1 - eps_g_star)
    double phi_f_deg = 28.5;         // angle of internal friction [deg]
    double mu_max = 100.0;           // Pa s cap

    template <class T>
    T p_f(const T& eps_s) const {
        using std::pow;
        const T x = eps_g_star - (1.0 - eps_s);
        return x > 0.0 ? A * pow(x, n) : T(0.0);
    }
    template <class T>
    T dp_f_deps(const T& eps_s) const {
        using std::pow;
        const T x = eps_g_star - (1.0 - eps_s);
        return x > 0.0 ? n * A * pow(x, n - 1.0) : T(0.0);
    }
    template <class T>
    T mu_f(const T& eps_s, const T& i2d) const {
        using std::sqrt;
        const T p = p_f(eps_s);
        if (!(p > 0.0)) return T(0.0);
        const double s = std::sin(phi_f_deg * 3.14159265358979323846 / 180.0);
        const T mu = p * s / (2.0 * sqrt(i2d > 1e-30 ? i2d : T(1e-30)));
        return mu < mu_max ? mu : T(mu_max);
    }
};

}  // namespace mlf::ktgf
