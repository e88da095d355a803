#pragma once
// Radial distribution function, Ma & Ahmadi (1986):
//   g₀ = [1 + 2.5ε + 4.5904ε² + 4.515439ε³] / [1 − (ε/0.64356)³]^0.678021
// with the paper's coefficient 4.5904 (the virial series needs ≈ 4.591; MFiX 21.3.2 codes 4.5094, a
// transposition — docs/physics/tfm.md §5). Diverges at ε_s = 0.64356 (random close packing).
// Convention: ε = solids fraction. Validity: 0 ≤ ε_s < 0.64356. Reference: Ma & Ahmadi,
// J. Chem. Phys. 84:3449 (1986).
#include <cmath>

#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct MaAhmadi {
    static constexpr KtgfModelInfo info{"ma_ahmadi", "g0 fitted to hard-sphere data, diverging at 0.64356",
                                        "eps_s = solids fraction", "0 <= eps_s < 0.64356",
                                        "Ma & Ahmadi, J. Chem. Phys. 84:3449 (1986)"};
    static constexpr double kPacking = 0.64356;
    static constexpr double kExponent = 0.678021;

    template <class T>
    T g0(const T& eps) const {
        using std::pow;
        const T x = eps / kPacking;
        return numerator(eps) / pow(1.0 - x * x * x, kExponent);
    }
    template <class T>
    T dg0(const T& eps) const {
        using std::pow;
        const T x = eps / kPacking;
        const T base = 1.0 - x * x * x;
        const T den = pow(base, kExponent);
        const T dnum = 2.5 + 2.0 * 4.5904 * eps + 3.0 * 4.515439 * eps * eps;
        // d(den)/dε = k·base^(k−1)·(−3x²/ε_pack)
        const T dden = kExponent * pow(base, kExponent - 1.0) * (-3.0 * x * x / kPacking);
        return dnum / den - numerator(eps) * dden / (den * den);
    }

private:
    template <class T>
    static T numerator(const T& eps) {
        return 1.0 + eps * (2.5 + eps * (4.5904 + eps * 4.515439));
    }
};

}  // namespace mlf::ktgf
