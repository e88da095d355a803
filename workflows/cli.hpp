#pragma once
// The mlf command line: each family of subcommands adds itself to the CLI11 app. Handlers throw
// InputError (exit 2) or SolverError (exit 3); main() maps exceptions to exit statuses.
#include <CLI/CLI.hpp>

namespace mlf::cli {

void add_drag_commands(CLI::App& app);
void add_case_commands(CLI::App& app);
// Each module's commands; compiled in when workflows/cli_<module>.cpp exists and the module's
// library does (MLF_HAVE_<MODULE>_CLI). A module that
// has a benchmark adds it under the existing `bench` subcommand (app.get_subcommand("bench")).
void add_lbm_commands(CLI::App& app);
void add_fit_commands(CLI::App& app);
void add_dpm_commands(CLI::App& app);
void add_tfm_commands(CLI::App& app);
void add_piv_commands(CLI::App& app);

}  // namespace mlf::cli
