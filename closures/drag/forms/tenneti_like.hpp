#pragma once
// tenneti_like: the Tenneti–Garg–Subramaniam (2011) law (docs/physics/drag.md §2.8,
// closures/drag/tenneti.hpp) with its coefficients free. Native F_t (includes the mean pressure
// drag), Re_m = project Re:
//   F_t = (1 + a_isol Re^p_isol)/(1−φ)³ + b_phi φ/(1−φ)³ + c_cbrt φ^(1/3)/(1−φ)⁴
//       + φ³ Re (e_0 + e_1 φ³/(1−φ)²),          F_d = (1−φ) F_t
// Published values: a 0.15, p 0.687, b 5.81, c 0.48, e_0 0.95, e_1 0.61. Reference: Tenneti, Garg
// & Subramaniam, Int. J. Multiphase Flow 37:1072 (2011). By default the four coefficients of the
// φ-dependent terms are free and the isolated-sphere (Schiller-Naumann) part stays fixed.
#include <array>
#include <cmath>

#include "closures/drag/forms/form_parameter.hpp"

namespace mlf::drag {

struct TennetiLike {
    static constexpr std::string_view name = "tenneti_like";
    static constexpr std::string_view description =
        "Tenneti-Garg-Subramaniam 2011 with free coefficients (native F_t)";
    static constexpr std::array<FormParameter, 6> parameters{{
        {"a_isol", 0.15, "isolated-sphere coefficient of Re^p_isol (Schiller-Naumann)"},
        {"p_isol", 0.687, "isolated-sphere exponent"},
        {"b_phi", 5.81, "coefficient of phi/(1-phi)^3"},
        {"c_cbrt", 0.48, "coefficient of phi^(1/3)/(1-phi)^4"},
        {"e_0", 0.95, "constant in the phi^3 Re term"},
        {"e_1", 0.61, "coefficient of phi^3/(1-phi)^2 in the phi^3 Re term"},
    }};
    static constexpr std::array<std::string_view, 4> default_free{"b_phi", "c_cbrt", "e_0", "e_1"};

    template <class T>
    static T F_d(const T& phi, const T& re, const T* p) {
        using std::cbrt;
        using std::pow;
        const T eps = 1.0 - phi;
        const T eps3 = eps * eps * eps;
        const T f_isol = re > 0.0 ? T(1.0 + p[0] * pow(re, p[1])) : T(1.0);
        const T phi3 = phi * phi * phi;
        const T F_t = f_isol / eps3 + p[2] * phi / eps3 + p[3] * cbrt(phi) / (eps3 * eps) +
                      phi3 * re * (p[4] + p[5] * phi3 / (eps * eps));
        return eps * F_t;
    }
};

}  // namespace mlf::drag
