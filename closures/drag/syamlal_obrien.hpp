#pragma once
// Syamlal & O'Brien (1988), the MFiX default, native β with the interstitial Re_int = Re/(1−φ):
//   V_r = ½[A − 0.06 Re_int + √((0.06 Re_int)² + 0.12 Re_int (2B − A) + A²)],  A = ε^4.14,
//   B = c1 ε^1.28 (ε ≤ 0.85) else ε^d1;   C_D(x) = (0.63 + 4.8/√x)²
//   F_d = C_D(Re_int/V_r) Re_int / (24 V_r²) = (0.63 √x + 4.8)² / (24 V_r),  x = Re_int/V_r
// (the second form is the same number, finite at Re = 0: Stokes limit 0.96 (1−φ)^−4.14).
// c1 = 0.8, d1 = 2.65 by default; MFiX tunes them to a measured U_mf. Non-monotonic in Re at high φ.
// Reference: Syamlal & O'Brien, Int. J. Multiphase Flow 14:473 (1988); MFiX DRAG_SYAM_OBRIEN.
#include <cmath>

#include "closures/drag/drag_law_info.hpp"

namespace mlf::drag {

struct SyamlalObrien {
    static constexpr DragLawInfo info{"syamlal_obrien", "Syamlal–O'Brien terminal-velocity correlation (MFiX default)",
                                      "beta, interstitial Re", "Syamlal & O'Brien, Int. J. Multiphase Flow 14:473 (1988)",
                                      0.0, 0.65, 0.0, 1e4};
    double c1 = 0.8;
    double d1 = 2.65;

    template <class T>
    T F_d(const T& phi, const T& re) const {
        using std::pow;
        using std::sqrt;
        const T eps = 1.0 - phi;
        const T re_int = re / eps;
        const T A = pow(eps, 4.14);
        const T B = eps <= 0.85 ? T(c1 * pow(eps, 1.28)) : T(pow(eps, d1));
        const T a = 0.06 * re_int;
        const T v_r = 0.5 * (A - a + sqrt(a * a + 0.12 * re_int * (2.0 * B - A) + A * A));
        const T x = re_int / v_r;
        const T s = 0.63 * sqrt(x) + 4.8;
        return s * s / (24.0 * v_r);
    }
};

}  // namespace mlf::drag
