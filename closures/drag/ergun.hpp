#pragma once
// Ergun (1952) packed-bed pressure drop, written as a drag law.
//   native: −dp/dx = 150 μ U_s φ²/((1−φ)³ d²) + 1.75 ρ U_s² φ/((1−φ)³ d), i.e. F_t = (150φ + 1.75 Re)/(18(1−φ)³)
//   F_d = (1−φ) F_t = (150 φ + 1.75 Re) / (18 (1−φ)²)
// Native convention: total force (the bed's pressure drop), superficial Re. Validity: dense beds
// (ε ≲ 0.8, φ ≳ 0.2). Reference: Ergun, Chem. Eng. Prog. 48:89 (1952); MFiX DRAG_GIDASPOW dense branch.
#include "closures/drag/drag_law_info.hpp"

namespace mlf::drag {

struct Ergun {
    static constexpr DragLawInfo info{"ergun", "packed-bed pressure drop (dense beds)",
                                      "F_t from the bed pressure drop, superficial Re",
                                      "Ergun, Chem. Eng. Prog. 48:89 (1952)", 0.2, 0.65, 0.0, 1e4};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        const T eps = 1.0 - phi;
        return (150.0 * phi + 1.75 * re) / (18.0 * eps * eps);
    }
};

}  // namespace mlf::drag
