#include "dpm/granular_campaign.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "closures/ktgf/dissipation_lun.hpp"
#include "closures/ktgf/g0_carnahan_starling.hpp"
#include "closures/ktgf/ktgf_set.hpp"
#include "core/case_file.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "core/strings.hpp"
#include "dpm/contact/families.hpp"

namespace mlf::dpm {

namespace {
std::string fractions_check(const CaseValue& v) {
    const auto& list = std::get<std::vector<double>>(v);
    for (double x : list)
        if (!(x > 0.0) || x > 0.5) return fmt::format("solid fraction {} must lie in (0, 0.5]", x);
    return {};
}
}  // namespace

void add_ktgf_schema(CaseSchema& schema) {
    TableSpec& t = schema.table("ktgf", "granular DEM scenes (homogeneous cooling, Lees-Edwards shear) and the KTGF "
                                        "closure fit written for the TFM");
    t.key("diameter", ValueType::Real, "particle diameter").units("m").default_value(1e-3).min(0.0, false);
    t.key("density", ValueType::Real, "particle density").units("kg/m^3").default_value(2500.0).min(0.0, false);
    t.key("k_n", ValueType::Real, "normal spring stiffness").units("N/m").default_value(1000.0).min(0.0, false);
    t.key("e_n", ValueType::Real, "input normal restitution of the spring-dashpot").default_value(0.9).min(0.21).max(1.0, false);
    t.key("contact_end", ValueType::String, "contact end definition").default_value(std::string("overlap")).choices({"overlap", "force"});
    t.key("dt_fraction", ValueType::Real, "time step / collision time").default_value(0.04).min(0.0, false).max(0.1);
    t.key("friction", ValueType::Real, "Coulomb friction between the grains (0: smooth)").default_value(0.0).min(0.0).max(2.0);
    t.key("k_t_ratio", ValueType::Real, "k_t / k_n (normal = \"linear\")").default_value(2.0 / 7.0).min(0.0).max(1.0);
    t.key("eta_t_ratio", ValueType::Real, "eta_t / eta_n").default_value(0.5).min(0.0).max(1.0);
    add_contact_family_keys(t);
    t.key("particles", ValueType::Integer, "particles per scene").default_value(std::int64_t{1000}).min(64).max(200000);
    t.key("seed", ValueType::Integer, "random seed of positions and velocities").default_value(std::int64_t{1}).min(0);
    t.key("cooling_fractions", ValueType::RealList, "solid fractions of the homogeneous cooling scenes")
        .default_value(std::vector<double>{0.05, 0.1})
        .check(fractions_check);
    t.key("cooling_theta0", ValueType::Real, "granular temperature at the start of cooling").units("m^2/s^2").default_value(0.01).min(0.0, false);
    t.key("cooling_duration", ValueType::Real, "cooling time in Haff times of the input e").default_value(1.0).min(0.0, false).max(20.0);
    t.key("cooling_samples", ValueType::Integer, "samples of each cooling curve").default_value(std::int64_t{40}).min(4).max(10000);
    t.key("shear_fractions", ValueType::RealList, "solid fractions of the simple shear scenes")
        .default_value(std::vector<double>{0.1, 0.2, 0.3, 0.4})
        .check(fractions_check);
    t.key("shear_theta", ValueType::Real, "target granular temperature of the shear scenes (sets the shear rate)")
        .units("m^2/s^2")
        .default_value(0.01)
        .min(0.0, false);
    t.key("shear_warmup_collisions", ValueType::Real, "collisions per particle before averaging").default_value(40.0).min(0.0);
    t.key("shear_average_collisions", ValueType::Real, "collisions per particle averaged").default_value(80.0).min(1.0);
    t.key("blocks", ValueType::Integer, "blocks of the block averages").default_value(std::int64_t{10}).min(2).max(1000);
    t.key("viscosity_form", ValueType::String, "shear-viscosity form of the closure file (fitted: its prefactor, and "
                                               "for chialvo_sundaresan its jamming fraction)")
        .default_value(std::string("gidaspow"))
        .check([](const CaseValue& v) {
            const auto& names = ktgf::ktgf_registries().viscosity.names();
            const auto& name = std::get<std::string>(v);
            return std::find(names.begin(), names.end(), name) != names.end()
                       ? std::string()
                       : fmt::format("unknown viscosity form '{}'; known: {}", name, join(names, ", "));
        });
    t.key("out", ValueType::String, "closure file, relative to the stage folder").default_value(std::string("closures.toml"));
    TableSpec& d = t.table("shear_domain", "boundaries of the simple shear scenes (gradient z, flow x)");
    d.key("x", ValueType::String, "flow direction").default_value(std::string("periodic")).choices({"periodic", "walls"});
    d.key("y", ValueType::String, "vorticity direction (walls: shear between flat side walls)")
        .default_value(std::string("periodic"))
        .choices({"periodic", "walls"});
    d.key("z", ValueType::String, "gradient direction").default_value(std::string("lees_edwards")).choices({"lees_edwards"});
}

GranularCampaignSettings granular_campaign_settings(const CaseTable& c) {
    GranularCampaignSettings s;
    s.material.diameter = c.real("diameter");
    s.material.density = c.real("density");
    s.material.k_n = c.real("k_n");
    s.material.e_n = c.real("e_n");
    s.material.contact_end = contact_end_from_string(c.string("contact_end"));
    s.material.dt_fraction = c.real("dt_fraction");
    s.material.model = contact_model_names(c);
    s.material.friction = c.real("friction");
    s.material.k_t_ratio = c.real("k_t_ratio");
    s.material.eta_t_ratio = c.real("eta_t_ratio");
    s.material.rolling_friction = c.real("rolling_friction");
    s.material.youngs_modulus = c.real("youngs_modulus");
    s.material.poisson_ratio = c.real("poisson_ratio");
    s.material.impact_speed = c.real("impact_speed");
    const CaseTable& d = c.table("shear_domain");
    for (int a = 0; a < 3; ++a) s.shear_boundary[a] = boundary_from_string(d.string(std::string(1, "xyz"[a])));
    if (s.shear_boundary[2] == Boundary::LeesEdwards && s.shear_boundary[0] == Boundary::Walls)
        throw InputError(fmt::format(
            "[{}] x = \"walls\"{} with z = \"lees_edwards\"{}: the Lees-Edwards images slide along x, which "
            "must be periodic; set x = \"periodic\" (walls are possible in y)",
            d.path(), d.line("x") > 0 ? fmt::format(" (line {})", d.line("x")) : std::string(),
            d.line("z") > 0 ? fmt::format(" (line {})", d.line("z")) : std::string()));
    s.particles = static_cast<int>(c.integer("particles"));
    s.seed = static_cast<std::uint64_t>(c.integer("seed"));
    s.cooling_fractions = c.reals("cooling_fractions");
    s.cooling_theta0 = c.real("cooling_theta0");
    s.cooling_duration = c.real("cooling_duration");
    s.cooling_samples = static_cast<int>(c.integer("cooling_samples"));
    s.shear_fractions = c.reals("shear_fractions");
    s.shear_theta = c.real("shear_theta");
    s.shear_warmup = c.real("shear_warmup_collisions");
    s.shear_average = c.real("shear_average_collisions");
    s.blocks = static_cast<int>(c.integer("blocks"));
    s.out = c.string("out");
    s.viscosity_form = c.string("viscosity_form");
    if (s.cooling_fractions.empty())
        throw InputError("[ktgf] cooling_fractions is empty: the restitution fit needs at least one cooling scene");
    if (s.shear_fractions.empty())
        throw InputError("[ktgf] shear_fractions is empty: the prefactor fits need at least one shear scene");
    return s;
}

namespace {
void write_cooling(const GranularCampaignResult& r, double e_b, const GranularMaterial& m, Manifest& manifest) {
    CsvTable curves, rates;
    curves.columns = {"phi", "t", "theta", "theta_haff_binary", "theta_rot"};
    rates.columns = {"phi", "t_mid", "theta_mid", "omega", "omega_enskog", "gamma", "gamma_lun"};
    const ktgf::DissipationLun lun;
    for (const CoolingResult& c : r.cooling) {
        const double phi = c.solid_fraction, g0 = ktgf::CarnahanStarling{}.g0(phi);
        const double inv_tau = haff_inverse_time(phi, m.diameter, c.theta0, e_b);
        for (std::size_t k = 0; k < c.t.size(); ++k)
            curves.add_row({phi, c.t[k], c.theta[k], haff_theta(c.t[k], c.theta0, inv_tau), c.theta_rot[k]});
        for (std::size_t k = 0; k < c.omega.size(); ++k)
            rates.add_row({phi, 0.5 * (c.t[k] + c.t[k + 1]), c.theta_mid[k], c.omega[k],
                           enskog_collision_frequency(phi, m.diameter, c.theta_mid[k]), c.gamma[k],
                           lun.gamma_s(phi, g0, c.theta_mid[k], 0.0, m.density, m.diameter, e_b)});
    }
    write_csv(manifest.path("cooling_curves.csv"), curves);
    manifest.add_file("cooling_curves.csv", "homogeneous cooling: Theta(t) and Haff's law at the binary-collision e");
    write_csv(manifest.path("cooling_rates.csv"), rates);
    manifest.add_file("cooling_rates.csv", "homogeneous cooling: collision frequency and dissipation rate per interval");
}

void write_shear(const GranularCampaignResult& r, const GranularMaterial& m, Manifest& manifest) {
    CsvTable t;
    t.columns = {"phi", "shear_rate", "theta", "theta_se", "theta_n_eff", "theta_bagnold", "theta_kt",
                 "p", "p_se", "p_kinetic", "p_contact", "mu", "mu_se", "gamma", "gamma_se", "omega",
                 "omega_enskog", "work_over_dissipation", "p_group", "p_group_se", "mu_group", "mu_group_se",
                 "gamma_group", "gamma_group_se"};
    for (const ShearResult& s : r.shear) {
        t.add_row({s.solid_fraction, s.shear_rate, s.theta.mean, s.theta.sigma, s.theta.n_eff, s.theta_bagnold,
                   s.theta_kt, s.pressure.mean, s.pressure.sigma, s.pressure_kinetic.mean, s.pressure_contact.mean,
                   s.viscosity.mean, s.viscosity.sigma, s.dissipation.mean, s.dissipation.sigma,
                   s.collision_frequency.mean,
                   enskog_collision_frequency(s.solid_fraction, m.diameter, s.theta.mean), s.shear_work.mean / s.dissipation.mean, s.pressure_group.mean,
                   s.pressure_group.sigma, s.viscosity_group.mean, s.viscosity_group.sigma,
                   s.dissipation_group.mean, s.dissipation_group.sigma});
    }
    write_csv(manifest.path("shear_stats.csv"), t);
    manifest.add_file("shear_stats.csv", "Lees-Edwards simple shear: steady Theta, stresses, dissipation and groups");
}
}  // namespace

GranularCampaignResult run_granular_campaign(const GranularCampaignSettings& s, Manifest& manifest) {
    GranularCampaignResult r;
    const GranularMaterial& m = s.material;
    r.binary_restitution = binary_restitution(m, std::sqrt(3.0 * s.cooling_theta0));
    spdlog::info("ktgf: input e = {}, binary-collision e of the integrator = {:.5f} (dt = t_c * {})", m.e_n,
                 r.binary_restitution, m.dt_fraction);
    Progress progress("ktgf scenes", static_cast<double>(s.cooling_fractions.size() + s.shear_fractions.size()),
                      "scenes");
    double done = 0;
    for (double phi : s.cooling_fractions) {
        CoolingSettings c;
        c.solid_fraction = phi;
        c.particles = s.particles;
        c.theta0 = s.cooling_theta0;
        c.duration = s.cooling_duration;
        c.samples = s.cooling_samples;
        c.seed = s.seed;
        r.cooling.push_back(run_cooling(m, c));
        progress.update(++done);
    }
    for (double phi : s.shear_fractions) {
        ShearSettings c;
        c.solid_fraction = phi;
        c.particles = s.particles;
        c.theta_target = s.shear_theta;
        c.warmup_collisions = s.shear_warmup;
        c.average_collisions = s.shear_average;
        c.blocks = s.blocks;
        c.seed = s.seed;
        c.boundary = s.shear_boundary;
        r.shear.push_back(run_shear(m, c));
        const ShearResult& x = r.shear.back();
        spdlog::info("ktgf shear phi = {}: rate {:.4g} 1/s, Theta = {:.4g} +- {:.2g} (Bagnold K3/K4 {:.4g}, "
                     "Gidaspow/Lun {:.4g}), p = {:.4g} Pa, mu = {:.4g} Pa s",
                     phi, x.shear_rate, x.theta.mean, x.theta.sigma, x.theta_bagnold, x.theta_kt, x.pressure.mean,
                     x.viscosity.mean);
        progress.update(++done);
    }
    progress.finish();
    write_cooling(r, r.binary_restitution, m, manifest);
    write_shear(r, m, manifest);
    manifest.set_derived("ktgf_binary_restitution", r.binary_restitution);
    manifest.set_derived("ktgf_collision_time_s", granular_contact(m).t_c);
    manifest.set_derived("ktgf_time_step_s", granular_time_step(m));
    return r;
}

}  // namespace mlf::dpm
