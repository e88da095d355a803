#pragma once
// bvk_like: the Beetstra–van der Hoef–Kuipers (2007) law (docs/physics/drag.md §2.7, closures/drag/bvk.hpp)
// with its coefficients free. Native F_d, superficial Re:
//   F_d = a_carman φ/(1−φ)² + (1−φ)² (1 + b_sqrt √φ)
//       + [c_inertia Re / (24 (1−φ)²)] · [1/(1−φ) + d_phi φ(1−φ) + e_re Re^(−p_re)]
//                                    / [1 + 10^(h_phi φ) Re^(−(1 + k_phi φ)/2)]
// Published values: a 10, b 1.5, c 0.413, d 3, e 8.4, p 0.343, h 3, k 4 (the exponent is
// −(1+4φ)/2, docs/physics/conventions.md §1 trap 3). Reference: Beetstra, van der Hoef & Kuipers, AIChE J.
// 53:489 (2007). By default the five multiplicative coefficients are free and the exponents fixed.
#include <array>
#include <cmath>

#include "closures/drag/forms/form_parameter.hpp"

namespace mlf::drag {

struct BvkLike {
    static constexpr std::string_view name = "bvk_like";
    static constexpr std::string_view description =
        "Beetstra-van der Hoef-Kuipers 2007 with free coefficients (native F_d)";
    static constexpr std::array<FormParameter, 8> parameters{{
        {"a_carman", 10.0, "Carman-Kozeny-like coefficient of phi/(1-phi)^2"},
        {"b_sqrt", 1.5, "coefficient of sqrt(phi) in the dilute Stokes term"},
        {"c_inertia", 0.413, "prefactor of the inertial term"},
        {"d_phi", 3.0, "coefficient of phi(1-phi) in the inertial numerator"},
        {"e_re", 8.4, "coefficient of Re^-p_re in the inertial numerator"},
        {"p_re", 0.343, "exponent p_re of Re^-p_re"},
        {"h_phi", 3.0, "exponent coefficient of 10^(h_phi phi) in the inertial denominator"},
        {"k_phi", 4.0, "exponent coefficient of Re^-(1+k_phi phi)/2 in the inertial denominator"},
    }};
    static constexpr std::array<std::string_view, 5> default_free{"a_carman", "b_sqrt", "c_inertia", "d_phi", "e_re"};

    template <class T>
    static T F_d(const T& phi, const T& re, const T* p) {
        using std::pow;
        using std::sqrt;
        const T eps = 1.0 - phi;
        const T stokes = p[0] * phi / (eps * eps) + eps * eps * (1.0 + p[1] * sqrt(phi));
        if (!(re > 0.0)) return stokes;
        const T inertial = p[2] * re / (24.0 * eps * eps) * (1.0 / eps + p[3] * phi * eps + p[4] * pow(re, -p[5])) /
                           (1.0 + pow(T(10.0), p[6] * phi) * pow(re, -(1.0 + p[7] * phi) / 2.0));
        return stokes + inertial;
    }
};

}  // namespace mlf::drag
