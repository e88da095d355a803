#include "core/grid/boundary.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::grid {

namespace {
const std::vector<std::string>& kind_names() {
    static const std::vector<std::string> names{"no_slip", "free_slip", "inlet", "pressure_outlet"};
    return names;
}
double overlap(double lo0, double hi0, double lo1, double hi1) {
    return std::max(0.0, std::min(hi0, hi1) - std::max(lo0, lo1));
}
}  // namespace

std::string to_string(BoundaryKind kind) { return kind_names()[static_cast<int>(kind)]; }

const EnumNames<BoundaryKind>& wall_kind_names() {
    static const EnumNames<BoundaryKind> names{{to_string(BoundaryKind::NoSlipWall), BoundaryKind::NoSlipWall},
                                               {to_string(BoundaryKind::FreeSlipWall), BoundaryKind::FreeSlipWall}};
    return names;
}

BoundaryKind boundary_kind_from_string(const std::string& name) {
    const auto& names = kind_names();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<BoundaryKind>(i);
    throw InputError(fmt::format("unknown boundary kind '{}'{}; known: {}", name, did_you_mean(name, names),
                                 join(names, ", ")));
}

bool BoundaryConditions::any_pressure_outlet() const {
    for (int f = 0; f < 6; ++f)
        if (!periodic_[f / 2] && faces_[f].kind == BoundaryKind::PressureOutlet) return true;
    return false;
}

double BoundaryConditions::inflow(int axis, int side, double a0, double a1, double b0, double b1,
                                  double t) const {
    const FaceBoundary& f = face(axis, side);
    if (f.kind != BoundaryKind::Inlet || periodic_[axis]) return 0.0;
    const double area = (a1 - a0) * (b1 - b0);
    double flux = f.background_velocity * area;
    for (const Jet& jet : f.jets) {
        if (!jet.active(t)) continue;
        // depth <= 0: the jet spans the whole depth of the face (a slot, as in pseudo-2D beds).
        const double along_b = jet.depth > 0.0
                                   ? overlap(b0, b1, jet.centre_b - 0.5 * jet.depth, jet.centre_b + 0.5 * jet.depth)
                                   : (b1 - b0);
        const double covered =
            overlap(a0, a1, jet.centre_a - 0.5 * jet.width, jet.centre_a + 0.5 * jet.width) * along_b;
        // The jet replaces the background flow on the area it covers.
        flux += (jet.velocity - f.background_velocity) * covered;
    }
    return flux / area;
}

void BoundaryConditions::validate(const std::array<double, 3>& origin, const std::array<double, 3>& lengths) const {
    static constexpr const char* face_names[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
    for (int f = 0; f < 6; ++f) {
        const int axis = f / 2;
        const int ta = axis == 0 ? 1 : 0;
        const int tb = axis == 2 ? 1 : 2;
        const FaceBoundary& b = faces_[f];
        if (periodic_[axis] && !b.jets.empty())
            throw InputError(fmt::format("boundary {}: jets cannot sit on a periodic face", face_names[f]));
        if (b.kind != BoundaryKind::Inlet && !b.jets.empty())
            throw InputError(fmt::format("boundary {}: jets need an inlet face, not {}", face_names[f], to_string(b.kind)));
        for (std::size_t j = 0; j < b.jets.size(); ++j) {
            const Jet& jet = b.jets[j];
            const double lo = jet.centre_a - 0.5 * jet.width, hi = jet.centre_a + 0.5 * jet.width;
            if (!(jet.width > 0.0) || lo < origin[ta] - 1e-12 || hi > origin[ta] + lengths[ta] + 1e-12)
                throw InputError(fmt::format("boundary {}: jet {} spans [{}, {}] m, outside the face [{}, {}] m",
                                             face_names[f], j + 1, lo, hi, origin[ta], origin[ta] + lengths[ta]));
            if (jet.depth > 0.0 && (jet.centre_b - 0.5 * jet.depth < origin[tb] - 1e-12 ||
                                    jet.centre_b + 0.5 * jet.depth > origin[tb] + lengths[tb] + 1e-12))
                throw InputError(fmt::format("boundary {}: jet {} depth lies outside the face", face_names[f], j + 1));
            if (!(jet.duration > 0.0))
                throw InputError(fmt::format("boundary {}: jet {} duration must be positive", face_names[f], j + 1));
        }
    }
}

}  // namespace mlf::grid
