// mlf tfm closures: the KTGF models the two-fluid model can use, by family.
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "closures/ktgf/ktgf_set.hpp"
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
}  // namespace

void add_tfm_commands(CLI::App& app) {
    CLI::App* tfm = app.add_subcommand("tfm", "two-fluid model with kinetic theory of granular flow");
    tfm->require_subcommand(1);
    CLI::App* closures = tfm->add_subcommand("closures", "list the KTGF closure models by family");
    auto json = std::make_shared<bool>(false);
    closures->add_flag("--json", *json, "print one JSON object");
    closures->callback([json] { ktgf_list(*json); });
}

}  // namespace mlf::cli
