#pragma once
// Tang, Peters, Kuipers, Kriebitzsch & van der Hoef (2015), IBM random arrays, native F_d:
//   F_d = 10φ/(1−φ)² + (1−φ)²(1 + 1.5√φ)
//       + Re [0.11 φ(1+φ) − 0.00456/(1−φ)⁴ + (0.169(1−φ) + 0.0644/(1−φ)⁴) Re^−0.343]
// Validity: φ = 0.1–0.6, Re ≤ 1000. Reference: Tang et al., AIChE J. 61:688 (2015); MFiX TPKKV.
#include <cmath>

#include "closures/drag/drag_law_info.hpp"
#include "closures/drag/van_der_hoef.hpp"

namespace mlf::drag {

struct Tang {
    static constexpr DragLawInfo info{"tang", "Tang et al.: IBM random arrays at finite Re", "F_d, superficial Re",
                                      "Tang, Peters, Kuipers, Kriebitzsch & van der Hoef, AIChE J. 61:688 (2015)", 0.1,
                                      0.6, 0.0, 1000.0};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        using std::pow;
        const T stokes = van_der_hoef_stokes(phi);
        if (!(re > 0.0)) return stokes;
        const T eps = 1.0 - phi;
        const T eps4 = eps * eps * eps * eps;
        return stokes + re * (0.11 * phi * (1.0 + phi) - 0.00456 / eps4 +
                              (0.169 * eps + 0.0644 / eps4) * pow(re, -0.343));
    }
};

}  // namespace mlf::drag
