#pragma once
// A fully periodic box of frictionless soft spheres without gas, optionally sheared with
// Lees–Edwards boundaries (Lees & Edwards, J. Phys. C 5:1921, 1972), for the granular scenes that
// KTGF closures are extracted from (dpm/granular_scenes.hpp, REFERENCE.md §5).
//
// Geometry: the box is [0, Lx) × [0, Ly) × [0, Lz), periodic in x and y. In z the image above
// (z + Lz) is displaced by +Δ(t) in x and moves with +γ̇Lz in x, Δ(t) = γ̇ Lz t (mod Lx), so the
// imposed mean flow is u_x = γ̇ (z − Lz/2): flow direction x, gradient direction z. γ̇ = 0 gives a
// plain periodic box.
//
// Contacts: the normal linear spring–dashpot of dpm/contact_model.hpp (k_n, η_n from the table's
// restitution, either contact end), without tangential forces (smooth spheres: the KTGF of Lun
// et al. 1984 that the closures use). Integration: velocity Verlet with the dashpot velocities
// predicted at t+Δt, as dpm/dem_system.hpp does.
//
// Neighbour search: linked cells of edge ≥ d_max + skin and a half Verlet list whose entries carry
// their periodic image (integer shifts in x, y, z); the x shift of a z image follows Δ(t) between
// builds. The list is rebuilt when 2·max displacement + |ΔΔ| since the build exceeds the skin.
//
// Measured per step: the contact virial W = Σ_pairs r_ab ⊗ f_b←a (r_ab = x_b − x_a, f_b←a the
// force of a on b, so W is positive in compression), the energy dissipated by the dashpots
// Σ (f_n − k_n δ) v_n Δt, and the number of contacts that began (a pair overlapping now that did
// not overlap one step earlier: collisions).
#include <array>
#include <cstdint>
#include <vector>

#include "dpm/contact_model.hpp"
#include "dpm/particles.hpp"

namespace mlf::dpm {

struct PeriodicDemSettings {
    std::array<double, 3> box{1, 1, 1};  // edge lengths Lx, Ly, Lz, m
    double shear_rate = 0.0;             // γ̇, 1/s (Lees–Edwards when ≠ 0)
    double dt = 0.0;                     // s
    double skin_fraction = 0.3;          // Verlet skin / d_max
    double max_overlap_fraction = 0.05;  // SolverError above this δ/(r_a + r_b)
};

struct PeriodicDemCounters {
    long steps = 0;
    long rebuilds = 0;
    long collisions = 0;          // contacts begun since the start
    double dissipated = 0.0;      // J, since the start
    double max_overlap_fraction = 0.0;
};

class PeriodicDem {
public:
    // One contact coefficient set for every pair (monodisperse or same-material spheres).
    PeriodicDem(Species species, ContactCoefficients contact, ContactEnd end, PeriodicDemSettings settings);

    Particles& particles() { return p_; }
    const Particles& particles() const { return p_; }
    const Species& species() const { return species_; }
    const PeriodicDemSettings& settings() const { return settings_; }
    const ContactCoefficients& contact() const { return contact_; }
    // Replaces the contact coefficients (e.g. after an elastic warm-up).
    void set_contact(const ContactCoefficients& c) { contact_ = c; }
    double dt() const { return settings_.dt; }
    double time() const { return time_; }
    double volume() const { return settings_.box[0] * settings_.box[1] * settings_.box[2]; }
    double image_offset() const { return offset_; }  // Δ(t), m
    // Sets the clock and with it the Lees–Edwards offset Δ = γ̇ Lz t (mod Lx); call before
    // initialise() (checkpoints, tests).
    void set_time(double t);
    const PeriodicDemCounters& counters() const { return counters_; }
    void reset_overlap_record() { counters_.max_overlap_fraction = 0.0; }

    // Adds a particle of the species; returns its index.
    std::size_t add(double x, double y, double z, double vx, double vy, double vz);
    // Call after adding or moving particles: wraps them, builds the list, computes F(t).
    void initialise();
    void step();
    void run(long steps);

    // Contact virial of the last force evaluation, row-major 3×3, J (divide by V for a stress).
    const std::array<double, 9>& contact_virial() const { return virial_; }
    // Mean-flow velocity at height z (γ̇ (z − Lz/2) in x).
    double mean_flow(double z) const { return settings_.shear_rate * (z - 0.5 * settings_.box[2]); }
    // Elastic energy in the springs of the last force evaluation, J.
    double elastic_energy() const { return elastic_; }
    std::size_t pair_count() const { return nb_.size(); }

private:
    struct Shift {
        std::int8_t x, y, z;
    };
    void wrap();
    void rebuild();
    bool needs_rebuild() const;
    template <bool Clip>
    void forces();
    void compute_forces();

    Species species_;
    ContactCoefficients contact_;
    ContactEnd end_;
    PeriodicDemSettings settings_;
    Particles p_;
    double time_ = 0.0, offset_ = 0.0, offset_at_build_ = 0.0;
    double cell_ = 0.0, skin_ = 0.0;
    int nc_[3] = {1, 1, 1};
    std::vector<std::uint32_t> off_, nb_, cell_start_, cell_items_;
    std::vector<Shift> shift_;
    std::vector<double> x0_, y0_, z0_;
    std::array<std::vector<double>, 3> pred_;
    std::array<double, 9> virial_{};
    double elastic_ = 0.0;
    PeriodicDemCounters counters_;
};

}  // namespace mlf::dpm
