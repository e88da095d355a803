#pragma once
// Particles of the discrete particle model in structure-of-arrays form (docs/design.md §6): one array
// per coordinate, so the contact and coupling kernels stream through memory. Spheres of any number
// of species, each species with its diameter, density and material (the material selects the
// contact parameters of a pair, dpm/contact_model.hpp). SI units throughout.
#include <cstdint>
#include <string>
#include <vector>

namespace mlf::dpm {

struct Species {
    std::string name;
    double diameter = 0.0;  // m
    double density = 0.0;   // kg/m³
    int material = 0;       // index into the material list of the ContactTable
    double radius() const { return 0.5 * diameter; }
    double volume() const;  // π d³/6
    double mass() const { return density * volume(); }
    double inertia() const { return 0.1 * mass() * diameter * diameter; }  // solid sphere, (2/5) m r²
};

struct Particles {
    // state
    std::vector<double> x, y, z;
    std::vector<double> vx, vy, vz;
    std::vector<double> wx, wy, wz;  // angular velocity, rad/s
    // forces and torques of the current step (contacts + external)
    std::vector<double> fx, fy, fz;
    std::vector<double> tx, ty, tz;
    // external force held over the fluid step (drag, pressure gradient), without gravity
    std::vector<double> ex, ey, ez;
    // per-particle constants, copied from the species so kernels need no indirection
    std::vector<double> radius, inv_mass, inv_inertia;
    std::vector<std::int32_t> species;
    std::vector<std::int64_t> id;  // stable identity across the reordering done by the neighbour list

    std::size_t size() const { return x.size(); }
    void reserve(std::size_t n);
    // Appends one particle at rest-free state (position, velocity); returns its index.
    std::size_t add(const Species& s, int species_index, double px, double py, double pz, double ux = 0.0,
                    double uy = 0.0, double uz = 0.0);
    // Reorders every array by `order` (new index a takes old index order[a]).
    void permute(const std::vector<std::uint32_t>& order);
    void clear_forces();
};

// Total kinetic energy (translation + rotation), J.
double kinetic_energy(const Particles& p);
// Total linear momentum along `axis`, kg m/s.
double momentum(const Particles& p, int axis);

}  // namespace mlf::dpm
