#pragma once
// Boundary descriptors of a box-shaped staggered-grid domain, shared by the dpm gas phase and the
// two-fluid model. Each of the six box faces is one of
//   no-slip wall      u = 0 (normal and tangential)
//   free-slip wall    u·n = 0, ∂u_t/∂n = 0
//   inlet             a uniform background superficial velocity plus any number of jets/spouts,
//                     each a rectangle on the face with its own superficial velocity, start time
//                     and duration (Deen et al.'s (2006) distributor + central jet, Table 1)
//   pressure outlet   p = p_out at the face, ∂u/∂n = 0 for the outflow
// Inlet velocities are superficial (volume flux per face area, U = ε u): a solver imposes the
// face flux ε_f u_f = U, which is how Deen et al.'s (2006) "background velocity" is defined.
// Faces are numbered 2·axis + side, side 0 the low end (x = x0) and 1 the high end.
// An axis can instead be periodic: its two faces are identified (face index 0 ≡ n along it, the
// kinds of those two faces are then ignored: no inflow, no outlet), as in the periodic boxes of
// homogeneous cooling and of periodic (lateral) bed sections.
#include "core/enum_names.hpp"
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace mlf::grid {

enum class BoundaryKind { NoSlipWall, FreeSlipWall, Inlet, PressureOutlet };

std::string to_string(BoundaryKind kind);
// "no_slip", "free_slip", "inlet", "pressure_outlet"; throws InputError naming the nearest choice.
BoundaryKind boundary_kind_from_string(const std::string& name);
// The two wall kinds by name ("no_slip", "free_slip"): the choices of a side-wall case key.
const EnumNames<BoundaryKind>& wall_kind_names();

// A jet or spout: a rectangle on an inlet face, centred at (centre_a, centre_b) along the face's
// two tangential axes (in increasing axis order: for a z-face, a = x and b = y), `width` along a
// and `depth` along b (depth <= 0: the whole depth of the face). Active for start <= t < start + duration.
struct Jet {
    double centre_a = 0.0, centre_b = 0.0;
    double width = 0.0, depth = 0.0;
    double velocity = 0.0;  // superficial, into the domain [m/s]
    double start = 0.0;
    double duration = std::numeric_limits<double>::infinity();
    bool active(double t) const { return t >= start && t < start + duration; }
};

struct FaceBoundary {
    BoundaryKind kind = BoundaryKind::NoSlipWall;
    double background_velocity = 0.0;  // inlet: superficial velocity into the domain [m/s]
    std::vector<Jet> jets;             // inlet only
    double pressure = 0.0;             // outlet: p_out [Pa]
};

class BoundaryConditions {
public:
    // All six faces no-slip walls.
    BoundaryConditions() = default;

    FaceBoundary& face(int axis, int side) { return faces_[2 * axis + side]; }
    const FaceBoundary& face(int axis, int side) const { return faces_[2 * axis + side]; }
    // True when some face on a non-periodic axis is a pressure outlet.
    bool any_pressure_outlet() const;

    void set_periodic(int axis, bool on = true) { periodic_[axis] = on; }
    bool periodic(int axis) const { return periodic_[axis]; }

    // Superficial inflow velocity [m/s] into the domain, averaged over the boundary patch
    // [a0, a1] × [b0, b1] of face (axis, side) at time t (area-weighted, so a jet narrower than a
    // gas cell still injects its full volume flux). Zero for walls and outlets.
    double inflow(int axis, int side, double a0, double a1, double b0, double b1, double t) const;

    // Checks jets lie on inlets and inside their face (extent `len_a`, `len_b`, origin 0);
    // throws InputError naming the face and jet.
    void validate(const std::array<double, 3>& origin, const std::array<double, 3>& lengths) const;

private:
    std::array<FaceBoundary, 6> faces_{};
    std::array<bool, 3> periodic_{};
};

}  // namespace mlf::grid
