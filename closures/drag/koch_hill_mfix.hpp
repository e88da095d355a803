#pragma once
// Koch–Hill blended full form, as Benyahia, Syamlal & O'Brien (2006) wrote it and MFiX codes it
// (DRAG_KOCH_HILL). Native F_t with the radius-based Re_a = Re/2 and w = exp(−10(0.4−φ)/φ):
//   F0 = (1−w)[1 + 3√(φ/2) + (135/64)φ lnφ + 17.14φ]/[1 + 0.681φ − 8.48φ² + 8.16φ³] + w·10φ/(1−φ)³  (φ < 0.4)
//   F2 = as F0 with 17.89φ and 1 + 0.681φ − 11.03φ² + 15.41φ³                                     (φ < 0.4)
//   F0 = F2 = 10φ/(1−φ)³ (φ ≥ 0.4);  F1 = √(2/φ)/40 (φ ≤ 0.1), 0.11 + 5.1e−4 e^(11.6φ) above
//   F3 = 0.9351φ + 0.03667 (φ < 0.0953), 0.0673 + 0.212φ + 0.0232/(1−φ)⁵ above
//   φ > 0.01: F = F0 + F1 Re_a² up to Re_T2 = [F3 + √(F3² − 4F1(F0−F2))]/(2F1), then F2 + F3 Re_a
//   φ ≤ 0.01: F = 1 + (3/8)Re_a up to Re_T1 = (F2 − 1)/(3/8 − F3), then F2 + F3 Re_a
//   F_d = (1−φ) F
// This is the 17.14 variant (docs/physics/conventions.md §1 trap 2). Reference: Benyahia, Syamlal & O'Brien,
// Powder Technol. 162:166 (2006).
#include <cmath>

#include "closures/drag/drag_law_info.hpp"
#include "closures/drag/koch_hill.hpp"

namespace mlf::drag {

struct KochHillMfix {
    static constexpr DragLawInfo info{"koch_hill_mfix",
                                      "Koch–Hill blended full form of Benyahia et al. (17.14 variant, MFiX)",
                                      "F_t, radius-based Re", "Benyahia, Syamlal & O'Brien, Powder Technol. 162:166 (2006)",
                                      0.0, 0.64, 0.0, 1000.0};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        using std::exp;
        using std::log;
        using std::pow;
        using std::sqrt;
        const T re_a = 0.5 * re;
        const T dense = 10.0 * phi / pow(1.0 - phi, 3);
        T F0 = dense, F2 = dense;
        if (phi < 0.4) {
            const T w = exp(-10.0 * (0.4 - phi) / phi);
            const T base = 1.0 + 3.0 * sqrt(phi / 2.0) + (135.0 / 64.0) * phi * log(phi);
            F0 = (1.0 - w) * (base + 17.14 * phi) / (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi) +
                 w * dense;
            F2 = (1.0 - w) * (base + 17.89 * phi) / (1.0 + 0.681 * phi - 11.03 * phi * phi + 15.41 * phi * phi * phi) +
                 w * dense;
        }
        const T F1 = phi <= 0.1 ? T(sqrt(2.0 / phi) / 40.0) : T(0.11 + 5.1e-4 * exp(11.6 * phi));
        const T F3 = phi < 0.0953 ? T(0.9351 * phi + 0.03667) : koch_hill_F3(phi);
        T F;
        if (phi <= 0.01) {
            const T re_t1 = (F2 - 1.0) / (3.0 / 8.0 - F3);
            F = re_a <= re_t1 ? T(1.0 + (3.0 / 8.0) * re_a) : T(F2 + F3 * re_a);
        } else {
            const T re_t2 = (F3 + sqrt(F3 * F3 - 4.0 * F1 * (F0 - F2))) / (2.0 * F1);
            F = re_a <= re_t2 ? T(F0 + F1 * re_a * re_a) : T(F2 + F3 * re_a);
        }
        return (1.0 - phi) * F;
    }
};

}  // namespace mlf::drag
