#pragma once
// Lees–Edwards boundaries (Lees & Edwards 1972, J. Phys. C 5:1921) on the z axis of a domain
// (dpm/domain/domain.hpp): flow direction x, gradient direction z. The periodic image above the
// box (z + L_z) is displaced by +Δ(t) in x and moves with +γ̇ L_z in x,
//   Δ(t) = γ̇ L_z t (mod L_x),
// so the imposed mean flow is u_x = γ̇ (z − L_z/2). γ̇ = 0 gives a plain periodic z.
// Kept continuous between list rebuilds (the list's shifts refer to it); reduced modulo L_x
// at each rebuild together with the wrap of the particles (dpm/domain/periodic.hpp). The list is
// rebuilt when 2 max|x − x_build| + |Δ − Δ_build| exceeds the skin.
#include <cmath>

#include "dpm/domain/domain.hpp"

namespace mlf::dpm {

// Δ at time t with `periods` whole L_x already taken out (periods = floor(γ̇ L_z t / L_x) at the
// last rebuild).
inline double lees_edwards_offset(const Domain& d, double t, double periods) {
    if (!d.sheared()) return 0.0;
    return d.shear_rate * d.length(2) * t - periods * d.length(0);
}
inline double lees_edwards_periods(const Domain& d, double t) {
    if (!d.sheared()) return 0.0;
    return std::floor(d.shear_rate * d.length(2) * t / d.length(0));
}

}  // namespace mlf::dpm
