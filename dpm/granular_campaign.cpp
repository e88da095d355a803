#include "dpm/granular_campaign.hpp"

#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "closures/ktgf/dissipation_lun.hpp"
#include "closures/ktgf/g0_carnahan_starling.hpp"
#include "core/case_binding.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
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

namespace {
// The [ktgf] table: every key bound to the member it fills (core/case_binding.hpp).
const TableBinding<GranularCampaignSettings>& ktgf_binding() {
    using S = GranularCampaignSettings;
    static const TableBinding<S> binding = [] {
        TableBinding<S> t("ktgf", "granular DEM scenes (homogeneous cooling, Lees-Edwards shear) and the KTGF "
                                  "closure fit written for the TFM");
        auto& m = t.within(&S::material);
        m.key("diameter", &GranularMaterial::diameter, "particle diameter").units("m").min(0.0, false);
        m.key("density", &GranularMaterial::density, "particle density").units("kg/m^3").min(0.0, false);
        m.key("k_n", &GranularMaterial::k_n, "normal spring stiffness").units("N/m").min(0.0, false);
        m.key("e_n", &GranularMaterial::e_n, "input normal restitution of the spring-dashpot").min(0.21).max(1.0, false);
        m.choice("contact_end", &GranularMaterial::contact_end, contact_end_names(), "contact end definition");
        m.key("dt_fraction", &GranularMaterial::dt_fraction, "time step / collision time").min(0.0, false).max(0.1);
        m.key("friction", &GranularMaterial::friction, "Coulomb friction between the grains (0: smooth)").min(0.0).max(2.0);
        m.key("k_t_ratio", &GranularMaterial::k_t_ratio, "k_t / k_n (normal = \"linear\")").min(0.0).max(1.0);
        m.key("eta_t_ratio", &GranularMaterial::eta_t_ratio, "eta_t / eta_n").min(0.0).max(1.0);
        bind_contact_family_keys(m, &GranularMaterial::model);
        t.key("particles", &S::particles, "particles per scene").min(64).max(200000);
        t.key("seed", &S::seed, "random seed of positions and velocities").min(0);
        t.key("cooling_fractions", &S::cooling_fractions, "solid fractions of the homogeneous cooling scenes").check(fractions_check);
        t.key("cooling_theta0", &S::cooling_theta0, "granular temperature at the start of cooling").units("m^2/s^2").min(0.0, false);
        t.key("cooling_duration", &S::cooling_duration, "cooling time in Haff times of the input e").min(0.0, false).max(20.0);
        t.key("cooling_samples", &S::cooling_samples, "samples of each cooling curve").min(4).max(10000);
        t.key("shear_fractions", &S::shear_fractions, "solid fractions of the simple shear scenes").check(fractions_check);
        t.key("shear_theta", &S::shear_theta, "target granular temperature of the shear scenes (sets the shear rate)")
            .units("m^2/s^2")
            .min(0.0, false);
        t.key("shear_warmup_collisions", &S::shear_warmup, "collisions per particle before averaging").min(0.0);
        t.key("shear_average_collisions", &S::shear_average, "collisions per particle averaged").min(1.0);
        t.key("blocks", &S::blocks, "blocks of the block averages").min(2).max(1000);
        t.key("out", &S::out, "closure file, relative to the stage folder");
        auto& d = t.table("shear_domain", "boundaries of the simple shear scenes (gradient z, flow x)");
        const auto& names = boundary_names();
        auto axis = [](int a) { return [a](S& s) -> Boundary& { return s.shear_boundary[a]; }; };
        d.choice("x", axis(0), only(names, {Boundary::Periodic, Boundary::Walls}), "flow direction");
        d.choice("y", axis(1), only(names, {Boundary::Periodic, Boundary::Walls}),
                 "vorticity direction (walls: shear between flat side walls)");
        d.choice("z", axis(2), only(names, {Boundary::LeesEdwards}), "gradient direction");
        return t;
    }();
    return binding;
}
}  // namespace

void add_ktgf_schema(CaseSchema& schema) { schema.add(ktgf_binding().spec()); }

GranularCampaignSettings granular_campaign_settings(const CaseTable& c) {
    GranularCampaignSettings s = ktgf_binding().read(c);
    const CaseTable& d = c.table("shear_domain");
    if (s.shear_boundary[2] == Boundary::LeesEdwards && s.shear_boundary[0] == Boundary::Walls)
        throw InputError(fmt::format(
            "[{}] x = \"walls\"{} with z = \"lees_edwards\"{}: the Lees-Edwards images slide along x, which "
            "must be periodic; set x = \"periodic\" (walls are possible in y)",
            d.path(), d.line("x") > 0 ? fmt::format(" (line {})", d.line("x")) : std::string(),
            d.line("z") > 0 ? fmt::format(" (line {})", d.line("z")) : std::string()));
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
