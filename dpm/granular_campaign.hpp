#pragma once
// The DEM half of the "ktgf" stage: the [ktgf] case table, and a campaign of granular scenes
// (dpm/granular_scenes.hpp) over lists of solids fractions whose statistics the KTGF fit
// (fitting/ktgf_fit.hpp) turns into closures. The stage itself is glued in workflows/stages.cpp.
//
//   [ktgf]
//   diameter = 1e-3            # m
//   density = 2500             # kg/m³
//   k_n = 1000                 # N/m, linear spring
//   e_n = 0.9                  # input restitution of the spring–dashpot
//   contact_end = "overlap"    # or "force" (dpm/contact_model.hpp)
//   dt_fraction = 0.04         # Δt / t_c
//   normal = "linear"          # contact families (dpm/contact/model.hpp); "hertz" reads
//   tangential = "coulomb"     #   youngs_modulus, poisson_ratio, impact_speed
//   rolling = "none"           #   "constant" reads rolling_friction
//   cohesion = "none"
//   friction = 0.0             # Coulomb μ (0: smooth spheres); k_t_ratio, eta_t_ratio as [dpm.contact]
//   (in a [workflow] case every contact key not set here comes from [dpm.contact])
//   particles = 1000           # per scene
//   seed = 1
//   cooling_fractions = [0.05, 0.1]   # homogeneous cooling scenes (e_eff fit)
//   cooling_theta0 = 0.01      # m²/s²
//   cooling_duration = 1.0     # in Haff times of the input e
//   cooling_samples = 40
//   shear_fractions = [0.1, 0.2, 0.3, 0.4]   # Lees–Edwards simple shear scenes (p, μ, γ groups)
//   shear_theta = 0.01         # m²/s², sets each scene's γ̇ (dpm::kt_shear_rate)
//   shear_warmup_collisions = 40
//   shear_average_collisions = 80
//   blocks = 10                # block averages
//   viscosity_form = "gidaspow"  # or "kuipers", "chialvo_sundaresan" (closures/ktgf/ktgf_set.hpp)
//   out = "closures.toml"      # closure file, relative to the stage folder
//   [ktgf.shear_domain]        # boundaries of the shear scenes: x = "periodic" | "walls",
//   x = "periodic"             #   y = "periodic" | "walls", z = "lees_edwards"
//
// Files written into the manifest's folder: cooling_curves.csv (phi, t, theta, theta_haff_binary,
// theta_rot),
// cooling_rates.csv (per sample interval: phi, t_mid, theta_mid, omega, omega_enskog, gamma,
// gamma_lun), shear_stats.csv (one row per shear fraction: rate, Θ, p, μ, Γ, ω with standard
// errors, N_eff, the three groups, the Bagnold and KT Θ, shear work / dissipation).
#include <cstdint>
#include <string>
#include <vector>

#include "dpm/granular_scenes.hpp"

namespace mlf {
class CaseSchema;
class CaseTable;
class Manifest;
}  // namespace mlf

namespace mlf::dpm {

struct GranularCampaignSettings {
    GranularMaterial material;
    int particles = 1000;
    std::uint64_t seed = 1;
    std::vector<double> cooling_fractions{0.05, 0.1};
    double cooling_theta0 = 0.01, cooling_duration = 1.0;
    int cooling_samples = 40;
    std::vector<double> shear_fractions{0.1, 0.2, 0.3, 0.4};
    double shear_theta = 0.01, shear_warmup = 40, shear_average = 80;
    int blocks = 10;
    std::string out = "closures.toml";
    std::string viscosity_form = "gidaspow";  // of the closure file (fitting/ktgf_fit.hpp)
    std::array<Boundary, 3> shear_boundary{Boundary::Periodic, Boundary::Periodic, Boundary::LeesEdwards};
};

void add_ktgf_schema(CaseSchema& schema);
GranularCampaignSettings granular_campaign_settings(const CaseTable& ktgf);

struct GranularCampaignResult {
    double binary_restitution = 0;  // e of a head-on collision with the integrator
    std::vector<CoolingResult> cooling;
    std::vector<ShearResult> shear;
};

// Runs every scene and writes the CSV files into manifest.run_dir().
GranularCampaignResult run_granular_campaign(const GranularCampaignSettings& s, Manifest& manifest);

}  // namespace mlf::dpm
