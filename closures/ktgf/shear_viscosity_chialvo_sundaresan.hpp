#pragma once
// Solids shear viscosity of Chialvo & Sundaresan (2013, Phys. Fluids 25, 070603): the Enskog
// viscosity of inelastic spheres in the form of Garzó & Dufty (1999, Phys. Rev. E 59, 5895; first
// Sonine approximation with c* = 0) evaluated with the radial distribution function that
// Chialvo & Sundaresan extend by a term diverging at the (friction-dependent) jamming fraction φ_c:
//   g = g₀ + α₂ ε_s² / (φ_c − ε_s)^{3/2},  α₂ = 0.58         (g₀ the closure set's, Carnahan–Starling)
//   μ_s = (5√π/96) ρ_s d √Θ [η_k* (1 + (4/5)(1+e) ε_s g) + (384/(25π)) (1+e) ε_s² g]
//   η_k* = [1 − (2/5)(1+e)(1−3e) ε_s g] / [g (1 − (1−e)²/4 − (5/24)(1−e²))]
// At e = 1 this is the elastic Enskog viscosity η₀[1/g + (16/5)ε_s + (64/25)(1 + 12/π)ε_s² g];
// the collisional part equals Gidaspow's. φ_c is a coefficient of the closure set (the fit of the
// "ktgf" stage finds it from the DEM shear scenes; docs/validation/ktgf.md); φ_c − ε_s is floored
// at 0.01 so that the TFM stays finite in packed cells (the frictional model carries them).
// Convention: dynamic viscosity [Pa s] of the solids phase (not per unit ε_s). Validity: rapid,
// dilute to dense collisional flow below jamming.
// α₂ = 0.58 and the 3/2 power as in the Princeton group's implementation of the model
// (github.com/skyopener/CFDEM-PRINCETON, ChialvoSundaresanRadial.C).
#include <algorithm>
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

template <class T, class P>
T chialvo_sundaresan_viscosity(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e,
                               const P& phi_c) {
    using std::pow;
    using std::sqrt;
    constexpr double pi = 3.14159265358979323846;
    T gap = phi_c - eps;
    if (gap < T(0.01)) gap = T(0.01);
    const T g = g0 + 0.58 * eps * eps / pow(gap, 1.5);
    const double nu = 1.0 - 0.25 * (1.0 - e) * (1.0 - e) - 5.0 / 24.0 * (1.0 - e * e);
    const T eta_k = (1.0 - 0.4 * (1.0 + e) * (1.0 - 3.0 * e) * eps * g) / (g * nu);
    const T eta = eta_k * (1.0 + 0.8 * (1.0 + e) * eps * g) + 384.0 / (25.0 * pi) * (1.0 + e) * eps * eps * g;
    return 5.0 * sqrt(pi) / 96.0 * rho_s * d * sqrt(theta) * eta;
}

struct ShearViscosityChialvoSundaresan {
    static constexpr KtgfModelInfo info{
        "chialvo_sundaresan",
        "Chialvo & Sundaresan (2013): Garzo-Dufty Enskog viscosity with g diverging at the jamming fraction phi_c",
        "dynamic viscosity of the phase; phi_c from the closure coefficients", "rapid flow below jamming",
        "Chialvo & Sundaresan, Phys. Fluids 25, 070603 (2013); Garzo & Dufty, PRE 59, 5895 (1999)"};
    double phi_c = 0.636;  // jamming fraction (frictionless random close packing by default)

    template <class T>
    T mu_s(const T& eps, const T& g0, const T& theta, double rho_s, double d, double e) const {
        return chialvo_sundaresan_viscosity(eps, g0, theta, rho_s, d, e, phi_c);
    }
};

}  // namespace mlf::ktgf
