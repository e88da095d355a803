#pragma once
// Two-way coupling between the particles and the gas (Deen et al. 2006, eq. 7, Model A of
// docs/physics/conventions.md §1).
//
// Distribution function D (Hoomans et al. 1996, volume weighting): each particle's volume is
// spread as a cube of equal volume (edge s = d (π/6)^{1/3}) over the control volumes it overlaps,
// with weights = overlap volume / particle volume. The weights sum to 1, are continuous in the
// particle position, and need a gas cell no smaller than s (checked at set-up). The same cube gives
//   porosity  ε_c = 1 − Σ_i V_i w_ic / V_c, floored at `porosity_floor` (every hit is counted),
//   gas velocity and pressure gradient at a particle, from the face control volumes of each
//   velocity component (the weight of a boundary face with prescribed velocity goes to the
//   nearest solved face, so every particle exchanges its drag with the gas),
//   the drag sink of the gas: B_f = Σ_i w_if γ_i / V_f and S_f = Σ_i w_if γ_i v_i / V_f.
// Drag on particle i (docs/physics/conventions.md §1): F_i = γ_i (u_i − v_i), γ_i = 3π μ d (1−φ_i) F_d(φ_i,
// Re_i), Re_i = ρ_g d (1−φ_i)|u_i − v_i|/μ, plus −V_i ∇p. γ_i is evaluated from the old gas velocity,
// the force from the new one with the same weights, so the drag the gas loses equals the drag the
// particles gain to round-off (on the solved axes; in pseudo-2D the y drag acts on particles only,
// against a gas at rest in y). The force is held over the DEM sub-steps of one gas step.
#include <cstdint>
#include <vector>

#include "closures/drag_law.hpp"
#include "dpm/gas_phase.hpp"
#include "dpm/particles.hpp"

namespace mlf::dpm {

struct CouplingSettings {
    double porosity_floor = 0.25;  // below random close packing's 0.36; a hit means an over-packed cell
};

class Coupling {
public:
    Coupling(const grid::StaggeredGrid& grid, CouplingSettings settings, DragLaw law, double max_diameter);

    // Sets gas.eps_old = gas.eps and gas.eps from the particles; computes the weights.
    void map_porosity(const Particles& p, GasPhase& gas);
    // γ_i from the current gas velocity and the particle solid fraction; fills gas.B and gas.S.
    void assemble_drag(const Particles& p, GasPhase& gas);
    // Drag + pressure-gradient force on each particle (p.ex, ey, ez) from the gas after its step.
    void particle_forces(Particles& p, const GasPhase& gas);

    // Σ_i of the drag (without pressure gradient) of the last particle_forces() along `axis`.
    double particle_drag_momentum(int axis) const { return drag_sum_[axis]; }
    long floor_hits() const { return floor_hits_; }         // cells floored, summed over every mapping
    long last_floor_hits() const { return last_floor_hits_; }
    const DragLaw& drag_law() const { return law_; }
    const std::vector<double>& solid_fraction_at_particles() const { return phi_; }
    const std::vector<double>& gamma() const { return gamma_; }
    // Re = ρ_g d (1−φ)|u−v|/μ of each particle at the last assemble_drag().
    const std::vector<double>& reynolds_at_particles() const { return re_; }
    // |drag| of each particle at the last particle_forces() (without the pressure gradient), N.
    const std::vector<double>& drag_magnitudes() const { return drag_mag_; }
    void set_floor_hits(long hits) { floor_hits_ = hits; }

private:
    // Face weights of particle i for component `axis` over solved faces; calls f(face_index, w).
    template <class F>
    void for_faces(std::size_t i, int axis, const GasPhase& gas, F&& f) const;
    double interpolate_u(std::size_t i, int axis, const GasPhase& gas) const;

    grid::StaggeredGrid grid_;
    CouplingSettings settings_;
    DragLaw law_;
    std::vector<std::int32_t> cell_lo_, face_lo_;  // 3 per particle
    std::vector<double> cell_w_, face_w_;          // 6 per particle: (w0, w1) per axis
    std::vector<double> gamma_, phi_, re_, drag_mag_;
    double drag_sum_[3] = {0, 0, 0};
    long floor_hits_ = 0, last_floor_hits_ = 0;
};

}  // namespace mlf::dpm
