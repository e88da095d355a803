#pragma once
// The region of the (φ, Re) plane a drag law is built on, for the law's own `extrapolated` test,
// the coverage of a CFD-DEM run (dpm/drag_coverage.hpp) and the join of a fitted law to an outer
// law (closures/drag/fitted_drag.hpp).
//
// Two kinds:
//   box   a named law's declared validity range, φ_min ≤ φ ≤ φ_max and Re_min ≤ Re ≤ Re_max
//         (closures/drag/*.hpp, `mlf drag list`), tested exactly as declared;
//   hull  the convex hull of a drag table's points in the plane (φ, y), y = log10 max(Re, Re_0),
//         Re_0 = 10⁻³. A table point in Stokes flow (Re ≤ Re_S = 0.01) stands for every smaller
//         Re as well: it is also placed at y = log10 Re_0. (At Re ≤ 0.01 the inertial part of F_d is
//         below 0.2 % of the Stokes part even for an isolated sphere, Oseen's 3Re/16; in BVK it is
//         below 10⁻⁴ for φ ≥ 0.1.) Every Re below Re_0 maps to y = log10 Re_0.
// A hull of one point or of collinear points is a point or a segment: it contains only the points
// on it (to 10⁻⁹ in the scaled coordinates below).
//
// distance(φ, Re) is the Euclidean distance from the point to the region in the scaled plane
// (φ/b_φ, y/b_y) — zero inside. Scaling the axes maps a convex hull onto a convex hull, so the
// region stays convex; the distance to a closed convex set is continuously differentiable
// outside it, which is what a C¹ join needs (fitted_drag.hpp).
#include <array>
#include <vector>

namespace mlf::drag {

class DragSpan {
public:
    static constexpr double kReFloor = 1e-3;   // Re_0: smaller Re count as Re_0
    static constexpr double kStokesRe = 0.01;  // Re_S: a table point at or below stands for all smaller Re

    // Everything: no region declared (contains every point).
    DragSpan() = default;
    static DragSpan box(double phi_min, double phi_max, double re_min, double re_max);
    // Convex hull of the points (φ_i, Re_i); throws InputError for no points or sizes that differ.
    static DragSpan hull(const std::vector<double>& phi, const std::vector<double>& re);

    static double log10_re(double re);  // log10 max(Re, Re_0); Re ≤ 0 gives log10 Re_0

    bool is_hull() const { return kind_ == Kind::Hull; }
    bool is_box() const { return kind_ == Kind::Box; }
    bool contains(double phi, double re) const;
    // Distance in the plane (φ/b_phi, log10 Re/b_log10re) from the point to the region; 0 inside.
    // A box is measured the same way (its y-extent from log10_re of its bounds).
    double distance(double phi, double re, double b_phi, double b_log10re) const;

    // Hull vertices (φ, y) counter-clockwise (box: its four corners); the table points (φ, Re).
    const std::vector<std::array<double, 2>>& vertices() const { return vertices_; }
    const std::vector<double>& points_phi() const { return phi_; }
    const std::vector<double>& points_re() const { return re_; }
    double phi_min() const { return phi_lo_; }
    double phi_max() const { return phi_hi_; }
    double re_min() const { return re_lo_; }
    double re_max() const { return re_hi_; }

private:
    enum class Kind { All, Box, Hull };
    Kind kind_ = Kind::All;
    std::vector<std::array<double, 2>> vertices_;
    std::vector<double> phi_, re_;
    double phi_lo_ = 0, phi_hi_ = 1, re_lo_ = 0, re_hi_ = 1e300;
};

}  // namespace mlf::drag
