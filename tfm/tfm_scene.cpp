#include "tfm/tfm_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "closures/ktgf/closure_file.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/xdmf.hpp"
#include "tfm/bubble.hpp"

namespace mlf::tfm {

void add_tfm_schema(CaseSchema& schema) {
    TableSpec& t = schema.table("tfm", "two-fluid model with KTGF: a pseudo-2D (x-z) bed");
    t.key("width", ValueType::Real, "bed width (x)").units("m").default_value(0.15).min(0.0, false);
    t.key("height", ValueType::Real, "domain height (z)").units("m").default_value(0.45).min(0.0, false);
    t.key("depth", ValueType::Real, "bed depth (y), one cell").units("m").default_value(0.015).min(0.0, false);
    t.key("nx", ValueType::Integer, "cells along x").default_value(std::int64_t{15}).min(2).max(4000);
    t.key("nz", ValueType::Integer, "cells along z").default_value(std::int64_t{45}).min(3).max(4000);
    t.key("rho_g", ValueType::Real, "gas density").units("kg/m^3").default_value(1.2).min(0.0, false);
    t.key("mu_g", ValueType::Real, "gas viscosity").units("Pa s").default_value(1.8e-5).min(0.0, false);
    t.key("rho_s", ValueType::Real, "particle density").units("kg/m^3").default_value(2526.0).min(0.0, false);
    t.key("d", ValueType::Real, "particle diameter").units("m").default_value(2.5e-3).min(0.0, false);
    t.key("drag", ValueType::String, "drag law (mlf drag list)").default_value(std::string("koch_hill"));
    t.key("bed_height", ValueType::Real, "initial bed height").units("m").default_value(0.15).min(0.0, false);
    t.key("eps_bed", ValueType::Real, "initial solids fraction of the bed").default_value(0.58).min(0.0, false).max(0.64);
    t.key("background_velocity", ValueType::Real, "superficial gas velocity through the distributor").units("m/s").default_value(0.0).min(0.0);
    t.key("gas_wall", ValueType::String, "side walls for the gas").default_value(std::string("no_slip")).choices({"no_slip", "free_slip"});
    t.key("solids_wall", ValueType::String, "side walls for the solids").default_value(std::string("johnson_jackson")).choices({"no_slip", "free_slip", "johnson_jackson"});
    t.key("specularity", ValueType::Real, "Johnson-Jackson specularity coefficient").default_value(0.5).min(0.0).max(1.0);
    t.key("wall_restitution", ValueType::Real, "Johnson-Jackson wall restitution").default_value(0.9).min(0.0).max(1.0);
    t.key("theta", ValueType::String, "granular temperature model").default_value(std::string("pde")).choices({"pde", "algebraic"});
    t.key("closures", ValueType::String, "KTGF closure file from the fitting module (replaces [tfm.ktgf])");
    t.key("convection", ValueType::String, "convection scheme").default_value(std::string("van_leer")).choices({"upwind", "van_leer", "superbee", "minmod"});
    t.key("cfl", ValueType::Real, "Courant number limit").default_value(0.3).min(0.0, false).max(1.0);
    t.key("dt_max", ValueType::Real, "largest time step").units("s").default_value(5e-4).min(0.0, false);
    t.key("theta_change", ValueType::Real, "relative change of the granular energy per step that limits the next step (0: no such limit, Courant number and dt_max only)").default_value(0.1).min(0.0);
    t.key("implicit_drag", ValueType::Boolean, "coupled implicit drag (false: explicit)").default_value(true);
    t.key("end_time", ValueType::Real, "simulated time").units("s").default_value(0.2).min(0.0, false);
    t.key("output_interval", ValueType::Real, "time between samples and field steps").units("s").default_value(0.01).min(0.0, false);
    t.key("fields", ValueType::Boolean, "write fields.h5/.xmf").default_value(true);
    t.key("average_start", ValueType::Real, "start of the time averages of averages.h5 (eps_s, Theta)").units("s").default_value(0.0).min(0.0);
    TableSpec& k = t.table("ktgf", "KTGF closure set (mlf tfm closures)");
    k.key("rdf", ValueType::String, "radial distribution function").default_value(std::string("carnahan_starling"));
    k.key("viscosity", ValueType::String, "shear viscosity").default_value(std::string("gidaspow"));
    k.key("conductivity", ValueType::String, "granular conductivity").default_value(std::string("gidaspow"));
    k.key("dissipation", ValueType::String, "collisional dissipation").default_value(std::string("lun"));
    k.key("friction", ValueType::String, "frictional stress").default_value(std::string("schaeffer"));
    k.key("e", ValueType::Real, "restitution coefficient").default_value(0.9).min(0.0, false).max(1.0);
    k.key("slip_production", ValueType::Boolean, "Koch-Sangani slip production").default_value(false);
    TableSpec& j = t.table_list("jets", "jets in the distributor (x centre, width, superficial velocity, start, duration)");
    j.key("x", ValueType::Real, "jet centre").units("m").required();
    j.key("width", ValueType::Real, "jet width").units("m").required().min(0.0, false);
    j.key("velocity", ValueType::Real, "superficial jet velocity").units("m/s").required().min(0.0);
    j.key("start", ValueType::Real, "start time").units("s").default_value(0.0).min(0.0);
    j.key("duration", ValueType::Real, "duration (default: to the end)").units("s").default_value(1e30).min(0.0, false);
}

namespace {
ktgf::KtgfSet ktgf_from_case(const CaseTable& t, std::optional<ktgf::KtgfFitRange>& fit) {
    if (t.has("closures")) {
        const ktgf::KtgfClosureFile file = ktgf::read_ktgf_closure_file(t.string("closures"));
        fit = file.fitted_for;
        return ktgf::make_ktgf_set(file);
    }
    const CaseTable& k = t.table("ktgf");
    ktgf::KtgfModelNames n{k.string("rdf"), k.string("viscosity"), k.string("conductivity"), k.string("dissipation"),
                           k.string("friction")};
    ktgf::KtgfCoefficients c;
    c.e = k.real("e");
    ktgf::KtgfSet set = ktgf::make_ktgf_set(n, c);
    set.use_slip_production = k.boolean("slip_production");
    return set;
}
}  // namespace

TfmScene tfm_scene_from_case(const CaseTable& t) {
    TfmScene sc;
    TfmSettings& s = sc.settings;
    const int nx = static_cast<int>(t.integer("nx")), nz = static_cast<int>(t.integer("nz"));
    s.grid = grid::StaggeredGrid({nx, 1, nz}, {t.real("width") / nx, t.real("depth"), t.real("height") / nz});
    const auto gas_wall = t.string("gas_wall") == "free_slip" ? grid::BoundaryKind::FreeSlipWall : grid::BoundaryKind::NoSlipWall;
    for (int side = 0; side < 2; ++side) s.bc.face(0, side).kind = gas_wall;
    auto& inlet = s.bc.face(2, 0);
    inlet.kind = grid::BoundaryKind::Inlet;
    inlet.background_velocity = t.real("background_velocity");
    if (t.table_lists().count("jets"))
        for (const CaseTable& j : t.table_list("jets"))
            inlet.jets.push_back(grid::Jet{j.real("x"), 0.0, j.real("width"), 0.0, j.real("velocity"), j.real("start"),
                                           j.real("duration")});
    s.bc.face(2, 1).kind = grid::BoundaryKind::PressureOutlet;
    s.phases = PhaseProperties{t.real("rho_g"), t.real("mu_g"), t.real("rho_s"), t.real("d"), 9.81};
    s.drag = t.string("drag");
    s.ktgf = ktgf_from_case(t, sc.closure_fit);
    if (t.has("closures")) sc.closure_source = t.string("closures");
    s.theta_model = theta_model_from_string(t.string("theta"));
    s.solids_wall = solids_wall_from_string(t.string("solids_wall"));
    s.jj_wall = ktgf::JohnsonJacksonWall{t.real("specularity"), t.real("wall_restitution"), 0.63};
    s.numerics.convection = grid::limiter_from_string(t.string("convection"));
    s.numerics.cfl = t.real("cfl");
    s.numerics.dt_max = t.real("dt_max");
    s.numerics.dt_initial = std::min(s.numerics.dt_initial, s.numerics.dt_max);
    s.numerics.implicit_drag = t.boolean("implicit_drag");
    s.numerics.max_theta_change = t.real("theta_change");
    sc.bed_height = t.real("bed_height");
    sc.eps_bed = t.real("eps_bed");
    sc.end_time = t.real("end_time");
    sc.output_interval = t.real("output_interval");
    sc.write_fields = t.boolean("fields");
    sc.average_start = t.real("average_start");
    if (sc.average_start >= sc.end_time)
        throw InputError(fmt::format("[{}] average_start = {} s is not before end_time = {} s", t.path(), sc.average_start,
                                     sc.end_time));
    validate(s);
    make_drag_law(s.drag);  // unknown names fail here, before any work
    return sc;
}

namespace {
RectilinearGrid xdmf_grid(const grid::StaggeredGrid& g) {
    RectilinearGrid r;
    for (int i = 0; i <= g.n(0); ++i) r.x_nodes.push_back(g.face_position(0, i));
    r.y_nodes = {0.0, g.length(1)};
    for (int k = 0; k <= g.n(2); ++k) r.z_nodes.push_back(g.face_position(2, k));
    return r;
}

void write_fields(FieldSeriesWriter& w, const TfmSolver& solver) {
    const auto& g = solver.settings().grid;
    const auto& st = solver.state();
    std::vector<double> ug(3 * g.cell_count()), us(3 * g.cell_count());
    for (int k = 0; k < g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) {
            const std::size_t c = g.cell(i, 0, k);
            for (int a : {0, 2}) {
                ug[3 * c + a] = grid::cell_average(g, st.u_g, a, i, 0, k);
                us[3 * c + a] = grid::cell_average(g, st.u_s, a, i, 0, k);
            }
        }
    w.write_step(st.time, CellFields{{"eps_s", {st.eps_s.data, 1, "1"}},
                                     {"theta", {st.theta.data, 1, "m^2/s^2"}},
                                     {"p", {st.p.data, 1, "Pa"}},
                                     {"u_g", {ug, 3, "m/s"}},
                                     {"u_s", {us, 3, "m/s"}}});
}
}  // namespace

namespace {
// Warnings about closures fitted for something else than what the TFM meets: other particles
// (at the start), solids fractions outside the fitted range (once, when first seen, and a summary
// with the extremes at the end).
class ClosureRangeCheck {
public:
    ClosureRangeCheck(const TfmScene& sc, Manifest& m) : sc_(sc), m_(m) {
        if (!sc.closure_fit) return;
        const auto& f = *sc.closure_fit;
        const auto& ph = sc.settings.phases;
        auto differs = [](double a, double b) { return std::abs(a - b) > 1e-6 * std::abs(b); };
        if (differs(ph.d, f.diameter) || differs(ph.rho_s, f.density))
            m_.add_warning(fmt::format("tfm: the closure file {} was fitted for particles of d = {:.4g} m, rho = {:.5g} kg/m^3 "
                             "(e = {:.4g}, friction = {:.4g}); the scene's particles are d = {:.4g} m, "
                             "rho = {:.5g} kg/m^3",
                             sc.closure_source, f.diameter, f.density, f.e, f.friction, ph.d, ph.rho_s));
    }
    void sample(const grid::CellField& eps_s) {
        if (!sc_.closure_fit) return;
        const auto& f = *sc_.closure_fit;
        for (std::size_t c = 0; c < eps_s.data.size(); ++c) {
            const double e = eps_s[c];
            if (e < 1e-3) continue;  // cells without solids: no closure is used there
            ++cells_;
            if (e <= f.phi_max && e >= f.phi_min) continue;
            ++outside_;
            hi_ = std::max(hi_, e), lo_ = std::min(lo_, e);
            if (!told_) {
                told_ = true;
                spdlog::warn("tfm: solids fraction {:.3g} lies outside the range {:.3g}-{:.3g} the closures of {} were "
                             "fitted over (reported once; the summary is in the manifest)",
                             e, f.phi_min, f.phi_max, sc_.closure_source);
            }
        }
    }
    void finish() {
        if (!sc_.closure_fit || outside_ == 0) return;
        const auto& f = *sc_.closure_fit;
        std::string seen;
        if (hi_ > f.phi_max) seen += fmt::format("up to {:.3g}", hi_);
        if (lo_ < f.phi_min) seen += fmt::format("{}down to {:.3g}", seen.empty() ? "" : " and ", lo_);
        m_.add_warning(fmt::format("tfm: the closures of {} were fitted over solids fractions {:.3g}-{:.3g}; the TFM's "
                                   "solids fraction went {} ({:.1f}% of the cell samples holding solids lie outside)",
                                   sc_.closure_source, f.phi_min, f.phi_max, seen,
                                   100.0 * static_cast<double>(outside_) / static_cast<double>(cells_)));
    }

private:
    const TfmScene& sc_;
    Manifest& m_;
    bool told_ = false;
    long cells_ = 0, outside_ = 0;
    double hi_ = 0.0, lo_ = 1.0;
};
}  // namespace

TfmRunResult run_tfm_scene(const TfmScene& sc, const std::filesystem::path& out, Manifest& m) {
    std::filesystem::create_directories(out);
    TfmSolver solver(sc.settings);
    solver.set_state(initial_bed(sc.settings, sc.bed_height, sc.eps_bed, sc.settings.bc.face(2, 0).background_velocity > 0));
    std::unique_ptr<FieldSeriesWriter> fields;
    if (sc.write_fields) fields = std::make_unique<FieldSeriesWriter>(out, xdmf_grid(sc.settings.grid));
    std::string series = "time_s,dt_s,steps,rejected,bubbles,d_b_m,x_b_m,z_b_m,z_top_m,width_m,height_m,dp_Pa,solids_mass_kg\n";
    TfmRunResult r;
    const auto& g = sc.settings.grid;
    double prev_z = 0, prev_t = 0;
    std::vector<double> eps_sum(g.cell_count(), 0.0), theta_sum(g.cell_count(), 0.0);
    long average_samples = 0;
    ClosureRangeCheck range_check(sc, m);
    auto record = [&] {
        range_check.sample(solver.state().eps_s);
        const auto b = find_bubbles(g, solver.state().eps_s);
        const Bubble big = b.empty() ? Bubble{} : b.front();
        const double dp = solver.pressure_drop();
        series += fmt::format("{:.6g},{:.4g},{},{},{},{:.5g},{:.5g},{:.5g},{:.5g},{:.5g},{:.5g},{:.6g},{:.8g}\n", solver.state().time,
                              solver.stats().last_dt, solver.stats().steps, solver.stats().rejected, b.size(), big.diameter,
                              big.x, big.z, big.z_top, big.width, big.height, dp, solver.solids_mass());
        if (big.cells > 0 && prev_z > 0 && solver.state().time > prev_t) r.rise_velocity = (big.z - prev_z) / (solver.state().time - prev_t);
        prev_z = big.cells > 0 ? big.z : 0;
        prev_t = solver.state().time;
        r.bubble_diameter = big.diameter;
        r.bubble_z = big.z;
        if (fields) write_fields(*fields, solver);
        if (solver.state().time >= sc.average_start - 1e-12) {
            for (std::size_t c = 0; c < g.cell_count(); ++c)
                eps_sum[c] += solver.state().eps_s[c], theta_sum[c] += solver.state().theta[c];
            ++average_samples;
        }
    };
    record();
    const auto t0 = std::chrono::steady_clock::now();
    const int samples = static_cast<int>(std::ceil(sc.end_time / sc.output_interval - 1e-9));
    for (int j = 1; j <= samples; ++j) {
        solver.advance_to(std::min(sc.end_time, j * sc.output_interval));
        record();
    }
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    range_check.finish();
    r.steps = solver.stats().steps;
    r.rejected = solver.stats().rejected;
    r.cell_steps_per_s = r.steps * static_cast<double>(g.cell_count()) / std::max(r.wall_seconds, 1e-9);
    write_file_atomic(out / "series.csv", series);
    m.add_file(std::filesystem::relative(out / "series.csv", m.run_dir()).string(), "tfm time series (bubble, pressure drop, mass)");
    if (fields) m.add_file(std::filesystem::relative(fields->xmf_path(), m.run_dir()).string(), "tfm fields (XDMF)");
    if (average_samples > 0) {
        for (std::size_t c = 0; c < g.cell_count(); ++c) eps_sum[c] /= average_samples, theta_sum[c] /= average_samples;
        std::filesystem::remove(out / "averages.h5");
        FieldSeriesWriter w(out, xdmf_grid(g), "averages");
        w.write_step(sc.end_time, CellFields{{"eps_s_mean", {eps_sum, 1, "1"}}, {"theta_mean", {theta_sum, 1, "m^2/s^2"}}});
        m.add_file(std::filesystem::relative(w.xmf_path(), m.run_dir()).string(),
                   "tfm time-averaged fields (eps_s_mean, theta_mean) (XDMF)");
    }
    const nlohmann::json theta = {
        {"definition", "granular temperature Theta = (1/3)<c.c> of the solids phase per cell (translational, per "
                       "degree of freedom) = the DPM's ensemble theta_e"},
        {"units", "m^2/s^2"},
        {"snapshots", {{"file", "fields.h5"}, {"dataset", "theta"}, {"interval_s", sc.output_interval}}},
        {"time_average", {{"file", "averages.h5"}, {"dataset", "theta_mean"}, {"window_s", {sc.average_start, sc.end_time}},
                          {"sample_interval_s", sc.output_interval}, {"samples", average_samples}}}};
    nlohmann::json limited_by = nlohmann::json::object();
    for (std::size_t l = 0; l < kDtLimitCount; ++l)
        if (solver.stats().limited_by[l] > 0) limited_by[to_string(static_cast<DtLimit>(l))] = solver.stats().limited_by[l];
    m.set_derived("tfm", {{"steps", r.steps}, {"rejected", r.rejected}, {"wall_s", r.wall_seconds},
                          {"dt_min_s", solver.stats().min_dt}, {"dt_mean_s", r.steps > 0 ? sc.end_time / r.steps : 0.0},
                          {"dt_limited_by", limited_by},
                          {"cell_steps_per_s", r.cell_steps_per_s}, {"bubble_diameter_m", r.bubble_diameter},
                          {"bubble_z_m", r.bubble_z}, {"rise_velocity_m_s", r.rise_velocity},
                          {"cells", g.cell_count()}, {"dx_m", g.h(0)}, {"dz_m", g.h(2)}, {"theta", theta}});
    m.add_wall_time("tfm", r.wall_seconds);
    return r;
}

}  // namespace mlf::tfm
