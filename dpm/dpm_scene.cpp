#include "dpm/dpm_scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "closures/drag_law.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dpm/contact/families.hpp"

namespace mlf::dpm {

long DpmScene::gas_steps() const { return std::max(1L, std::lround(end_time / gas.dt)); }

long DpmScene::every(double interval) const {
    if (!(interval > 0.0)) return 0;
    return std::max(1L, std::lround(interval / gas.dt));
}

long DpmScene::particle_count() const {
    long n = 0;
    for (const auto& s : species) n += s.count;
    return n;
}

namespace {
std::string positive_list_check(const CaseValue& v, std::size_t size) {
    if (const auto* r = std::get_if<std::vector<double>>(&v)) {
        if (r->size() != size) return fmt::format("needs {} values", size);
        for (double x : *r)
            if (!(x > 0.0)) return fmt::format("value {} must be positive", x);
    }
    if (const auto* r = std::get_if<std::vector<std::int64_t>>(&v)) {
        if (r->size() != size) return fmt::format("needs {} values", size);
        for (auto x : *r)
            if (x < 1 || x > 4000) return fmt::format("cell count {} must lie in [1, 4000]", x);
    }
    return {};
}

std::string ramp_check(const CaseValue& v) {
    for (double x : std::get<std::vector<double>>(v))
        if (!(x >= 0.0) || x > 100.0) return fmt::format("ramp velocity {} must lie in [0, 100] m/s", x);
    return {};
}
}  // namespace

void add_dpm_schema(CaseSchema& schema) {
    TableSpec& t = schema.table("dpm", "CFD-DEM (soft spheres + volume-averaged gas): a bed scene");
    t.key("box", ValueType::RealList, "box width, depth, height (x, y, z)").units("m")
        .default_value(std::vector<double>{0.15, 0.015, 0.45})
        .check([](const CaseValue& v) { return positive_list_check(v, 3); });
    t.key("cells", ValueType::IntegerList, "gas cells along x, y, z (ny = 1: pseudo-2D, one cell through the depth)")
        .default_value(std::vector<std::int64_t>{15, 1, 45})
        .check([](const CaseValue& v) { return positive_list_check(v, 3); });
    t.key("packing", ValueType::Real, "solids fraction that turns a species' bed_height into a count")
        .default_value(0.6).min(0.05).max(0.64);
    t.key("fill_spacing", ValueType::Real, "initial lattice pitch / largest diameter").default_value(1.1).min(1.01).max(3.0);
    t.key("seed", ValueType::Integer, "random seed of the initial placement").default_value(std::int64_t{1}).min(0);
    t.key("initial_state", ValueType::String,
          "particles.h5 of an earlier run: start from its last snapshot instead of the lattice (species counts must match)")
        .default_value(std::string(""));
    t.key("drag", ValueType::String, "drag law: a closures name (mlf drag list) or fitted:PATH")
        .default_value(std::string("ergun_wen_yu_min"));
    t.key("porosity_floor", ValueType::Real, "lowest porosity the coupling passes to the gas (hits are counted)")
        .default_value(0.25).min(0.01).max(0.5);
    // One thread by default: below ~10⁴ particles the fork/join of every DEM sub-step costs more
    // than it saves (a 600-particle bed ran 14x slower on 2 threads of a loaded 2-core machine).
    t.key("threads", ValueType::Integer, "DEM threads (0: OpenMP default); resume needs the same count")
        .default_value(std::int64_t{1}).min(0).max(256);
    t.key("end_time", ValueType::Real, "simulated time (with jet_after_settling: after the bed settled)").units("s").default_value(0.5).min(0.0, false).max(1e3);
    t.key("jet_after_settling", ValueType::Boolean,
          "open the jets only once the bed has settled (kinetic energy per particle below settle_energy); jet start and "
          "duration, end_time and average_start then count from that moment")
        .default_value(false);
    t.key("settle_energy", ValueType::Real,
          "the bed counts as settled when its kinetic energy per particle falls below this fraction of m g d (largest species)")
        .default_value(1e-3).min(0.0, false).max(10.0);
    t.key("settle_max_time", ValueType::Real, "a bed not settled by then stops the run (exit 3)").units("s")
        .default_value(1.0).min(0.0, false).max(1e3);

    TableSpec& sp = t.table_list("species", "particle species (each one lattice-filled from the bottom, mixed)");
    sp.key("name", ValueType::String, "species name").default_value(std::string("glass"));
    sp.key("d", ValueType::Real, "diameter").units("m").default_value(2.5e-3).min(1e-6).max(0.1);
    sp.key("rho", ValueType::Real, "density").units("kg/m^3").default_value(2526.0).min(1.0).max(3e4);
    sp.key("count", ValueType::Integer, "number of particles (0: from bed_height)").default_value(std::int64_t{0}).min(0).max(5000000);
    sp.key("bed_height", ValueType::Real, "settled bed height of this species at `packing` (if count = 0)")
        .units("m").default_value(0.0).min(0.0);

    TableSpec& c = t.table("contact", "soft-sphere contacts: the model composed from families (dpm/contact/) and its coefficients");
    c.key("k_n", ValueType::Real, "normal spring stiffness").units("N/m").default_value(1e4).min(1e-3).max(1e9);
    c.key("e_n", ValueType::Real, "particle-particle normal restitution").default_value(0.97).min(0.21).max(1.0);
    c.key("friction", ValueType::Real, "particle-particle Coulomb friction").default_value(0.1).min(0.0).max(2.0);
    c.key("e_w", ValueType::Real, "particle-wall normal restitution").default_value(0.97).min(0.21).max(1.0);
    c.key("friction_w", ValueType::Real, "particle-wall Coulomb friction").default_value(0.1).min(0.0).max(2.0);
    c.key("k_t_ratio", ValueType::Real, "k_t / k_n").default_value(2.0 / 7.0).min(0.0).max(1.0);
    c.key("eta_t_ratio", ValueType::Real, "eta_t / eta_n").default_value(0.5).min(0.0).max(1.0);
    c.key("dt_fraction", ValueType::Real, "DEM step / collision time (at most 0.1)").default_value(0.05).min(0.0, false).max(0.1);
    c.key("contact_end", ValueType::String, "contact end definition").default_value(std::string("overlap")).choices({"overlap", "force"});
    c.key("max_overlap", ValueType::Real, "overlap / diameter that stops the run").default_value(0.05).min(0.0, false).max(0.5);
    c.key("skin", ValueType::Real, "Verlet skin / largest diameter").default_value(0.2).min(0.01).max(2.0);
    add_contact_family_keys(c);

    TableSpec& g = t.table("gas", "volume-averaged gas phase");
    g.key("rho", ValueType::Real, "gas density").units("kg/m^3").default_value(1.2).min(0.0, false).max(1e4);
    g.key("mu", ValueType::Real, "gas viscosity").units("Pa s").default_value(1.8e-5).min(0.0, false).max(1.0);
    g.key("dt", ValueType::Real, "gas time step (the DEM sub-steps divide it)").units("s").default_value(1e-4).min(1e-8).max(1e-2);
    g.key("background_velocity", ValueType::Real, "superficial velocity through the distributor").units("m/s").default_value(0.0).min(0.0).max(100.0);
    g.key("wall", ValueType::String, "gas side walls").default_value(std::string("no_slip")).choices({"no_slip", "free_slip"});
    g.key("continuity_ddt", ValueType::Boolean, "keep the porosity time derivative in continuity").default_value(true);
    g.key("convection", ValueType::Boolean, "gas convection (first-order upwind)").default_value(true);
    g.key("pressure_tolerance", ValueType::Real, "relative residual of the pressure solve").default_value(1e-10).min(1e-15).max(1e-2);

    TableSpec& j = t.table_list("jets", "jets in the distributor: centre, width (x), depth (y), superficial velocity, start, duration");
    j.key("x", ValueType::Real, "jet centre along x").units("m").required();
    j.key("y", ValueType::Real, "jet centre along y (negative: the middle of the depth)").units("m").default_value(-1.0);
    j.key("width", ValueType::Real, "jet width along x").units("m").required().min(0.0, false);
    j.key("depth", ValueType::Real, "jet extent along y (0: the whole depth)").units("m").default_value(0.0).min(0.0);
    j.key("velocity", ValueType::Real, "superficial jet velocity").units("m/s").required().min(0.0).max(200.0);
    j.key("start", ValueType::Real, "start time").units("s").default_value(0.0).min(0.0);
    j.key("duration", ValueType::Real, "duration (default: to the end)").units("s").default_value(1e30).min(0.0, false);

    TableSpec& r = t.table("ramp", "stepwise background velocity for a packed-bed sweep (sweep.csv)");
    r.key("velocities", ValueType::RealList, "background velocity of each step (empty: no ramp)").units("m/s")
        .default_value(std::vector<double>{}).check(ramp_check);
    r.key("start", ValueType::Real, "time of the first step").units("s").default_value(0.0).min(0.0);
    r.key("hold", ValueType::Real, "duration of each step").units("s").default_value(0.1).min(0.0, false);
    r.key("average", ValueType::Real, "averaging window at the end of each step").units("s").default_value(0.05).min(0.0, false);

    TableSpec& o = t.table("output", "what to record");
    o.key("interval", ValueType::Real, "time between series samples (series.csv, bubbles.csv)").units("s").default_value(0.005).min(0.0, false);
    o.key("snapshot_interval", ValueType::Real, "time between particle and gas snapshots (0: none)").units("s").default_value(0.0).min(0.0);
    o.key("average_start", ValueType::Real, "start of the time averages").units("s").default_value(0.0).min(0.0);
    o.key("average_interval", ValueType::Real, "time between samples of the averages").units("s").default_value(1e-3).min(0.0, false);
    o.key("checkpoint_interval", ValueType::Real, "time between checkpoints (0: none)").units("s").default_value(0.05).min(0.0);
    o.key("bubble_threshold", ValueType::Real, "porosity above which a cell is bubble").default_value(0.8).min(0.3).max(0.999);
}

namespace {
grid::BoundaryKind wall_kind(const std::string& s) {
    return s == "free_slip" ? grid::BoundaryKind::FreeSlipWall : grid::BoundaryKind::NoSlipWall;
}
}  // namespace

DpmScene dpm_scene_from_case(const CaseTable& t) {
    DpmScene s;
    const auto box = t.reals("box");
    const auto cells = t.integers("cells");
    for (int a = 0; a < 3; ++a) s.box[a] = box[a], s.cells[a] = static_cast<int>(cells[a]);
    s.packing = t.real("packing");
    s.fill_spacing = t.real("fill_spacing");
    s.seed = static_cast<std::uint64_t>(t.integer("seed"));
    s.initial_state = t.string("initial_state");
    if (!s.initial_state.empty() && !std::filesystem::exists(s.initial_state))
        throw InputError(fmt::format("[{}] initial_state: file '{}' does not exist", t.path(), s.initial_state));
    s.drag = t.string("drag");
    s.coupling.porosity_floor = t.real("porosity_floor");
    s.threads = static_cast<int>(t.integer("threads"));
    s.end_time = t.real("end_time");
    s.jet_after_settling = t.boolean("jet_after_settling");
    s.settle_energy = t.real("settle_energy");
    s.settle_max_time = t.real("settle_max_time");

    if (t.table_list("species").empty())
        throw InputError(fmt::format("[{}] needs at least one [[{}.species]] table (d, rho, count or bed_height)",
                                     t.path(), t.path()));
    for (const CaseTable& e : t.table_list("species")) {
        DpmSpecies sp{e.string("name"), e.real("d"), e.real("rho"), static_cast<long>(e.integer("count")),
                      e.real("bed_height")};
        if (sp.count == 0) {
            if (!(sp.bed_height > 0.0))
                throw InputError(fmt::format("[{}] species '{}': give count or bed_height", e.path(), sp.name));
            const double vp = kPi * sp.diameter * sp.diameter * sp.diameter / 6.0;
            sp.count = std::lround(s.packing * s.box[0] * s.box[1] * sp.bed_height / vp);
        }
        s.species.push_back(sp);
    }

    const CaseTable& c = t.table("contact");
    s.k_n = c.real("k_n"), s.e_n = c.real("e_n"), s.friction = c.real("friction");
    s.e_w = c.real("e_w"), s.friction_w = c.real("friction_w");
    s.k_t_ratio = c.real("k_t_ratio"), s.eta_t_ratio = c.real("eta_t_ratio");
    s.dt_fraction = c.real("dt_fraction"), s.max_overlap = c.real("max_overlap"), s.skin_fraction = c.real("skin");
    s.contact_end = contact_end_from_string(c.string("contact_end"));
    s.contact_model = contact_model_names(c);
    s.rolling_friction = c.real("rolling_friction"), s.youngs_modulus = c.real("youngs_modulus");
    s.poisson_ratio = c.real("poisson_ratio"), s.impact_speed = c.real("impact_speed");

    const CaseTable& g = t.table("gas");
    s.gas.density = g.real("rho");
    s.gas.viscosity = g.real("mu");
    s.gas.dt = g.real("dt");
    s.gas.continuity_ddt = g.boolean("continuity_ddt");
    s.gas.convection = g.boolean("convection");
    s.gas.solver.tolerance = g.real("pressure_tolerance");
    s.background_velocity = g.real("background_velocity");
    s.gas_wall = wall_kind(g.string("wall"));

    for (const CaseTable& e : t.table_list("jets")) {
        grid::Jet jet;
        jet.centre_a = e.real("x");
        jet.centre_b = e.real("y") < 0.0 ? 0.5 * s.box[1] : e.real("y");
        jet.width = e.real("width");
        jet.depth = e.real("depth");
        jet.velocity = e.real("velocity");
        jet.start = e.real("start");
        jet.duration = e.real("duration");
        s.jets.push_back(jet);
    }

    const CaseTable& r = t.table("ramp");
    s.ramp_velocities = r.reals("velocities");
    s.ramp_start = r.real("start"), s.ramp_hold = r.real("hold"), s.ramp_average = r.real("average");
    if (!s.ramp_velocities.empty()) {
        if (s.ramp_average > s.ramp_hold)
            throw InputError(fmt::format("[{}.ramp] average = {} s exceeds hold = {} s", t.path(), s.ramp_average, s.ramp_hold));
        const double needed = s.ramp_start + s.ramp_velocities.size() * s.ramp_hold;
        if (s.end_time < needed - 0.5 * s.gas.dt)
            throw InputError(fmt::format("[{}] end_time = {} s ends before the ramp's last step (start + {} x hold = {} s)",
                                         t.path(), s.end_time, s.ramp_velocities.size(), needed));
    }

    const CaseTable& o = t.table("output");
    s.output_interval = o.real("interval");
    s.snapshot_interval = o.real("snapshot_interval");
    s.average_start = o.real("average_start");
    s.average_interval = o.real("average_interval");
    s.checkpoint_interval = o.real("checkpoint_interval");
    s.bubble_threshold = o.real("bubble_threshold");
    if (s.average_start >= s.end_time)
        throw InputError(fmt::format("[{}.output] average_start = {} s is not before end_time = {} s", t.path(),
                                     s.average_start, s.end_time));

    // Checks that need several keys, before any work: the grid must hold the particles' cubes,
    // the jets must lie on the distributor, the drag law must exist.
    double d_max = 0.0;
    for (const auto& sp : s.species) d_max = std::max(d_max, sp.diameter);
    for (int a = 0; a < 3; ++a) {
        const double h = s.box[a] / s.cells[a];
        if (h < std::cbrt(kPi / 6.0) * d_max)
            throw InputError(fmt::format("[{}] cells: the gas cell along axis {} ({:.4g} m) is smaller than the "
                                         "largest particle's equal-volume cube; use fewer cells", t.path(), a, h));
        if (s.box[a] < 2.0 * d_max)
            throw InputError(fmt::format("[{}] box: extent {} m along axis {} holds less than two diameters", t.path(), s.box[a], a));
    }
    for (const auto& jet : s.jets)
        if (jet.centre_a - 0.5 * jet.width < -1e-12 || jet.centre_a + 0.5 * jet.width > s.box[0] + 1e-12)
            throw InputError(fmt::format("[{}.jets] jet at x = {} m, width {} m leaves the distributor [0, {}] m",
                                         t.path(), jet.centre_a, jet.width, s.box[0]));
    make_drag_law(s.drag);
    return s;
}

namespace {
// Superficial velocity U at which one particle of diameter d in a bed at φ carries `weight`
// (N) by drag: 3πμ d U F_d(φ, ρ d U/μ) = weight (the drag grows monotonically with U).
double velocity_for_drag(const DragLaw& law, double phi, double d, double rho_g, double mu, double weight) {
    auto drag = [&](double U) { return 3.0 * kPi * mu * d * U * law.F_d(phi, rho_g * d * U / mu); };
    double lo = 0.0, hi = 1.0;
    while (drag(hi) < weight && hi < 1e4) hi *= 2.0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (drag(mid) < weight ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

PhiReRange estimate_phi_re_range(const DpmScene& s) {
    const DragLaw law = make_drag_law(s.drag);
    const double rho = s.gas.density, mu = s.gas.viscosity, g = std::fabs(s.gas.gravity[2]);
    PhiReRange r;
    double d = 0.0, rho_s = 0.0;
    for (const auto& sp : s.species)
        if (sp.diameter > d) d = sp.diameter, rho_s = sp.density;
    const double vp = kPi * d * d * d / 6.0;
    const double buoyant = vp * (rho_s - rho) * g;
    r.u_mf = velocity_for_drag(law, s.packing, d, rho, mu, (1.0 - s.packing) * buoyant);
    r.u_terminal = velocity_for_drag(law, 0.0, d, rho, mu, buoyant);
    double u_max = s.background_velocity, u_low = s.background_velocity > 0.0 ? s.background_velocity : 1e30;
    for (const auto& j : s.jets) u_max = std::max(u_max, j.velocity);
    for (double u : s.ramp_velocities) {
        u_max = std::max(u_max, u);
        if (u > 0.0) u_low = std::min(u_low, u);
    }
    if (u_low > 1e29) u_low = r.u_mf;
    const bool fluidised = u_max > r.u_mf;
    const double v_cell = s.box[0] * s.box[1] * s.box[2] / (static_cast<double>(s.cells[0]) * s.cells[1] * s.cells[2]);
    r.phi_max = std::min(0.64, s.packing + 0.03);
    r.phi_min = fluidised ? 0.5 * vp / v_cell : 0.5 * s.packing;
    r.re_max = rho * d * std::max(u_max, fluidised ? r.u_terminal : 0.0) / mu;
    r.re_min = fluidised ? 0.1 : rho * d * u_low / (10.0 * mu);
    return r;
}

}  // namespace mlf::dpm
