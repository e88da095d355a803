#pragma once
// Rolling family "none": no rolling resistance; a sphere rolls freely on another or on a wall.
#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

struct RollingNone {
    template <bool Measure>
    static inline void torque(const ContactCoefficients&, double, const double*, const double*, double, double,
                              double, double* m, double&) {
        m[0] = m[1] = m[2] = 0.0;
    }
};

}  // namespace mlf::dpm
