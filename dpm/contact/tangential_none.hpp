#pragma once
// Tangential family "none": smooth (frictionless) spheres, F_t = 0, no history, no torques from
// the contact. The kinetic theory of Lun et al. (1984) assumes such spheres.
#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

struct TangentialNone {
    template <bool Measure>
    static inline void force(const ContactCoefficients&, const NormalForce&, double, double, double, const double*,
                             const double*, double, double, double*, double* ft, double&) {
        ft[0] = ft[1] = ft[2] = 0.0;
    }
    static inline double energy(double, const double*) { return 0.0; }
};

}  // namespace mlf::dpm
