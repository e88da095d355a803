#pragma once
// Radial distribution function at contact, Carnahan & Starling (1969):
//   g₀(ε_s) = (1 − ε_s/2)/(1 − ε_s)³,   dg₀/dε_s = (2.5 − ε_s)/(1 − ε_s)⁴.
// Convention: ε_s = solids volume fraction (φ). Validity: the hard-sphere fluid up to the freezing
// point ε_s ≈ 0.49; it stays finite at random close packing (g₀(0.64) ≈ 14.8), so frictional
// pressure must stop overpacking (docs/physics/tfm.md §5). Reference: Carnahan & Starling, J. Chem. Phys.
// 51:635 (1969). The project default.
#include "closures/ktgf/ktgf_model_info.hpp"

namespace mlf::ktgf {

struct CarnahanStarling {
    static constexpr KtgfModelInfo info{"carnahan_starling", "hard-sphere g0 from the Carnahan-Starling equation of state",
                                        "eps_s = solids fraction", "fluid branch, eps_s < 0.49; finite at packing",
                                        "Carnahan & Starling, J. Chem. Phys. 51:635 (1969)"};

    template <class T>
    T g0(const T& eps) const {
        const T c = 1.0 - eps;
        return (1.0 - 0.5 * eps) / (c * c * c);
    }
    template <class T>
    T dg0(const T& eps) const {
        const T c = 1.0 - eps;
        return (2.5 - eps) / (c * c * c * c);
    }
};

}  // namespace mlf::ktgf
