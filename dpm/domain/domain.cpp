#include "dpm/domain/domain.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/strings.hpp"
#include "dpm/domain/periodic.hpp"

namespace mlf::dpm {

const EnumNames<Boundary>& boundary_names() {
    static const EnumNames<Boundary> names{
        {"walls", Boundary::Walls}, {"periodic", Boundary::Periodic}, {"lees_edwards", Boundary::LeesEdwards}};
    return names;
}

Boundary boundary_from_string(const std::string& name) { return value_of(boundary_names(), name, "boundary"); }

std::string to_string(Boundary b) { return name_of(boundary_names(), b); }

void check_domain(const Domain& d) {
    for (int a = 0; a < 3; ++a)
        if (!(d.hi[a] > d.lo[a])) throw InputError("dpm: the box must have positive extent");
    for (int a = 0; a < 2; ++a)
        if (d.boundary[a] == Boundary::LeesEdwards)
            throw InputError(fmt::format("dpm: Lees-Edwards boundaries are on z (gradient z, flow x), not on {}", "xy"[a]));
    if (d.sheared() && d.walls(0))
        throw InputError("dpm: Lees-Edwards shear in z moves the images along x, which has walls; make x periodic");
    if (!std::isfinite(d.shear_rate)) throw InputError("dpm: the shear rate must be finite");
}

void wrap_into_box(const Domain& d, double offset, Particles& p, double& impulse_x) {
    const double jump = d.sheared() ? d.shear_rate * d.length(2) : 0.0;
    const double shift = d.sheared() ? offset : 0.0;
    double impulse = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (d.periodic(2)) {
            const double L = d.length(2);
            while (p.z[i] >= d.hi[2]) p.z[i] -= L, p.x[i] -= shift, p.vx[i] -= jump, impulse -= jump / p.inv_mass[i];
            while (p.z[i] < d.lo[2]) p.z[i] += L, p.x[i] += shift, p.vx[i] += jump, impulse += jump / p.inv_mass[i];
        }
        double* c[2] = {&p.x[i], &p.y[i]};
        for (int a = 0; a < 2; ++a) {
            if (!d.periodic(a)) continue;
            const double L = d.length(a);
            double& v = *c[a];
            v -= L * std::floor((v - d.lo[a]) / L);
            if (v >= d.hi[a]) v -= L;  // floor round-off just below lo
        }
    }
    impulse_x += impulse;
}

}  // namespace mlf::dpm
