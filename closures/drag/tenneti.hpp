#pragma once
// Tenneti, Garg & Subramaniam (2011), particle-resolved DNS of random arrays, native F_t
// (it includes the mean-pressure-gradient drag, docs/physics/conventions.md §1 trap 6), Re_m = project Re:
//   F_t = F_isol/(1−φ)³ + 5.81 φ/(1−φ)³ + 0.48 φ^(1/3)/(1−φ)⁴ + φ³ Re (0.95 + 0.61 φ³/(1−φ)²)
//   F_isol = 1 + 0.15 Re^0.687,   F_d = (1−φ) F_t
// Validity: φ = 0.1–0.5, Re ≤ 300. Reference: Tenneti, Garg & Subramaniam, Int. J. Multiphase
// Flow 37:1072 (2011); OpenFOAM Tenneti.C.
#include <cmath>

#include "closures/drag/drag_law_info.hpp"

namespace mlf::drag {

struct Tenneti {
    static constexpr DragLawInfo info{"tenneti", "Tenneti–Garg–Subramaniam: PR-DNS of random arrays",
                                      "F_t (includes mean pressure drag), superficial Re",
                                      "Tenneti, Garg & Subramaniam, Int. J. Multiphase Flow 37:1072 (2011)", 0.1, 0.5,
                                      0.0, 300.0};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        using std::cbrt;
        using std::pow;
        const T eps = 1.0 - phi;
        const T eps3 = eps * eps * eps;
        const T f_isol = re > 0.0 ? T(1.0 + 0.15 * pow(re, 0.687)) : T(1.0);
        const T phi3 = phi * phi * phi;
        const T F_t = f_isol / eps3 + 5.81 * phi / eps3 + 0.48 * pow(phi, 1.0 / 3.0) / (eps3 * eps) +
                      phi3 * re * (0.95 + 0.61 * phi3 / (eps * eps));
        return eps * F_t;
    }
};

}  // namespace mlf::drag
