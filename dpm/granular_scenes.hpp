#pragma once
// Granular scenes without gas that measure what the KTGF closures need (the kinetic-theory
// quantities Θ, p, μ, Γ of docs/validation/dpm.md), run by the DEM engine of every scene
// (dpm/dem_system.hpp) in a periodic (cooling) or Lees–Edwards (shear) box with the contact model
// of the material — frictional, rolling-resistant or Hertzian as the DPM it describes:
//
//   homogeneous cooling: a periodic box at solids fraction φ, Maxwellian velocities (seeded),
//     thermalised elastically (frictional grains: then with friction, translation held at Θ₀,
//     until the spin is in balance, CoolingSettings::rotation_warmup_collisions), then cooling:
//     Θ(t) = ⅓⟨c·c⟩, the collision frequency per particle
//     ω = 2 ΔN_coll/(N Δt) and the dissipation rate Γ = ΔE_diss/(V Δt). Haff's law
//     Θ = Θ₀/(1+t/τ)², τ⁻¹ = (1−e²) ω_E(Θ₀)/6, ω_E = 4√π n g₀ d² √Θ = 24 φ g₀ √(Θ/π)/d.
//   simple shear: Lees–Edwards boundaries at shear rate γ̇ (flow x, gradient z), steady state:
//     kinetic stress (1/V)Σ m c⊗c with c = v − γ̇(z − Lz/2) e_x, contact stress (1/V)Σ r_ab⊗f_b←a,
//     p = ⅓ tr σ, μ = −σ_xz/γ̇ (σ positive in compression), Γ, ω; block averages give each mean's
//     standard error σ and the effective number of independent samples N_eff.
//
// Units: SI throughout (Θ in m²/s²). Θ follows the KTGF convention (per unit mass), so the
// temperature T is m Θ; the rotational temperature is Θ_rot = I⟨ω·ω⟩/(3m).
#include <array>
#include <cstdint>
#include <vector>

#include "dpm/contact_model.hpp"
#include "dpm/domain/domain.hpp"

