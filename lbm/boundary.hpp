#pragma once
// Sphere surfaces on the lattice, chosen by name:
//  - "bounce_back": halfway bounce-back, f_ib(x_f, t+1) = f_i*(x_f); the wall sits half-way along
//    every boundary link whatever the true surface position (staircase sphere).
//  - "bouzidi": linearly interpolated bounce-back (Bouzidi, Firdaouss & Lallemand 2001, Phys.
//    Fluids 13:3452), q = fraction of link i from the fluid node to the surface:
//      q <  1/2: f_ib(x_f, t+1) = 2q f_i*(x_f) + (1 - 2q) f_i*(x_f - c_i)
//      q >= 1/2: f_ib(x_f, t+1) = f_i*(x_f)/(2q) + (2q - 1)/(2q) f_ib*(x_f)
//    falling back to bounce-back where x_f - c_i is solid (a one-cell gap). With TRT its steady
//    solution still moves with tau at fixed Lambda (its closure mixes the two rates).
//  - "cli": central linear interpolation (Ginzburg, Verhaeghe & d'Humieres 2008, Commun. Comput.
//    Phys. 3:519), for every q:
//      f_ib(x_f, t+1) = f_i*(x_f) + (1 - 2q)/(1 + 2q) [f_i*(x_f - c_i) - f_ib*(x_f)]
//    a closure that depends on Lambda only, so TRT drag is independent of tau; bounce-back where
//    x_f - c_i is solid.
// The force on the sphere is the momentum exchanged on its boundary links (Ladd 1994, J. Fluid
// Mech. 271:285): F = sum_links [f_i*(x_f) + f_ib(x_f, t+1)] c_i.
#include <string>

#include "core/registry.hpp"

namespace mlf::lbm {

enum class BoundaryScheme { BounceBack, Bouzidi, CentralLinear };

using BoundaryRegistry = Registry<BoundaryScheme>;
const BoundaryRegistry& boundary_registry();
std::string boundary_name(BoundaryScheme scheme);

}  // namespace mlf::lbm
