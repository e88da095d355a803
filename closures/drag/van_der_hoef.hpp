#pragma once
// van der Hoef, Beetstra & Kuipers (2005): lattice-Boltzmann drag of random arrays in Stokes flow,
// native F_d (drag only):
//   F_d = 10 φ/(1−φ)² + (1−φ)² (1 + 1.5 √φ)
// Not the mixed form 10φ/(1−φ)³ + … (docs/physics/conventions.md §1 trap 1). Re-independent.
// Validity: φ = 0.1–0.6, Stokes flow. Reference: van der Hoef, Beetstra & Kuipers, JFM 528:233 (2005).
#include <cmath>

#include "closures/drag/drag_law_info.hpp"

namespace mlf::drag {

template <class T>
T van_der_hoef_stokes(const T& phi) {
    using std::sqrt;
    const T eps = 1.0 - phi;
    return 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * sqrt(phi));
}

struct VanDerHoef {
    static constexpr DragLawInfo info{"van_der_hoef", "LBM random arrays, Stokes flow (no Re dependence)",
                                      "F_d, Stokes", "van der Hoef, Beetstra & Kuipers, JFM 528:233 (2005)", 0.1,
                                      0.6, 0.0, 1.0};

    template <class T>
    T F_d(const T& phi, const T& /*re*/) const {
        return van_der_hoef_stokes(phi);
    }
};

}  // namespace mlf::drag