namespace mlf::dpm {

struct GranularMaterial {
    double diameter = 1e-3;  // m
    double density = 2500;   // kg/m³
    double k_n = 1000;       // N/m (normal "linear")
    double e_n = 0.9;        // input restitution of the spring–dashpot
    ContactEnd contact_end = ContactEnd::Overlap;
    double dt_fraction = 0.04;  // Δt / t_c
    // The contact model (dpm/contact/model.hpp) and the coefficients of its families; the
    // defaults are smooth spheres (friction 0).
    ContactModelNames model;
    double friction = 0.0, k_t_ratio = 2.0 / 7.0, eta_t_ratio = 0.5, rolling_friction = 0.0;
    double youngs_modulus = 6.3e10, poisson_ratio = 0.25, impact_speed = 1.0;  // normal "hertz"
};

// The contact table of the material (one species "grain"; walls of the same material);
// `elastic`: e_n = 1 and no friction or rolling resistance (the thermalisation before cooling).
ContactTable granular_table(const GranularMaterial& m, bool elastic = false);
ContactCoefficients granular_contact(const GranularMaterial& m, bool elastic = false);
double granular_time_step(const GranularMaterial& m);

// Kinetic-theory reference values (Carnahan–Starling g₀).
double enskog_collision_frequency(double phi, double d, double theta);
double haff_inverse_time(double phi, double d, double theta0, double e);
inline double haff_theta(double t, double theta0, double inv_tau) {
    const double s = 1.0 + t * inv_tau;
    return theta0 / (s * s);
}
// Simple shear steady state Θ = K₃γ̇²/(K₄ε_s) (Bagnold scaling; closures/ktgf/algebraic_theta.hpp,
// OpenFOAM form f = 1) and its inverse, the shear rate that gives Θ.
double bagnold_theta(double phi, double d, double rho, double e, double shear_rate);
double bagnold_shear_rate(double phi, double d, double rho, double e, double theta);
// The same balance μ_s γ̇² = γ_s with the closure set's own Gidaspow μ_s and Lun γ_s, which keep
// the dilute (1/g₀) viscosity that K₃ lacks: Θ = μ*(γ̇d)²/γ*, μ* = μ_s/(ρ_s d√Θ),
// γ* = γ_s d/(ρ_s Θ^{3/2}). Used to start the shear scene near its steady state.
double kt_shear_theta(double phi, double d, double rho, double e, double shear_rate);
double kt_shear_rate(double phi, double d, double rho, double e, double theta);

// Restitution the discrete integrator returns in a head-on binary collision at `impact_speed`
// (relative normal speed, m/s): the effective e of the soft-sphere input.
double binary_restitution(const GranularMaterial& m, double impact_speed);
// Tangential restitution β = −g_t'·ĝ_t/|g_t| of an oblique binary collision of non-rotating
// spheres (g_t the relative contact-point velocity in the tangent plane): −1 smooth, +1 perfectly
// rough. For a Coulomb spring it depends on the impact angle unless the contact sticks throughout.
double binary_tangential_restitution(const GranularMaterial& m, double normal_speed, double tangential_speed);

struct BlockStats {
    double mean = 0, sigma = 0;  // mean and its standard error
    double n_eff = 0;            // var(series)/σ²: effective number of independent samples
    int blocks = 0;
};
BlockStats block_average(const std::vector<double>& series, int blocks);

// Restitution whose Haff time measures a cooling scene's duration: the input e for smooth grains,
// the Chialvo–Sundaresan e_eff (closures/ktgf/effective_restitution.hpp) for frictional ones, so
// that a frictional curve spans the same decay of Θ as a smooth one. Only the time window
// depends on it, not the fitted e.
double cooling_restitution(const GranularMaterial& m);

struct CoolingSettings {
    double solid_fraction = 0.1;
    int particles = 1000;
    double theta0 = 0.01;           // m²/s² at the start of cooling
    double duration = 1.0;          // in Haff times τ of cooling_restitution(m)
    int samples = 60;
    double warmup_collisions = 4;   // elastic thermalisation, collisions per particle
    // Frictional grains: collisions per particle with the translation held at Θ₀ that bring the
    // rotational temperature into balance before t = 0.
    double rotation_warmup_collisions = 20;
    std::uint64_t seed = 1;
};

struct CoolingResult {
    double solid_fraction = 0, box = 0, theta0 = 0;
    int particles = 0;
    std::vector<double> t, theta, theta_rot;     // samples, t = 0 at the start of cooling
    std::vector<double> omega, gamma, theta_mid;  // per interval: ω [1/s], Γ [W/m³], mean Θ
    long collisions = 0, steps = 0;
    double max_overlap = 0;
    // Frictional grains: effective e of the balance before cooling (translation held at Θ₀, spin
    // in balance with it), with its standard error, and Θ_rot/Θ of that balance; 0 for smooth ones.
    double driven_restitution = 0, driven_restitution_se = 0, driven_rotation_ratio = 0;
};
CoolingResult run_cooling(const GranularMaterial& m, const CoolingSettings& s);

struct ShearSettings {
    double solid_fraction = 0.2;
    int particles = 1000;
    double theta_target = 0.01;        // sets γ̇ through kt_shear_rate when shear_rate = 0
    double shear_rate = 0.0;           // 1/s
    double warmup_collisions = 40;     // per particle, before averaging
    double average_collisions = 80;    // per particle, averaged
    int blocks = 10;
    std::uint64_t seed = 1;
    // Boundary kinds along x, y, z (z Lees–Edwards; y may be walls: shear between side walls).
    std::array<Boundary, 3> boundary{Boundary::Periodic, Boundary::Periodic, Boundary::LeesEdwards};
};

struct ShearResult {
    double solid_fraction = 0, shear_rate = 0;
    std::array<double, 3> box{};
    BlockStats theta, pressure, pressure_kinetic, pressure_contact, sigma_xz, viscosity;
    BlockStats dissipation, collision_frequency, shear_work;  // Γ and −σ_xz γ̇ in W/m³
    // Dimensionless groups of docs/physics/tfm.md §5, block-averaged sample by sample:
    // p/(ε_sρ_sΘ), μ/(ρ_s d√Θ), Γd/(ρ_sΘ^{3/2}).
    BlockStats pressure_group, viscosity_group, dissipation_group;
    // Contact stress components σ_xz, σ_zx (W/V) and their difference (zero in the mean: the
    // antisymmetric part balances the mean rate of change of the particles' spin); Θ_rot.
    BlockStats contact_xz, contact_zx, contact_antisymmetric, theta_rot;
    double theta_bagnold = 0;  // K₃γ̇²/(K₄ε_s) at this γ̇ and the input e
    double theta_kt = 0;       // kt_shear_theta at this γ̇ and the input e
    long steps = 0;
    double max_overlap = 0;
};
ShearResult run_shear(const GranularMaterial& m, const ShearSettings& s);

}  // namespace mlf::dpm
