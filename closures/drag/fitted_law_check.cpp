#include "closures/drag/fitted_law_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::drag {

namespace {
constexpr int kPoints = 33;

std::vector<double> phi_points(const FittedLawSpec& s) {
    std::vector<double> out;
    for (int i = 0; i < kPoints; ++i) out.push_back(s.phi_min + (s.phi_max - s.phi_min) * i / (kPoints - 1));
    return out;
}

std::vector<double> re_points(const FittedLawSpec& s) {
    if (s.re_max <= 0.0) return {0.0};
    std::vector<double> out;
    if (s.re_min <= 0.0) out.push_back(0.0);
    const double lo = s.re_min > 0.0 ? s.re_min : std::min(1e-3, s.re_max);
    for (int i = 0; i < kPoints; ++i) out.push_back(lo * std::pow(s.re_max / lo, double(i) / (kPoints - 1)));
    return out;
}
}  // namespace

void check_fitted_law_values(const FittedDrag& law, const std::string& source) {
    const FittedLawSpec& s = law.spec();
    for (double phi : phi_points(s))
        for (double re : re_points(s)) {
            if (phi <= 0.0 || phi >= 1.0) continue;
            const double f = law.eval(phi, re);
            if (std::isfinite(f) && f > 0.0) continue;
            throw InputError(fmt::format(
                "{}: the fitted law gives F_d = {} at (phi = {:.4g}, Re = {:.4g}), inside the range of the data it was "
                "fitted to (phi {:g}-{:g}, Re {:g}-{:g}); a drag law must be finite and positive there: refit with "
                "bounds on the parameters (NAME=VALUE:LOWER:UPPER) or another form",
                source, f, phi, re, s.phi_min, s.phi_max, s.re_min, s.re_max));
        }
}

}  // namespace mlf::drag
