#pragma once
// Wen & Yu (1966): single-sphere drag times a voidage function.
//   native: β = ¾ C_D ρ ε φ |u−v| ε^−2.65 / d, C_D = 24/Re (1 + 0.15 Re^0.687) (Re < 1000), 0.44 above
//   F_d = (1−φ)^−3.65 (1 + 0.15 Re^0.687)  for Re < 1000;  (1−φ)^−3.65 · 0.44 Re/24 above
// (the review's eq. 3 rounds 0.44/24 to 0.018). Native convention: β, superficial Re.
// Validity: dilute (ε ≳ 0.8); it under-predicts dense beds by ~40% (6.45 against Carman–Kozeny
// 11.1 at φ = 0.4). Reference: Wen & Yu, Chem. Eng. Prog. Symp. Ser. 62:100 (1966).
#include <cmath>

#include "closures/drag/drag_law_info.hpp"
#include "closures/drag/schiller_naumann.hpp"

namespace mlf::drag {

struct WenYu {
    static constexpr DragLawInfo info{"wen_yu", "single-sphere drag with voidage function ε^−3.65 (dilute)",
                                      "beta, superficial Re", "Wen & Yu, Chem. Eng. Prog. Symp. Ser. 62:100 (1966)",
                                      0.0, 0.2, 0.0, 1e5};

    template <class T>
    T F_d(const T& phi, const T& re) const {
        using std::pow;
        return pow(1.0 - phi, -3.65) * schiller_naumann_correction(re);
    }
};

}  // namespace mlf::drag
