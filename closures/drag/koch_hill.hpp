#pragma once
// Koch & Hill, review form (Hill, Koch & Ladd 2001; Koch & Hill 2001), native F_t:
//   F0 = [1 + 3√(φ/2) + (135/64) φ ln φ + 16.14 φ] / [1 + 0.681 φ − 8.48 φ² + 8.16 φ³]   (φ < 0.4)
//   F0 = 10 φ / (1−φ)³                                                              (φ ≥ 0.4)
//   F3 = 0.0673 + 0.212 φ + 0.0232/(1−φ)⁵
//   F_t = F0 + ½ F3 Re   (the ½ turns HKL's radius-based Re into the project's Re)
//   F_d = (1−φ) F_t
// This is the HKL/Koch–Hill 16.14 variant (docs/physics/conventions.md §1 trap 2); the inertial part is
// strictly valid for Re ≳ 40. Reference: Hill, Koch & Ladd, JFM 448:213 and 448:243 (2001);
// Koch & Hill, Annu. Rev. Fluid Mech. 33:619 (2001).
#include <cmath>

#include "closures/drag/drag_law_info.hpp"

namespace mlf::drag {

template <class T>
T koch_hill_stokes_F0(const T& phi, double linear_coefficient) {
    using std::log;
    using std::pow;
    using std::sqrt;
    if (phi >= 0.4) return 10.0 * phi / pow(1.0 - phi, 3);
    if (phi <= 0.0) return T(1.0);  // φ ln φ → 0: the isolated sphere
    const T num = 1.0 + 3.0 * sqrt(phi / 2.0) + (135.0 / 64.0) * phi * log(phi) + linear_coefficient * phi;
    const T den = 1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi;
    return num / den;
}

template <class T>
T koch_hill_F3(const T& phi) {
    using std::pow;
    return 0.0673 + 0.212 * phi + 0.0232 / pow(1.0 - phi, 5);
}

struct KochHill {
    static constexpr DragLawInfo info{"koch_hill", "Koch–Hill review form F0(φ) + ½F3(φ)Re (16.14 variant)",
                                      "F_t, radius-based Re", "Hill, Koch & Ladd, JFM 448:213/243 (2001)", 0.0, 0.6,
                                      0.0, 1000.0};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        const T F_t = koch_hill_stokes_F0(phi, 16.14) + 0.5 * koch_hill_F3(phi) * re;
        return (1.0 - phi) * F_t;
    }
};

}  // namespace mlf::drag
