// mlf: multi-level fluidisation. Exit status: 0 success, 2 bad input, 3 solver failure, 1 other.
#include <cstdio>
#include <exception>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/log.hpp"
#include "core/manifest.hpp"
#include "workflows/cli.hpp"

int main(int argc, char** argv) {
    CLI::App app{"mlf: multi-level fluidisation. LBM drag -> fitted laws -> CFD-DEM -> KTGF fits -> two-fluid model."};
    app.require_subcommand(1);
    app.set_version_flag("--version", fmt::format("mlf {} ({})", mlf::program_version(), mlf::git_revision()));
    // Logging is configured before parsing, because subcommand callbacks run inside parse().
    bool verbose = false, quiet = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        verbose = verbose || a == "-v" || a == "--verbose";
        quiet = quiet || a == "-q" || a == "--quiet";
    }
    mlf::configure_logging(quiet ? mlf::Verbosity::Quiet : (verbose ? mlf::Verbosity::Verbose : mlf::Verbosity::Normal));
    app.add_flag("-v,--verbose", verbose, "More log output");
    app.add_flag("-q,--quiet", quiet, "Only warnings and errors");

    auto* bench = app.add_subcommand("bench", "Performance figures (with the roofline where one applies)");
    bench->require_subcommand(1);
    mlf::cli::add_drag_commands(app);
    mlf::cli::add_case_commands(app);
#ifdef MLF_HAVE_LBM_CLI
    mlf::cli::add_lbm_commands(app);
#endif
#ifdef MLF_HAVE_FITTING_CLI
    mlf::cli::add_fit_commands(app);
#endif
#ifdef MLF_HAVE_DPM_CLI
    mlf::cli::add_dpm_commands(app);
#endif
#ifdef MLF_HAVE_TFM_CLI
    mlf::cli::add_tfm_commands(app);
#endif

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return mlf::kExitBadInput;
    } catch (const mlf::InputError& e) {
        std::fprintf(stderr, "mlf: error: %s\n", e.what());
        return mlf::kExitBadInput;
    } catch (const mlf::SolverError& e) {
        std::fprintf(stderr, "mlf: solver failed: %s\n", e.what());
        return mlf::kExitSolverFailed;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mlf: %s\n", e.what());
        return mlf::kExitOther;
    }
    return mlf::kExitSuccess;
}
