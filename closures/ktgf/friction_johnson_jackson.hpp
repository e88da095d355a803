#pragma once
// Frictional stress of Johnson & Jackson (1987) in the OpenFOAM form (docs/physics/tfm.md §5):
//   p_f = Fr (ε_s − ε_min)^η / max(ε_max − ε_s, δ)^p  for ε_s > ε_min
//   μ_f = 0.5 s · p_f sin φ_f   (OpenFOAM's ν_f = 0.5 p_f sinφ_f/ρ_s times ρ_s; the quirk assumes a unit
//                               strain rate, kept here as published)
// Defaults: the OpenFOAM tutorial values Fr = 0.05 Pa, η = 2, p = 5, φ_f = 28.5°, ε_min = 0.5,
// ε_max = 0.62, δ = 1e-3 (keeps p_f finite beyond ε_max). Validity: dense quasi-static flow.
// Reference: Johnson & Jackson, JFM 176:67 (1987); OpenFOAM JohnsonJacksonFrictionalStress.
#include <algorithm>
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct FrictionJohnsonJackson {
    static constexpr KtgfModelInfo info{"johnson_jackson", "Fr (eps-eps_min)^eta/(eps_max-eps)^p frictional pressure",
                                        "adds to p_s and mu_s", "dense quasi-static flow, eps_s > eps_min",
                                        "Johnson & Jackson, JFM 176:67 (1987); OpenFOAM"};
    double Fr = 0.05;
    double eta = 2.0;
    double p = 5.0;
    double phi_f_deg = 28.5;
    double eps_min = 0.5;
    double eps_max = 0.62;
    double delta = 1e-3;

    template <class T>
    T p_f(const T& eps_s) const {
        using std::pow;
        if (!(eps_s > eps_min)) return T(0.0);
        const T gap = eps_max - eps_s > delta ? T(eps_max - eps_s) : T(delta);
        return Fr * pow(eps_s - eps_min, eta) / pow(gap, p);
    }
    template <class T>
    T dp_f_deps(const T& eps_s) const {
        using std::pow;
        if (!(eps_s > eps_min)) return T(0.0);
        const bool capped = !(eps_max - eps_s > delta);
        const T gap = capped ? T(delta) : T(eps_max - eps_s);
        const T num = pow(eps_s - eps_min, eta);
        T d = Fr * eta * pow(eps_s - eps_min, eta - 1.0) / pow(gap, p);
        if (!capped) d = d + Fr * num * p / pow(gap, p + 1.0);
        return d;
    }
    template <class T>
    T mu_f(const T& eps_s, const T& /*i2d*/) const {
        return 0.5 * p_f(eps_s) * std::sin(phi_f_deg * 3.14159265358979323846 / 180.0);
    }
};

// No frictional stress (dilute scenes, or tests of the kinetic part alone).
struct FrictionNone {
    static constexpr KtgfModelInfo info{"none", "no frictional stress", "-", "dilute flow only", "-"};
    template <class T>
    T p_f(const T&) const {
        return T(0.0);
    }
    template <class T>
    T dp_f_deps(const T&) const {
        return T(0.0);
    }
    template <class T>
    T mu_f(const T&, const T&) const {
        return T(0.0);
    }
};

}  // namespace mlf::ktgf
