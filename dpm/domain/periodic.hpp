#pragma once
// Periodic images (dpm/domain/domain.hpp). A neighbour-list entry (a, b) of a periodic domain
// carries the integer image shift s of b, so the separation is
//   r_ab = x_b + (s_x L_x + s_z Δ, s_y L_y, s_z L_z) − x_a
// (Δ the Lees–Edwards offset, 0 without shear) and the image of b moves with v_b + s_z γ̇ L_z e_x.
// Particles are wrapped back into the box at each list rebuild only; between rebuilds they may
// leave it by less than the skin, and the shifts stay valid. Each periodic axis must hold at
// least three linked cells (edge ≥ 3 (d_max + skin)), so a pair has one image within the cut-off.
#include <cstdint>

#include "dpm/domain/domain.hpp"
#include "dpm/particles.hpp"

namespace mlf::dpm {

struct ImageShift {
    std::int8_t x = 0, y = 0, z = 0;
};

// Wraps every particle into [lo, hi) along the periodic axes. Crossing a Lees–Edwards boundary in
// z also moves x by ∓Δ and vx by ∓γ̇ L_z (the image's position and velocity), keeping the velocity
// about the mean flow; the x impulse these jumps give, Σ m Δvx, is added to `impulse_x`.
void wrap_into_box(const Domain& d, double offset, Particles& p, double& impulse_x);

}  // namespace mlf::dpm
