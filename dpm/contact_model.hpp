#pragma once
// The contact table: per species pair (and species–wall) the coefficients of the contact model
// composed from families by name (dpm/contact/model.hpp), filled from the materials' parameters.
// For the default model (normal "linear", tangential "coulomb", rolling "none"), the linear
// spring–dashpot soft-sphere contact (Cundall & Strack 1979):
//
//   normal      F_n = −(k_n δ + η_n v_n) n,   δ the overlap, v_n the approach speed
//   tangential  F_t = −k_t ξ − η_t v_t,       ξ the tangential spring, accumulated over the
//               contact (ξ += v_t Δt) and rotated into the current tangent plane each step
//   Coulomb     |F_t| ≤ μ |F_n|; when sliding F_t = μ|F_n| F_t/|F_t| and ξ = −(F_t + η_t v_t)/k_t
//
// Defaults k_t = (2/7) k_n and η_t = ½ η_n (MFiX). The damping η_n follows from the normal
// restitution e_n with the pair's effective mass m_eff; two definitions of the contact end are
// offered, named in the case file (`contact_end`):
//
//   "overlap" (default; MFiX, LIGGGHTS hooke): the normal force may turn attractive at the end and
//       the contact ends when the overlap vanishes. Then
//       η_n = 2√(k_n m_eff)|ln e| / √(π² + ln²e),  t_c = π/√(k_n/m_eff − β²),  e = exp(−β t_c),
//       β = η_n/(2 m_eff); the returned e equals the input exactly in the continuous solution.
//   "force" (Schwager & Pöschel 2007, Granular Matter 9:465): the normal force is clipped at zero,
//       the contact ends when it vanishes. Then t_c = [π − arctan(2βω/(ω² − β²))]/ω (β < ω₀/√2)
//       and e = exp(−β t_c); η_n is found from e by inverting that relation (bisection), so the
//       returned e again equals the input. Needs e ≥ exp(−π/2) ≈ 0.208.
//
// Walls are a material too: the particle–wall pair uses m_eff = m of the particle (and R* = r).
// Normal "hertz" (dpm/contact/normal_hertz.hpp) reads youngs_modulus and poisson_ratio of the pair
// and the characteristic impact speed of its collision time; rolling "constant" reads
// rolling_friction (dpm/contact/rolling_constant.hpp).
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "dpm/contact/coefficients.hpp"
#include "dpm/contact/model.hpp"
#include "dpm/particles.hpp"

namespace mlf::dpm {

enum class ContactEnd { Overlap, Force };
const EnumNames<ContactEnd>& contact_end_names();  // "overlap", "force"
ContactEnd contact_end_from_string(const std::string& name);
std::string to_string(ContactEnd end);

// Parameters of one material pair as a user gives them.
struct MaterialPairParams {
    double k_n = 0.0;               // N/m
    double e_n = 1.0;               // normal restitution
    double k_t_ratio = 2.0 / 7.0;   // k_t / k_n
    double eta_t_ratio = 0.5;       // η_t / η_n
    double friction = 0.0;          // Coulomb μ
    double youngs_modulus = 6.3e10;  // Pa (normal "hertz"; soda-lime glass)
    double poisson_ratio = 0.25;     // (normal "hertz")
    double rolling_friction = 0.0;   // μ_r (rolling "constant")
    double hamaker = 0.0;            // J, Hamaker constant of the pair (cohesion "van_der_waals")
};

// The model of a table: family names, contact end, and the impact speed at which the Hertz
// collision time (which falls as v^{-1/5}) sets the time step.
struct ContactModelChoice {
    ContactModelNames names;
    ContactEnd end = ContactEnd::Overlap;
    double impact_speed = 1.0;  // m/s
    // cohesion "van_der_waals": the gap below which the force is capped and the gap from which it is
    // dropped (dpm/contact/cohesion_van_der_waals.hpp)
    double vdw_min_separation = 4e-10;  // m
    double vdw_cutoff = 1e-6;           // m
};

// Damping η_n for restitution e (0 < e ≤ 1) and the collision duration, for either definition.
double damping_from_restitution(double k_n, double m_eff, double e, ContactEnd end);
double collision_time(double k_n, double m_eff, double eta_n, ContactEnd end);
// Restitution returned by the continuous model for given damping (the inverse of the above).
double restitution_from_damping(double k_n, double m_eff, double eta_n, ContactEnd end);

// Species-pair and species–wall coefficients, filled from materials and pair parameters.
class ContactTable {
public:
    // `materials` names the materials of the species; "wall" is reserved for the box walls.
    // `pair(a, b)` must give the parameters of every material pair in use, including (m, "wall").
    ContactTable(const std::vector<Species>& species, const std::vector<std::string>& materials,
                 const std::vector<std::pair<std::pair<std::string, std::string>, MaterialPairParams>>& pairs,
                 ContactEnd end);
    ContactTable(const std::vector<Species>& species, const std::vector<std::string>& materials,
                 const std::vector<std::pair<std::pair<std::string, std::string>, MaterialPairParams>>& pairs,
                 const ContactModelChoice& model);

    const ContactCoefficients& pair(int species_a, int species_b) const { return pp_[species_a * ns_ + species_b]; }
    const ContactCoefficients& wall(int species) const { return pw_[species]; }
    int species_count() const { return ns_; }
    ContactEnd contact_end() const { return choice_.end; }
    const ContactModelChoice& model() const { return choice_; }
    // The families the engine runs: as named, except that a family whose coefficient is zero for
    // every pair (Coulomb with friction 0, constant rolling with rolling_friction 0) is "none".
    const ContactFamilies& families() const { return families_; }
    // The gap across which the cohesion family still acts (0 unless "van_der_waals"): the
    // neighbour list reaches that far beyond contact.
    double cohesion_range() const;
    // Shortest collision time over every pair in use (sets the time step).
    double min_collision_time() const;
    // "t_c = ... s" with, for Hertz, the impact speed it refers to (for messages).
    std::string describe_collision_time() const;

private:
    int ns_ = 0;
    ContactModelChoice choice_;
    ContactFamilies families_;
    std::vector<ContactCoefficients> pp_;
    std::vector<ContactCoefficients> pw_;
};

}  // namespace mlf::dpm
