#include "tfm/tfm_scene.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "closures/ktgf/closure_file.hpp"
#include "core/atomic_file.hpp"
#include "core/case_binding.hpp"
#include "core/errors.hpp"
#include "core/xdmf.hpp"
#include "core/grid/bubbles.hpp"
#include "tfm/dpm_initial_state.hpp"

namespace mlf::tfm {

namespace {
// The [tfm] table: every key bound to the member it fills (core/case_binding.hpp). Where the
// case's default differs from the solver's (TfmSettings), the key states it.
const TableBinding<TfmScene>& tfm_binding() {
    static const TableBinding<TfmScene> binding = [] {
        TableBinding<TfmScene> t("tfm", "two-fluid model with KTGF: a pseudo-2D (x-z) bed");
        auto phases = [](double PhaseProperties::*m) { return [m](TfmScene& s) -> double& { return s.settings.phases.*m; }; };
        auto numerics = [](auto Numerics::*m) { return [m](TfmScene& s) -> auto& { return s.settings.numerics.*m; }; };
        t.key("width", &TfmScene::width, "bed width (x)").units("m").min(0.0, false);
        t.key("height", &TfmScene::height, "domain height (z)").units("m").min(0.0, false);
        t.key("depth", &TfmScene::depth, "bed depth (y), one cell").units("m").min(0.0, false);
        t.key("nx", &TfmScene::nx, "cells along x").min(2).max(4000);
        t.key("nz", &TfmScene::nz, "cells along z").min(3).max(4000);
        t.key("gas_density", phases(&PhaseProperties::rho_g), "gas density").units("kg/m^3").min(0.0, false);
        t.key("gas_viscosity", phases(&PhaseProperties::mu_g), "gas viscosity").units("Pa s").min(0.0, false);
        t.key("density", phases(&PhaseProperties::rho_s), "particle density").units("kg/m^3").default_value(2526.0).min(0.0, false);
        t.key("diameter", phases(&PhaseProperties::d), "particle diameter").units("m").default_value(2.5e-3).min(0.0, false);
        t.key("drag", [](TfmScene& s) -> std::string& { return s.settings.drag; }, "drag law (mlf drag list)")
            .default_value(std::string("koch_hill"));
        t.key("bed_height", &TfmScene::bed_height, "initial bed height").units("m").min(0.0, false);
        t.key("packing", &TfmScene::eps_bed, "initial solids fraction of the bed").min(0.0, false).max(0.64);
        t.key("background_velocity", &TfmScene::background_velocity, "superficial gas velocity through the distributor")
            .units("m/s").min(0.0);
        t.choice("gas_wall", &TfmScene::gas_wall, grid::wall_kind_names(), "side walls for the gas");
        t.choice("solids_wall", [](TfmScene& s) -> SolidsWall& { return s.settings.solids_wall; }, solids_wall_names(),
                 "side walls for the solids")
            .default_value(std::string("johnson_jackson"));
        t.key("specularity", [](TfmScene& s) -> double& { return s.settings.jj_wall.specularity; },
              "Johnson-Jackson specularity coefficient").min(0.0).max(1.0);
        t.key("wall_restitution", [](TfmScene& s) -> double& { return s.settings.jj_wall.e_w; },
              "Johnson-Jackson wall restitution").min(0.0).max(1.0);
        t.choice("theta", [](TfmScene& s) -> ThetaModel& { return s.settings.theta_model; }, theta_model_names(),
                 "granular temperature model");
        t.key("closures", &TfmScene::closures, "KTGF closure file from the fitting module (replaces [tfm.ktgf])").optional();
        t.choice("convection", numerics(&Numerics::convection), grid::limiter_names(), "convection scheme");
        t.key("cfl", numerics(&Numerics::cfl), "Courant number limit").min(0.0, false).max(1.0);
        t.key("dt_max", numerics(&Numerics::dt_max), "largest time step").units("s").default_value(5e-4).min(0.0, false);
        t.key("theta_change", numerics(&Numerics::max_theta_change),
              "relative change of the granular energy per step that limits the next step (0: no such limit, Courant "
              "number and dt_max only)")
            .min(0.0);
        t.key("implicit_drag", numerics(&Numerics::implicit_drag), "coupled implicit drag (false: explicit)");
        t.key("initial_state", &TfmScene::initial_state,
              "start from a DPM bed at the moment its jet opens: the DPM's jet_state.h5 (\"@dpm\" in a pipeline); TFM time 0 "
              "is that moment (default: a uniform bed of bed_height and eps_bed)");
        t.key("end_time", &TfmScene::end_time, "simulated time").units("s").min(0.0, false);
        t.key("output_interval", &TfmScene::output_interval, "time between samples and field steps").units("s").min(0.0, false);
        t.key("fields", &TfmScene::write_fields, "write fields.h5/.xmf");
        t.renamed("rho_g", "gas_density").renamed("mu_g", "gas_viscosity").renamed("rho_s", "density");
        t.renamed("d", "diameter").renamed("eps_bed", "packing");
        auto& k = t.table("ktgf", "KTGF closure set (mlf tfm closures)");
        auto& n = k.within(&TfmScene::ktgf_names);
        n.key("rdf", &ktgf::KtgfModelNames::rdf, "radial distribution function");
        n.key("viscosity", &ktgf::KtgfModelNames::viscosity, "shear viscosity");
        n.key("conductivity", &ktgf::KtgfModelNames::conductivity, "granular conductivity");
        n.key("dissipation", &ktgf::KtgfModelNames::dissipation, "collisional dissipation");
        n.key("frictional_stress", &ktgf::KtgfModelNames::friction, "frictional stress model");
        k.renamed("friction", "frictional_stress");
        k.key("e", &TfmScene::restitution, "restitution coefficient").min(0.0, false).max(1.0);
        k.key("slip_production", &TfmScene::slip_production, "Koch-Sangani slip production");
        auto& j = t.table_list("jets", &TfmScene::jets, "jets in the distributor (x centre, width, superficial velocity, start, duration)");
        j.key("x", &grid::Jet::centre_a, "jet centre").units("m").required();
        j.key("width", &grid::Jet::width, "jet width").units("m").required().min(0.0, false);
        j.key("velocity", &grid::Jet::velocity, "superficial jet velocity").units("m/s").required().min(0.0);
        j.key("start", &grid::Jet::start, "start time").units("s").min(0.0);
        j.key("duration", &grid::Jet::duration, "duration (default: to the end)").units("s").default_value(1e30).min(0.0, false);
        return t;
    }();
    return binding;
}

ktgf::KtgfSet ktgf_set(const TfmScene& sc) {
    if (!sc.closures.empty()) return ktgf::make_ktgf_set(ktgf::read_ktgf_closure_file(sc.closures));
    ktgf::KtgfCoefficients c;
    c.e = sc.restitution;
    ktgf::KtgfSet set = ktgf::make_ktgf_set(sc.ktgf_names, c);
    set.use_slip_production = sc.slip_production;
    return set;
}
}  // namespace

void add_tfm_schema(CaseSchema& schema) { schema.add(tfm_binding().spec()); }

TfmScene tfm_scene_from_case(const CaseTable& t) {
    TfmScene sc = tfm_binding().read(t);
    TfmSettings& s = sc.settings;
    s.grid = grid::StaggeredGrid({sc.nx, 1, sc.nz}, {sc.width / sc.nx, sc.depth, sc.height / sc.nz});
    for (int side = 0; side < 2; ++side) s.bc.face(0, side).kind = sc.gas_wall;
    auto& inlet = s.bc.face(2, 0);
    inlet.kind = grid::BoundaryKind::Inlet;
    inlet.background_velocity = sc.background_velocity;
    inlet.jets = sc.jets;
    s.bc.face(2, 1).kind = grid::BoundaryKind::PressureOutlet;
    s.ktgf = ktgf_set(sc);
    s.numerics.dt_initial = std::min(s.numerics.dt_initial, s.numerics.dt_max);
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

TfmRunResult run_tfm_scene(const TfmScene& sc, const std::filesystem::path& out, Manifest& m) {
    std::filesystem::create_directories(out);
    TfmSolver solver(sc.settings);
    nlohmann::json start = {{"kind", "uniform bed"}, {"bed_height_m", sc.bed_height}, {"eps_s", sc.eps_bed}};
    if (sc.initial_state.empty()) {
        solver.set_state(initial_bed(sc.settings, sc.bed_height, sc.eps_bed, sc.settings.bc.face(2, 0).background_velocity > 0));
    } else {
        DpmStart from = state_from_dpm(sc.settings, sc.initial_state);
        start = {{"kind", "DPM bed at its jet opening"}, {"file", sc.initial_state}, {"dpm_time_s", from.dpm_time},
                 {"theta_floor_m2_s2", kDpmThetaFloor}};
        solver.set_state(std::move(from.state));
    }
    std::unique_ptr<FieldSeriesWriter> fields;
    if (sc.write_fields) fields = std::make_unique<FieldSeriesWriter>(out, xdmf_grid(sc.settings.grid));
    std::string series =
        "time_s,dt_s,steps,rejected,bubbles,d_b_m,x_b_m,z_b_m,z_top_m,width_m,height_m,dp_Pa,solids_mass_kg,"
        "channel_height_m,bed_height_m\n";
    TfmRunResult r;
    const auto& g = sc.settings.grid;
    double prev_z = 0, prev_t = 0;
    auto record = [&] {
        const auto& eps_s = solver.state().eps_s;
        grid::CellField porosity(g, 1.0);
        double solids = 0.0, moment = 0.0;
        for (int k = 0; k < g.n(2); ++k)
            for (int i = 0; i < g.n(0); ++i) {
                const std::size_t c = g.cell(i, 0, k);
                porosity[c] = 1.0 - eps_s[c];
                solids += eps_s[c], moment += eps_s[c] * (g.cell_centre(2, k) - g.origin(2));
            }
        const auto regions = grid::find_bubbles(g, porosity);
        const auto b = grid::bed_bubbles(regions);
        const grid::Bubble big = b.empty() ? grid::Bubble{} : b.front();
        const double dp = solver.pressure_drop();
        // Bed height as the DPM defines it (dpm::CfdDem::bed_height): twice the solids' mean height.
        const double bed_height = solids > 0 ? 2.0 * moment / solids : 0.0;
        series += fmt::format("{:.6g},{:.4g},{},{},{},{:.5g},{:.5g},{:.5g},{:.5g},{:.5g},{:.5g},{:.6g},{:.8g},{:.5g},{:.5g}\n",
                              solver.state().time, solver.stats().last_dt, solver.stats().steps, solver.stats().rejected,
                              b.size(), big.diameter, big.x, big.z, big.z_top, big.width, big.height, dp,
                              solver.solids_mass(), grid::tallest_channel(regions), bed_height);
        if (big.cells > 0 && prev_z > 0 && solver.state().time > prev_t) r.rise_velocity = (big.z - prev_z) / (solver.state().time - prev_t);
        prev_z = big.cells > 0 ? big.z : 0;
        prev_t = solver.state().time;
        r.bubble_diameter = big.diameter;
        r.bubble_z = big.z;
        if (fields) write_fields(*fields, solver);
    };
    record();
    const auto t0 = std::chrono::steady_clock::now();
    const int samples = static_cast<int>(std::ceil(sc.end_time / sc.output_interval - 1e-9));
    for (int j = 1; j <= samples; ++j) {
        solver.advance_to(std::min(sc.end_time, j * sc.output_interval));
        record();
    }
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.steps = solver.stats().steps;
    r.rejected = solver.stats().rejected;
    r.cell_steps_per_s = r.steps * static_cast<double>(g.cell_count()) / std::max(r.wall_seconds, 1e-9);
    write_file_atomic(out / "series.csv", series);
    m.add_file(std::filesystem::relative(out / "series.csv", m.run_dir()).string(), "tfm time series (bubble, pressure drop, mass)");
    if (fields) m.add_file(std::filesystem::relative(fields->xmf_path(), m.run_dir()).string(), "tfm fields (XDMF)");
    nlohmann::json limited_by = nlohmann::json::object();
    for (std::size_t l = 0; l < kDtLimitCount; ++l)
        if (solver.stats().limited_by[l] > 0) limited_by[to_string(static_cast<DtLimit>(l))] = solver.stats().limited_by[l];
    m.set_derived("tfm", {{"steps", r.steps}, {"rejected", r.rejected}, {"wall_s", r.wall_seconds},
                          {"dt_min_s", solver.stats().min_dt}, {"dt_mean_s", r.steps > 0 ? sc.end_time / r.steps : 0.0},
                          {"dt_limited_by", limited_by},
                          {"cell_steps_per_s", r.cell_steps_per_s}, {"bubble_diameter_m", r.bubble_diameter},
                          {"bubble_z_m", r.bubble_z}, {"rise_velocity_m_s", r.rise_velocity},
                          {"cells", g.cell_count()}, {"dx_m", g.h(0)}, {"dz_m", g.h(2)}, {"initial_state", start}});
    m.add_wall_time("tfm", r.wall_seconds);
    return r;
}

}  // namespace mlf::tfm
