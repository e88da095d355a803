#pragma once
// The stages `mlf run` can execute, in pipeline order. Each stage reads its own table of the
// resolved case and writes into the run folder through the manifest. A module adds its stage in
// register_builtin_stages(); the [workflow] pipeline runs them in this order.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "core/manifest.hpp"

namespace mlf {

struct RunOptions {
    bool resume = false;                // continue an interrupted stage from its checkpoint
    std::filesystem::path run_root;     // the run folder (a single-stage run: its staging folder)
    bool pipeline = false;              // stages write into run_root/<stage>/ (the [workflow] layout)
    // In a pipeline, the stage that runs writes into its staging folder, which replaces
    // run_root/<stage>/ when it completes (core/run_folder.hpp).
    std::string running;
    std::filesystem::path running_dir;

    // Where the outputs of `stage` are: run_root/<stage>/ in a pipeline, run_root otherwise.
    std::filesystem::path stage_output(const std::string& stage) const {
        if (!running_dir.empty() && stage == running) return running_dir;
        return pipeline ? run_root / stage : run_root;
    }
};

struct Stage {
    std::string table;        // the case table that switches the stage on: "lbm", "fit", "compare", ...
    std::string description;  // one line
    std::function<void(const Case&, Manifest&, const RunOptions&)> run;
    // Reads the stage's table into its settings as `run` does, with every cross-key check, and
    // nothing else (InputError on bad input): `mlf check` and `mlf run` call it before any work.
    std::function<void(const CaseTable&)> validate;
};

const std::vector<Stage>& builtin_stages();

}  // namespace mlf
