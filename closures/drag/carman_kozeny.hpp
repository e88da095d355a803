#pragma once
// Carman–Kozeny packed-bed permeability in Stokes flow, native F_t = 10 φ/(1−φ)³:
//   F_d = 10 φ / (1−φ)²
// The Kozeny constant 5 (180/18 = 10 in this normalisation); also the dense branch of Koch–Hill.
// Validity: dense beds in Stokes flow. Reference: Carman, Trans. Inst. Chem. Eng. 15:150 (1937).
#include "closures/drag/drag_law_info.hpp"

namespace mlf::drag {

struct CarmanKozeny {
    static constexpr DragLawInfo info{"carman_kozeny", "Carman–Kozeny permeability (dense beds, Stokes flow)",
                                      "F_t, Stokes", "Carman, Trans. Inst. Chem. Eng. 15:150 (1937)", 0.3, 0.65, 0.0,
                                      1.0};

    template <class T>
    T F_d(const T& phi, const T& /*re*/) const {
        const T eps = 1.0 - phi;
        return 10.0 * phi / (eps * eps);
    }
};

}  // namespace mlf::drag
