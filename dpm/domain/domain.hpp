#pragma once
// The DEM domain: a box [lo, hi) with one boundary kind per axis.
//
//   walls         two plane walls bounding the axis (dpm/domain/walls.hpp)
//   periodic      the box repeats along the axis (dpm/domain/periodic.hpp)
//   lees_edwards  z only: periodic in z with the images above and below displaced in x by ±Δ(t)
//                 and moving with ±γ̇ L_z in x, so the mean flow is u_x = γ̇ (z − L_z/2)
//                 (dpm/domain/lees_edwards.hpp); needs x periodic
//
// Useful combinations: walls everywhere (a fluidised bed, pseudo-2D when thin in y); periodic x
// with walls in y and z (a channel); fully periodic (homogeneous cooling); Lees–Edwards z with
// periodic x and periodic or walled y (simple shear, with or without side walls).
#include "core/enum_names.hpp"
#include <array>
#include <string>

namespace mlf::dpm {

enum class Boundary { Walls, Periodic, LeesEdwards };
const EnumNames<Boundary>& boundary_names();  // "walls", "periodic", "lees_edwards"
Boundary boundary_from_string(const std::string& name);
std::string to_string(Boundary b);

struct Domain {
    std::array<double, 3> lo{0, 0, 0};
    std::array<double, 3> hi{1, 1, 1};
    std::array<Boundary, 3> boundary{Boundary::Walls, Boundary::Walls, Boundary::Walls};
    double shear_rate = 0.0;  // γ̇, 1/s (Lees–Edwards)

    double length(int a) const { return hi[a] - lo[a]; }
    bool periodic(int a) const { return boundary[a] != Boundary::Walls; }
    bool walls(int a) const { return boundary[a] == Boundary::Walls; }
    bool any_periodic() const { return periodic(0) || periodic(1) || periodic(2); }
    bool sheared() const { return boundary[2] == Boundary::LeesEdwards; }
    // Mean-flow x velocity at height z (γ̇ (z − lo_z − L_z/2) when sheared, else 0).
    double mean_flow(double z) const { return sheared() ? shear_rate * (z - lo[2] - 0.5 * length(2)) : 0.0; }
};

// InputError for a domain that makes no sense (empty box, Lees–Edwards off z or with walls in x).
void check_domain(const Domain& d);

}  // namespace mlf::dpm
