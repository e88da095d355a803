// mlf drag list | eval | compare
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "closures/drag_law.hpp"
#include "core/errors.hpp"
#include "core/manifest.hpp"
#include "core/strings.hpp"
#include "workflows/cli.hpp"
#include "workflows/drag_compare.hpp"

namespace mlf::cli {

namespace {

void drag_list(bool json) {
    const auto infos = drag_registry().infos();
    if (json) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& i : infos) {
            const auto& r = drag_registry().create(i.name).range();
            out.push_back({{"name", i.name},
                           {"description", i.description},
                           {"convention", i.convention},
                           {"validity", {{"phi", {r.phi_min, r.phi_max}}, {"re", {r.re_min, r.re_max}}}},
                           {"reference", i.reference}});
        }
        std::cout << out.dump(2) << "\n";
        return;
    }
    std::cout << fmt::format("{:<18} {:<70}\n{:<18} {}\n", "name", "description", "", "native convention | validity | reference");
    for (const auto& i : infos)
        std::cout << fmt::format("{:<18} {}\n{:<18} {} | {} | {}\n", i.name, i.description, "", i.convention,
                                 i.validity, i.reference);
    std::cout << fmt::format("{:<18} {}\n", "fitted:LAW.toml", "a law fitted by `mlf fit drag`");
}

struct EvalOptions {
    std::string law;
    double phi = 0, re = 0;
    double mu = 1.8e-5, rho_g = 1.2, d = 0.0;
    bool json = false;
};

void drag_eval(const EvalOptions& o) {
    check_drag_arguments(o.phi, o.re);
    const DragLaw law = make_drag_law(o.law);
    const double F_d = law.F_d(o.phi, o.re);
    if (!std::isfinite(F_d))
        throw SolverError(fmt::format("drag law '{}' is not finite at phi = {}, Re = {}", o.law, o.phi, o.re));
    const double F_t = F_t_from_F_d(F_d, o.phi);
    const bool extrapolated = law.extrapolated(o.phi, o.re);
    nlohmann::json out{{"law", law.info().name}, {"phi", o.phi}, {"re", o.re}, {"F_d", F_d}, {"F_t", F_t},
                       {"extrapolated", extrapolated}};
    if (o.d > 0) {
        out["d"] = o.d;
        out["mu"] = o.mu;
        out["beta"] = beta_from_F_d(F_d, o.phi, o.mu, o.d);
    }
    if (o.json) {
        std::cout << out.dump() << "\n";
        return;
    }
    std::cout << fmt::format("{}: phi = {}, Re = {}\n  F_d = {:.6g}  (drag only)\n  F_t = {:.6g}  (total, F_d/(1-phi))\n",
                             law.info().name, o.phi, o.re, F_d, F_t);
    if (o.d > 0)
        std::cout << fmt::format("  beta = {:.6g} kg/(m^3 s)  (mu = {} Pa s, d = {} m)\n", out["beta"].get<double>(),
                                 o.mu, o.d);
    if (extrapolated)
        std::cout << fmt::format("  warning: outside the law's validity range ({})\n", law.info().validity);
}

}  // namespace

void add_drag_commands(CLI::App& app) {
    auto* drag = app.add_subcommand("drag", "The drag-law library: list, evaluate and compare laws");
    drag->require_subcommand(1);

    auto* list = drag->add_subcommand("list", "Every drag law: name, description, convention, validity, reference");
    auto json_list = std::make_shared<bool>(false);
    list->add_flag("--json", *json_list, "Print a JSON array");
    list->callback([json_list] { drag_list(*json_list); });

    auto* eval = drag->add_subcommand("eval", "F_d, F_t (and beta given d) of one law at (phi, Re)");
    auto o = std::make_shared<EvalOptions>();
    eval->add_option("law", o->law, "Law name (mlf drag list) or fitted:LAW.toml")->required();
    eval->add_option("--phi", o->phi, "Solid fraction, in (0, 1)")->required();
    eval->add_option("--re", o->re, "Reynolds number rho_g d U_s / mu (superficial, diameter-based), >= 0")->required();
    eval->add_option("--mu", o->mu, "Gas viscosity [Pa s] for beta")->capture_default_str();
    eval->add_option("--d", o->d, "Particle diameter [m]; with it beta is printed");
    eval->add_flag("--json", o->json, "Print one JSON object");
    eval->callback([o] { drag_eval(*o); });

    auto* compare = drag->add_subcommand("compare", "Compare laws: CSV tables and charts in DIR");
    auto s = std::make_shared<DragCompareSettings>();
    auto laws = std::make_shared<std::string>(join(default_compare_laws(), ","));
    auto res = std::make_shared<std::string>("1,10,100,300");
    auto out = std::make_shared<std::string>("runs/drag_compare");
    auto json = std::make_shared<bool>(false);
    compare->add_option("--laws", *laws, "Comma-separated law names")->capture_default_str();
    compare->add_option("--re", *res, "Comma-separated Reynolds numbers of the curves against phi")->capture_default_str();
    compare->add_option("--out", *out, "Output folder")->capture_default_str();
    compare->add_option("--data", s->data, "Drag table (CSV or HDF5: phi, re, F_d, optional sigma) to compare with");
    compare->add_option("--data-target", s->data_target, "Column of the data table: F_d or F_t")->capture_default_str();
    compare->add_option("--bench", s->bench,
                        "Google Benchmark JSON of bench_drag_laws: adds the chart of cost against deviation");
    compare->add_flag("--no-plots", [s](std::int64_t) { s->plots = false; }, "Write the tables only");
    compare->add_flag("--json", *json, "Print a JSON summary");
    compare->callback([s, laws, res, out, json] {
        s->laws = split(*laws, ',');
        if (s->laws.empty()) throw InputError("--laws: give at least one law");
        // All names checked before anything is written; fitted:@fit is the law file in --out.
        for (const auto& l : s->laws) make_drag_law(resolve_law_name(l, *out, s->fit_law));
        if (!s->bench.empty() && !std::filesystem::is_regular_file(s->bench))
            throw InputError(fmt::format("--bench: file '{}' does not exist", s->bench));
        s->re.clear();
        for (const auto& r : split(*res, ',')) {
            double x = 0;
            try {
                x = std::stod(r);
            } catch (...) {
                throw InputError(fmt::format("--re: '{}' is not a number", r));
            }
            if (!(x >= 0)) throw InputError(fmt::format("--re: {} must be >= 0", r));
            s->re.push_back(x);
        }
        Manifest manifest(*out, "mlf drag compare");
        run_drag_compare(*s, manifest);
        if (*json) std::cout << nlohmann::json{{"out", *out}, {"files", manifest.json()["files"]}}.dump() << "\n";
    });
}

}  // namespace mlf::cli
