#pragma once
// Beetstra, van der Hoef & Kuipers (2007), LBM random arrays at finite Re, native F_d, superficial Re:
//   F_d = 10φ/(1−φ)² + (1−φ)²(1 + 1.5√φ)
//       + [0.413 Re / (24 (1−φ)²)] · [1/(1−φ) + 3φ(1−φ) + 8.4 Re^−0.343] / [1 + 10^(3φ) Re^(−(1+4φ)/2)]
// Note the exponent −(1+4φ)/2 (docs/physics/conventions.md §1 trap 3). Validity: φ = 0.1–0.6, Re ≤ 1000, on
// average within 10% of the LB data. Reference: Beetstra, van der Hoef & Kuipers, AIChE J.
// 53:489 (2007); MFiX DRAG_BVK, OpenFOAM Beetstra.C.
#include <cmath>

#include "closures/drag/drag_law_info.hpp"
#include "closures/drag/van_der_hoef.hpp"

namespace mlf::drag {

struct Bvk {
    static constexpr DragLawInfo info{"bvk", "Beetstra–van der Hoef–Kuipers: LBM random arrays at finite Re",
                                      "F_d, superficial Re", "Beetstra, van der Hoef & Kuipers, AIChE J. 53:489 (2007)",
                                      0.1, 0.6, 0.0, 1000.0};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        using std::pow;
        const T stokes = van_der_hoef_stokes(phi);
        if (!(re > 0.0)) return stokes;
        const T eps = 1.0 - phi;
        const T inertial = 0.413 * re / (24.0 * eps * eps) * (1.0 / eps + 3.0 * phi * eps + 8.4 * pow(re, -0.343)) /
                           (1.0 + pow(10.0, 3.0 * phi) * pow(re, -(1.0 + 4.0 * phi) / 2.0));
        return stokes + inertial;
    }
};

}  // namespace mlf::drag
