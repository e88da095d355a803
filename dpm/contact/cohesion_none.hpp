#pragma once
// Cohesion family "none": no attraction between touching spheres.
//
// A cohesion family returns an attractive normal force magnitude f_c ≥ 0 for an overlapping pair
// (δ > 0), subtracted from the contact's repulsive F_n after the normal family (and its clip), so
// a van der Waals or liquid-bridge family slots in as one more file of this shape. (A family that
// acts before contact, δ < 0, also needs the pair loop to visit pairs within its range: the
// neighbour-list skin must then cover that range.)
#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

struct CohesionNone {
    static constexpr bool acts_across_gap = false;
    static inline double force(const ContactCoefficients&, double) { return 0.0; }
};

}  // namespace mlf::dpm
