#include "dpm/benchmark.hpp"

#include <omp.h>
#include <spdlog/spdlog.h>

#include "closures/drag_law.hpp"
#include "core/timer.hpp"
#include "dpm/bed_builder.hpp"
#include "dpm/cfd_dem.hpp"

namespace mlf::dpm {

namespace {
std::vector<Species> glass() { return {Species{"glass", 2.5e-3, 2526.0, 0}}; }

ContactTable glass_table(const std::vector<Species>& s) {
    MaterialPairParams p{1e4, 0.9, 2.0 / 7.0, 0.5, 0.1};
    return ContactTable(s, {"glass"}, {{{"glass", "glass"}, p}, {{"glass", "wall"}, p}}, ContactEnd::Overlap);
}

nlohmann::json settling(long particles, long steps, int threads) {
    DemSettings s;
    s.box_hi = {0.08, 0.08, 0.2};
    s.dt_fraction = 0.05;
    s.threads = threads;
    auto species = glass();
    DemSystem sys(species, glass_table(species), s);
    LatticeFill fill;
    fill.lo = {0, 0, 0};
    fill.hi = s.box_hi;
    fill.count = particles;
    fill.seed = 1;
    fill_lattice(sys, fill);
    sys.initialise();
    sys.run(steps / 10);  // warm-up: first contacts, caches
    const long rebuilds0 = sys.counters().rebuilds;
    Timer t;
    sys.run(steps);
    const double sec = t.seconds();
    return {{"threads", threads},
            {"particles", particles},
            {"steps", steps},
            {"dt", sys.dt()},
            {"seconds", sec},
            {"rebuilds", sys.counters().rebuilds - rebuilds0},
            {"particle_steps_per_s", particles * steps / sec}};
}

nlohmann::json bubbling(long particles, long gas_steps, int threads) {
    DemSettings s;
    s.box_hi = {0.15, 0.015, 0.45};
    s.dt_fraction = 0.05;
    s.threads = threads;
    grid::StaggeredGrid g({15, 1, 45}, {0.01, 0.015, 0.01});
    grid::BoundaryConditions bc;
    bc.face(2, 0).kind = grid::BoundaryKind::Inlet;
    bc.face(2, 0).background_velocity = 1.3;
    bc.face(2, 1).kind = grid::BoundaryKind::PressureOutlet;
    auto species = glass();
    CfdDem sim(species, glass_table(species), s, g, bc, GasSettings{}, CouplingSettings{},
               make_drag_law("ergun_wen_yu_min"));
    LatticeFill fill;
    fill.lo = {0, 0, 0};
    fill.hi = {0.15, 0.015, 0.45};
    fill.count = particles;
    fill.seed = 1;
    fill_lattice(sim.dem(), fill);
    sim.initialise();
    for (long k = 0; k < gas_steps / 4; ++k) sim.step();
    Timer t;
    for (long k = 0; k < gas_steps; ++k) sim.step();
    const double sec = t.seconds();
    const long psteps = particles * gas_steps * sim.substeps();
    return {{"threads", threads},        {"particles", particles},     {"gas_steps", gas_steps},
            {"substeps", sim.substeps()}, {"seconds", sec},             {"particle_steps_per_s", psteps / sec},
            {"gas_steps_per_s", gas_steps / sec}};
}
}  // namespace

nlohmann::json run_dpm_benchmark(const DpmBenchmarkOptions& o) {
    nlohmann::json out{{"benchmark", "dpm"}};
    nlohmann::json settle = nlohmann::json::array(), bubble = nlohmann::json::array();
    for (int t = 1; t <= o.max_threads; ++t) {
        spdlog::info("bench dpm: settling bed, {} particles, {} thread(s)", o.settling_particles, t);
        settle.push_back(settling(o.settling_particles, o.settling_steps, t));
    }
    for (int t = 1; t <= o.max_threads; ++t) {
        spdlog::info("bench dpm: coupled bubbling bed, {} particles, {} thread(s)", o.bubbling_particles, t);
        bubble.push_back(bubbling(o.bubbling_particles, o.bubbling_gas_steps, t));
    }
    out["settling_bed"] = settle;
    out["bubbling_bed"] = bubble;
    if (o.max_threads >= 2) {
        out["settling_two_thread_efficiency"] =
            settle[1]["particle_steps_per_s"].get<double>() / (2.0 * settle[0]["particle_steps_per_s"].get<double>());
        out["bubbling_two_thread_efficiency"] =
            bubble[1]["particle_steps_per_s"].get<double>() / (2.0 * bubble[0]["particle_steps_per_s"].get<double>());
    }
    out["omp_max_threads"] = omp_get_max_threads();
    return out;
}

}  // namespace mlf::dpm
