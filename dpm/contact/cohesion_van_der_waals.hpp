#pragma once
// Cohesion family "van_der_waals": the Hamaker attraction of two spheres in the Derjaguin limit,
//
//   f_c(s) = A R* / (6 s²)          for s_min ≤ s < s_cut,   R* = r_a r_b / (r_a + r_b)
//   f_c(s) = A R* / (6 s_min²)      for s < s_min (and for touching, overlapping spheres)
//   f_c(s) = 0                      for s ≥ s_cut,
//
// s the surface gap, A the Hamaker constant of the material pair. A sphere and a plane wall: R* = r
// (the limit r_b → ∞). This is the small-gap limit (s ≪ R*) of −dU/ds of Hamaker's sphere–sphere
// energy (Hamaker 1937, Physica 4:1058), the force Ye, van der Hoef & Kuipers (2004, Powder
// Technol. 139:129) add to the DEM for Geldart A particles and the review's eq. (13) tends to. The
// cap s_min (about 0.4 nm, an interatomic distance) removes the 1/s² singularity at contact; the
// force is constant while the spheres touch. Beyond s_cut the force is dropped: at s_cut = 1 µm it
// is 1.6·10⁻⁷ of its contact value for s_min = 0.4 nm, and the neighbour list then holds every pair
// closer than s_cut (dpm/neighbor_list.hpp `reach`).
//
// Convention: `delta` is the overlap (> 0 in contact) or minus the gap (< 0 apart), as the pair
// loop passes it; the returned magnitude f_c ≥ 0 pulls the spheres together (it is subtracted from
// the normal family's repulsive F_n). Validity: smooth spheres, retardation neglected (s < ~10 nm
// carries the force), no contact deformation from the attraction (the DMT/JKR regime is not
// modelled): the Bond number Bo = f_c(s_min) / (m g) says how cohesive a powder is.
#include <algorithm>

#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

struct CohesionVanDerWaals {
    static constexpr bool acts_across_gap = true;
    static inline double force(const ContactCoefficients& c, double delta) {
        const double s = std::max(-delta, c.vdw_s_min);
        return s < c.vdw_s_cut ? c.vdw_ar6 / (s * s) : 0.0;
    }
};

}  // namespace mlf::dpm
