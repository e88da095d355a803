#pragma once
// koch_hill_like: the Koch–Hill review form (docs/physics/drag.md §2.5, closures/drag/koch_hill.hpp) with
// its coefficients free. Native F_t, radius-based Re (hence the ½):
//   F0 = [1 + c_sqrt √(φ/2) + c_log φ ln φ + c_lin φ] / [1 + d1 φ + d2 φ² + d3 φ³]   (φ < 0.4)
//   F0 = c_dense φ/(1−φ)³                                                       (φ ≥ 0.4)
//   F3 = f3_0 + f3_phi φ + f3_eps5/(1−φ)⁵
//   F_t = F0 + ½ F3 Re,   F_d = (1−φ) F_t
// Stokes part rational in φ, inertial part linear in Re. Published values (the 16.14 variant):
// Hill, Koch & Ladd, JFM 448:213 and 448:243 (2001); Koch & Hill, Annu. Rev. Fluid Mech. 33:619 (2001).
// The switch at φ = 0.4 is kept fixed: a fit moves the branches, not where they meet.
#include <array>
#include <cmath>

#include "closures/drag/forms/form_parameter.hpp"

namespace mlf::drag {

struct KochHillLike {
    static constexpr std::string_view name = "koch_hill_like";
    static constexpr std::string_view description =
        "Koch-Hill: rational Stokes part F0(phi) + inertial part linear in Re (native F_t)";
    static constexpr std::array<FormParameter, 10> parameters{{
        {"c_sqrt", 3.0, "coefficient of sqrt(phi/2) in the F0 numerator"},
        {"c_log", 135.0 / 64.0, "coefficient of phi ln(phi) in the F0 numerator"},
        {"c_lin", 16.14, "coefficient of phi in the F0 numerator"},
        {"d1", 0.681, "coefficient of phi in the F0 denominator"},
        {"d2", -8.48, "coefficient of phi^2 in the F0 denominator"},
        {"d3", 8.16, "coefficient of phi^3 in the F0 denominator"},
        {"c_dense", 10.0, "Carman-Kozeny constant of the dense branch (phi >= 0.4)"},
        {"f3_0", 0.0673, "constant term of F3"},
        {"f3_phi", 0.212, "coefficient of phi in F3"},
        {"f3_eps5", 0.0232, "coefficient of 1/(1-phi)^5 in F3"},
    }};
    static constexpr std::array<std::string_view, 5> default_free{"c_lin", "c_dense", "f3_0", "f3_phi", "f3_eps5"};

    // p: every parameter, in the order of `parameters`.
    template <class T>
    static T F_d(const T& phi, const T& re, const T* p) {
        using std::log;
        using std::pow;
        using std::sqrt;
        const T eps = 1.0 - phi;
        T F0;
        if (phi >= 0.4) {
            F0 = p[6] * phi / (eps * eps * eps);
        } else if (phi <= 0.0) {
            F0 = T(1.0);
        } else {
            const T num = 1.0 + p[0] * sqrt(phi / 2.0) + p[1] * phi * log(phi) + p[2] * phi;
            const T den = 1.0 + p[3] * phi + p[4] * phi * phi + p[5] * phi * phi * phi;
            F0 = num / den;
        }
        const T F3 = p[7] + p[8] * phi + p[9] / pow(eps, 5);
        return eps * (F0 + 0.5 * F3 * re);
    }
};

}  // namespace mlf::drag
