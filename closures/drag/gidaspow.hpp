#pragma once
// Gidaspow (1994): Ergun for ε ≤ 0.8 (φ ≥ 0.2), Wen–Yu above. The switch is discontinuous
// (at Re = 100 the law jumps from 17.80 to 10.27 at φ = 0.2); it is kept so, on purpose, because
// users compare against codes that use it. ergun_wen_yu_min is the continuous remedy.
// Native convention: β, superficial Re. Reference: Gidaspow, Multiphase Flow and Fluidization (1994).
#include "closures/drag/drag_law_info.hpp"
#include "closures/drag/ergun.hpp"
#include "closures/drag/wen_yu.hpp"

namespace mlf::drag {

struct Gidaspow {
    static constexpr DragLawInfo info{"gidaspow", "Ergun for ε ≤ 0.8, Wen–Yu above (discontinuous at ε = 0.8)",
                                      "beta, superficial Re", "Gidaspow, Multiphase Flow and Fluidization (1994)",
                                      0.0, 0.65, 0.0, 1e5};
    static constexpr double switch_porosity = 0.8;

    template <class T>
    T F_d(const T& phi, const T& re) const {
        if (1.0 - phi <= switch_porosity) return Ergun{}.F_d(phi, re);
        return WenYu{}.F_d(phi, re);
    }
};

}  // namespace mlf::drag
