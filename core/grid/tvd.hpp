#pragma once
// Bounded TVD face reconstruction for convection on a staggered grid (shared by the tfm and any
// other finite-volume solver). The face value between the upwind cell U and the downwind cell D,
// with UU the cell upwind of U, is
//     φ_f = φ_U + ½ ψ(r) (φ_D − φ_U),   r = (φ_U − φ_UU)/(φ_D − φ_U),
// with ψ a limiter in the Sweby TVD region (0 ≤ ψ(r) ≤ min(2r, 2)), which keeps φ_f between φ_U and
// φ_D and the explicit update free of new extrema for Courant numbers ≤ ½:
//   upwind    ψ = 0                                      (first order)
//   van Leer  ψ = (r + |r|)/(1 + |r|)                     (van Leer 1974, J. Comput. Phys. 14:361)
//   superbee  ψ = max(0, min(2r, 1), min(r, 2))           (Roe 1986, Annu. Rev. Fluid Mech. 18:337)
//   minmod    ψ = max(0, min(r, 1))
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/enum_names.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::grid {

enum class Limiter { Upwind, VanLeer, Superbee, Minmod };

inline double limiter_value(Limiter l, double r) {
    switch (l) {
        case Limiter::Upwind: return 0.0;
        case Limiter::VanLeer: return (r + std::abs(r)) / (1.0 + std::abs(r));
        case Limiter::Superbee: return std::max({0.0, std::min(2.0 * r, 1.0), std::min(r, 2.0)});
        case Limiter::Minmod: return std::max(0.0, std::min(r, 1.0));
    }
    return 0.0;
}

// Face value from (far upwind, upwind, downwind) values.
inline double tvd_face_value(Limiter l, double uu, double u, double d) {
    const double jump = d - u;
    if (l == Limiter::Upwind || std::abs(jump) < 1e-300) return u;
    const double r = (u - uu) / jump;
    return u + 0.5 * limiter_value(l, r) * jump;
}

// Face value for a flow with signed velocity `vel` across the face between cells L and R, given
// the stencil LL, L, R, RR.
inline double tvd_upwinded(Limiter l, double vel, double ll, double lc, double rc, double rr) {
    return vel >= 0.0 ? tvd_face_value(l, ll, lc, rc) : tvd_face_value(l, rr, rc, lc);
}

inline const EnumNames<Limiter>& limiter_names() {
    static const EnumNames<Limiter> names{{"upwind", Limiter::Upwind},
                                          {"van_leer", Limiter::VanLeer},
                                          {"superbee", Limiter::Superbee},
                                          {"minmod", Limiter::Minmod}};
    return names;
}

inline std::string to_string(Limiter l) { return name_of(limiter_names(), l); }

inline Limiter limiter_from_string(const std::string& name) { return value_of(limiter_names(), name, "convection scheme"); }

}  // namespace mlf::grid
