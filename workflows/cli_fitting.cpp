// mlf fit drag TABLE --form NAME | --expr "..." [--param a=1[:lo:hi]]... [--free a,b] [--target F_d|F_t]
//                    [--loss huber|cauchy] [--loss-scale A] [--folds K] [--outside LAW] [--out LAW.toml] [--json]
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/strings.hpp"
#include "fitting/fit_stage.hpp"
#include "workflows/cli.hpp"

namespace mlf::cli {

namespace {
struct FitDragOptions {
    fitting::FitSettings settings;
    std::string free_list;
    std::string out;
    bool json = false;
};

void fit_drag_command(const FitDragOptions& o) {
    fitting::FitSettings s = o.settings;
    if (s.form.empty() == s.expression.empty()) throw InputError("give exactly one of --form NAME and --expr \"...\"");
    if (!o.free_list.empty()) s.free = split(o.free_list, ',');
    const fitting::DragFitSetup setup = fitting::make_fit_setup(s);
    const fitting::DragData data = fitting::read_drag_table(s.table, s.target);
    const fitting::DragFitResult r = fitting::fit_drag(data, setup);
    if (!o.out.empty())
        drag::write_fitted_law(o.out, fitting::law_spec(data, setup, r),
                               fitting::law_file_comment("mlf fit drag", data));
    if (o.json) {
        auto j = fitting::fit_result_json(data, setup, r);
        if (!o.out.empty()) j["law_file"] = o.out;
        std::cout << j.dump() << "\n";
        return;
    }
    std::cout << fitting::fit_summary_text(data, setup, r);
    if (!o.out.empty()) std::cout << fmt::format("law written to {}: use it as fitted:{}\n", o.out, o.out);
}
}  // namespace

void add_fit_commands(CLI::App& app) {
    auto* fit = app.add_subcommand("fit", "Ceres fits of closures to tables");
    fit->require_subcommand(1);
    auto* drag = fit->add_subcommand("drag", "Fit a drag law F_d(phi, Re) to a drag table (CSV or HDF5)");
    auto o = std::make_shared<FitDragOptions>();
    auto& s = o->settings;
    drag->add_option("table", s.table, "Drag table: columns phi, re, F_d or F_t, optional sigma")->required();
    drag->add_option("--form", s.form, "Built-in form: koch_hill_like, bvk_like, tenneti_like");
    drag->add_option("--expr", s.expression, "Custom form: muparser expression in phi, re and the --param names");
    drag->add_option("--convention", s.convention, "What --expr returns: F_d (drag only) or F_t (total force)")
        ->capture_default_str();
    drag->add_option("--param", s.params, "NAME=VALUE[:LOWER:UPPER]: initial value and bounds (repeatable)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    drag->add_option("--free", o->free_list, "Comma-separated parameters to fit (others stay fixed)");
    drag->add_option("--target", s.target, "Fitted column: F_d or F_t")->capture_default_str();
    drag->add_option("--loss", s.loss, "Robust loss: none, huber, cauchy")->capture_default_str();
    drag->add_option("--loss-scale", s.loss_scale, "Loss scale on the residual (0: 1 with sigma, 0.05 without)");
    drag->add_option("--folds", s.folds, "k of the k-fold cross-validation (0: off)")->capture_default_str();
    drag->add_option("--outside", s.outside, "Named law joined outside the table's hull (mlf drag list)")
        ->capture_default_str();
    drag->add_option("--out", o->out, "Write the fitted law (LAW.toml) here");
    drag->add_flag("--json", o->json, "Print one JSON object");
    drag->callback([o] { fit_drag_command(*o); });
}

}  // namespace mlf::cli
