#pragma once
// Linear spring–dashpot soft-sphere contact (Cundall & Strack 1979; REFERENCE.md §4).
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
// Walls are a material too: the particle–wall pair uses m_eff = m of the particle.
#include <string>
#include <vector>

#include "dpm/particles.hpp"

namespace mlf::dpm {

enum class ContactEnd { Overlap, Force };
ContactEnd contact_end_from_string(const std::string& name);  // "overlap" | "force"
std::string to_string(ContactEnd end);

// Parameters of one material pair as a user gives them.
struct MaterialPairParams {
    double k_n = 0.0;               // N/m
    double e_n = 1.0;               // normal restitution
    double k_t_ratio = 2.0 / 7.0;   // k_t / k_n
    double eta_t_ratio = 0.5;       // η_t / η_n
    double friction = 0.0;          // Coulomb μ
};

// Derived coefficients for one species pair (or species–wall), as the kernel uses them.
struct ContactCoefficients {
    double k_n = 0, eta_n = 0, k_t = 0, eta_t = 0, mu = 0;
    double m_eff = 0;
    double t_c = 0;  // collision duration of the contact-end definition in use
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

    const ContactCoefficients& pair(int species_a, int species_b) const { return pp_[species_a * ns_ + species_b]; }
    const ContactCoefficients& wall(int species) const { return pw_[species]; }
    int species_count() const { return ns_; }
    ContactEnd contact_end() const { return end_; }
    // Shortest collision time over every pair in use (sets the time step).
    double min_collision_time() const;

private:
    int ns_ = 0;
    ContactEnd end_ = ContactEnd::Overlap;
    std::vector<ContactCoefficients> pp_;
    std::vector<ContactCoefficients> pw_;
};

}  // namespace mlf::dpm
