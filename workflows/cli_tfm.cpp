// mlf tfm closures: the KTGF models the two-fluid model can use, by family.
// mlf bench tfm: speed of the two-fluid solver on the single-bubble scene (cell steps per second).
#include <filesystem>
#include <iostream>

#include <unistd.h>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "closures/ktgf/ktgf_set.hpp"
#include "core/case_file.hpp"
#include "core/manifest.hpp"
#include "tfm/tfm_scene.hpp"
#include "workflows/cli.hpp"

namespace mlf::cli {

namespace {
template <class Reg>
void list_family(const Reg& reg, bool json, nlohmann::json& out) {
    for (const auto& i : reg.infos()) {
        if (json)
            out[reg.family()].push_back({{"name", i.name},
                                         {"description", i.description},
                                         {"convention", i.convention},
                                         {"validity", i.validity},
                                         {"reference", i.reference}});
        else
            std::cout << fmt::format("{:<30} {:<18} {}\n{:<30} {:<18} {} | {}\n", reg.family(), i.name, i.description,
                                     "", "", i.validity, i.reference);
    }
}

void ktgf_list(bool json) {
    const auto& r = ktgf::ktgf_registries();
    nlohmann::json out = nlohmann::json::object();
    list_family(r.rdf, json, out);
    list_family(r.viscosity, json, out);
    list_family(r.conductivity, json, out);
    list_family(r.dissipation, json, out);
    list_family(r.friction, json, out);
    if (json) std::cout << out.dump(2) << "\n";
}
struct BenchOptions {
    std::string case_file = "cases/tfm_single_bubble.toml";
    int nx = 15, nz = 45;
    double time = 0.05;
    bool json = false;
};

void tfm_bench(const BenchOptions& o) {
    CaseSchema schema;
    tfm::add_tfm_schema(schema);
    const Case c = read_case(o.case_file, schema);
    tfm::TfmScene sc = tfm::tfm_scene_from_case(c.root.table("tfm"));
    const auto& g = sc.settings.grid;
    sc.settings.grid = grid::StaggeredGrid({o.nx, 1, o.nz}, {g.length(0) / o.nx, g.h(1), g.length(2) / o.nz});
    sc.end_time = o.time;
    sc.output_interval = o.time;
    sc.write_fields = false;
    const auto dir = std::filesystem::temp_directory_path() / fmt::format("mlf_bench_tfm_{}", ::getpid());
    Manifest m(dir);
    const tfm::TfmRunResult r = tfm::run_tfm_scene(sc, dir, m);
    std::filesystem::remove_all(dir);
    nlohmann::json out{{"scene", o.case_file}, {"nx", o.nx}, {"nz", o.nz}, {"cells", o.nx * o.nz},
                       {"simulated_s", o.time}, {"steps", r.steps}, {"rejected", r.rejected},
                       {"wall_s", r.wall_seconds}, {"cell_steps_per_s", r.cell_steps_per_s},
                       {"bubble_diameter_m", r.bubble_diameter}};
    if (o.json) std::cout << out.dump() << "\n";
    else
        std::cout << fmt::format("tfm {} on {}x{}: {} steps in {:.2f} s, {:.3g} cell steps/s\n", o.case_file, o.nx, o.nz,
                                 r.steps, r.wall_seconds, r.cell_steps_per_s);
}
}  // namespace

void add_tfm_commands(CLI::App& app) {
    CLI::App* tfm = app.add_subcommand("tfm", "two-fluid model with kinetic theory of granular flow");
    tfm->require_subcommand(1);
    CLI::App* closures = tfm->add_subcommand("closures", "list the KTGF closure models by family");
    auto json = std::make_shared<bool>(false);
    closures->add_flag("--json", *json, "print one JSON object");
    closures->callback([json] { ktgf_list(*json); });

    CLI::App* bench_root = app.get_subcommand("bench");
    CLI::App* bench = bench_root->add_subcommand("tfm", "two-fluid model speed on the single-bubble scene");
    auto o = std::make_shared<BenchOptions>();
    bench->add_option("--case", o->case_file, "scene case file")->capture_default_str();
    bench->add_option("--nx", o->nx, "cells along x")->capture_default_str()->check(CLI::Range(2, 4000));
    bench->add_option("--nz", o->nz, "cells along z")->capture_default_str()->check(CLI::Range(3, 4000));
    bench->add_option("--time", o->time, "simulated time [s]")->capture_default_str()->check(CLI::PositiveNumber);
    bench->add_flag("--json", o->json, "print one JSON object");
    bench->callback([o] { tfm_bench(*o); });
}

}  // namespace mlf::cli
