#include "lbm/boundary.hpp"

namespace mlf::lbm {

namespace {
BoundaryRegistry register_builtin_boundaries() {
    BoundaryRegistry r("sphere boundary scheme");
    r.add({"bounce_back", "halfway bounce-back: staircase sphere, wall half-way along each link", "lattice units",
           "first order in the wall position; needs a calibrated radius for 1 % drag",
           "Ladd 1994, J. Fluid Mech. 271:285"},
          [] { return BoundaryScheme::BounceBack; });
    r.add({"bouzidi", "linearly interpolated bounce-back on the true sphere surface", "lattice units",
           "second order in the wall position; bounce-back in one-cell gaps",
           "Bouzidi, Firdaouss & Lallemand 2001, Phys. Fluids 13:3452"},
          [] { return BoundaryScheme::Bouzidi; });
    r.add({"cli", "central linear interpolation of the sphere surface (TRT: independent of tau at fixed Lambda)",
           "lattice units", "second order in the wall position; bounce-back in one-cell gaps",
           "Ginzburg, Verhaeghe & d'Humieres 2008, Commun. Comput. Phys. 3:519"},
          [] { return BoundaryScheme::CentralLinear; });
    return r;
}
}  // namespace

const BoundaryRegistry& boundary_registry() {
    static const BoundaryRegistry r = register_builtin_boundaries();
    return r;
}

std::string boundary_name(BoundaryScheme scheme) {
    switch (scheme) {
        case BoundaryScheme::Bouzidi: return "bouzidi";
        case BoundaryScheme::CentralLinear: return "cli";
        default: return "bounce_back";
    }
}

}  // namespace mlf::lbm
