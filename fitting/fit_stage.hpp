#pragma once
// The [fit] stage of a case file and the reports shared with `mlf fit drag`:
//
//   [fit]
//   table = "cases/data/example_drag_table.csv"   # CSV or HDF5 drag table (relative to the working dir)
//   form = "bvk_like"                             # or: expression = "a*10*phi/(1-phi)^2 + ..."
//   params = ["a_carman=10:5:20"]                 # NAME=VALUE[:LOWER:UPPER], as --param
//   free = ["a_carman", "b_sqrt"]                 # optional: exactly these are fitted
//   target = "F_d"                                # fitted column: F_d or F_t
//   loss = "none"                                 # none | huber | cauchy, scale loss_scale
//   folds = 5                                     # k-fold cross-validation (0: off)
//   outside = "bvk"                               # named law joined outside the table's hull
//   out = "drag_law.toml"                         # law file, relative to the run folder
//
// The stage writes into the run folder: the law file, fit_report.json (the --json object of the
// CLI), fit_parameters.md (parameter table), fit_residuals.csv (data, model, relative error).
// A later stage names the law as "fitted:@fit" (workflows/drag_compare.hpp resolves it).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/manifest.hpp"
#include "fitting/drag_fit.hpp"

namespace mlf {
class CaseSchema;
class CaseTable;
}  // namespace mlf

namespace mlf::fitting {

struct FitSettings {
    std::string table;
    std::string form, expression, convention = "F_d";
    std::vector<std::string> params, free;
    std::string target = "F_d";
    std::string loss = "none";
    double loss_scale = 0;
    int folds = 5;
    std::string out = "drag_law.toml";
    std::string outside = "bvk";
};

// The robust losses of a fit (fitting/drag_fit.cpp): none, huber, cauchy.
const std::vector<std::string>& fit_loss_names();
void add_fit_schema(CaseSchema& schema);
FitSettings fit_settings_from_case(const CaseTable& fit);
DragFitSetup make_fit_setup(const FitSettings& settings);

// The --json object: form, parameters, stderr, correlation, quality figures, warnings.
nlohmann::json fit_result_json(const DragData& data, const DragFitSetup& setup, const DragFitResult& result);
// Markdown table: parameter | value | standard error | relative error | initial | free.
std::string fit_parameter_table(const DragFitSetup& setup, const DragFitResult& result);
// Human summary for the terminal.
std::string fit_summary_text(const DragData& data, const DragFitSetup& setup, const DragFitResult& result);
// Header comment of a law file: the command or case that made it.
std::string law_file_comment(const std::string& how, const DragData& data);

// Runs the [fit] stage into the manifest's run folder; returns the result.
DragFitResult run_fit_stage(const FitSettings& settings, Manifest& manifest);

}  // namespace mlf::fitting
