#pragma once
// The review's continuous remedy for the Gidaspow jump: F_d = min(Ergun, Wen–Yu).
// At Re = 100 it picks Wen–Yu up to φ ≈ 0.49. At Re ≲ 10 it picks Ergun for φ ≲ 0.17, where
// Ergun tends to 0.0972 Re, below the single-sphere drag: that dilute end is outside its validity.
// Native convention: β, superficial Re. Reference: Deen, van Sint Annaland & Kuipers, Appl. Math.
// Modell. 30:1459 (2006), eqs. 2–3.
#include "closures/drag/drag_law_info.hpp"
#include "closures/drag/ergun.hpp"
#include "closures/drag/wen_yu.hpp"

namespace mlf::drag {

struct ErgunWenYuMin {
    static constexpr DragLawInfo info{"ergun_wen_yu_min", "min(Ergun, Wen–Yu): continuous Gidaspow variant",
                                      "beta, superficial Re",
                                      "Deen, van Sint Annaland & Kuipers, Appl. Math. Modell. 30:1459 (2006)", 0.2,
                                      0.65, 0.0, 1e5};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        const T ergun = Ergun{}.F_d(phi, re);
        const T wen_yu = WenYu{}.F_d(phi, re);
        return ergun < wen_yu ? ergun : wen_yu;
    }
};

}  // namespace mlf::drag
