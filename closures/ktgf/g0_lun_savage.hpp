#pragma once
// Radial distribution function, Lun & Savage (1986):
//   g₀ = (1 − ε_s/ε_max)^(−2.5 ε_max),   dg₀/dε_s = 2.5 (1 − ε_s/ε_max)^(−2.5 ε_max − 1).
// Convention: ε_s = solids fraction, ε_max = maximum packing (default 0.64). Validity:
// 0 ≤ ε_s < ε_max; diverges at ε_max. Reference: Lun & Savage, Acta Mech. 63:15 (1986), as quoted
// in Lun et al., JFM 140:223 (1984) follow-ups and docs/physics/tfm.md §5.
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct LunSavage {
    static constexpr KtgfModelInfo info{"lun_savage", "g0 = (1 - eps/eps_max)^(-2.5 eps_max), diverging at packing",
                                        "eps_s = solids fraction", "0 <= eps_s < eps_max",
                                        "Lun & Savage, Acta Mech. 63:15 (1986)"};
    double eps_max = 0.64;

    template <class T>
    T g0(const T& eps) const {
        using std::pow;
        return pow(1.0 - eps / eps_max, -2.5 * eps_max);
    }
    template <class T>
    T dg0(const T& eps) const {
        using std::pow;
        return 2.5 * pow(1.0 - eps / eps_max, -2.5 * eps_max - 1.0);
    }
};

}  // namespace mlf::ktgf
