#pragma once
// Isolated sphere, Schiller & Naumann (1933), as the limit φ → 0 where F_d = F_t.
//   F_d = 1 + 0.15 Re^0.687                    for Re < 1000
//   F_d = 0.44 Re / 24                         above (constant drag coefficient C_D = 0.44)
// Native convention: C_D of a single sphere, Re on the slip velocity (here U_s = |u−v| as φ → 0).
// Validity: dilute (φ ≲ 0.01), Re up to 2·10^5. Reference: Schiller & Naumann, Z. Ver. Dtsch.
// Ing. 77 (1933) 318; MFiX C_DS_SN.
#include <cmath>

#include "closures/drag/drag_law_info.hpp"

namespace mlf::drag {

template <class T>
T schiller_naumann_correction(const T& re) {
    using std::pow;
    if (re < 1000.0) return 1.0 + 0.15 * pow(re, 0.687);
    return re * (0.44 / 24.0);
}

struct SchillerNaumann {
    static constexpr DragLawInfo info{
        "schiller_naumann", "isolated sphere (no crowding correction)", "C_D of one sphere; F_d = F_t",
        "Schiller & Naumann, Z. Ver. Dtsch. Ing. 77:318 (1933)", 0.0, 0.01, 0.0, 2e5};

    template <class T>
    T F_d(const T& /*phi*/, const T& re) const {
        return schiller_naumann_correction(re);
    }
};

}  // namespace mlf::drag
