#pragma once
// The output folder of `mlf run` (--out DIR). A run never damages the results already in DIR:
//   DIR/.mlf.lock  held (flock) by the one run that writes into DIR, and holding its pid. A second
//                  run into DIR exits 2 naming that pid; the lock of a process that died is
//                  taken over (and logged).
//   DIR/.staging/  where the run writes. Its outputs replace the previous run's only when it
//                  succeeds (commit); a pipeline moves each stage folder into place as soon as
//                  that stage completes (commit_entry), so a completed stage stays cached.
//   DIR/failed/    a run that fails or is interrupted leaves its staging folder here, with
//                  failure.json (status, exit status, message, how to continue) and run.log;
//                  DIR's earlier results stay as they were. `--resume` continues from it.
// docs/file_formats.md describes the layout; docs/workflows.md what a user sees.
#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace mlf {

// An exclusive lock on an output folder (created if missing), released by the destructor.
class OutputLock {
public:
    // Throws InputError when another live process holds the lock, naming its pid.
    explicit OutputLock(const std::filesystem::path& folder);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    int fd_ = -1;
};

class RunFolder {
public:
    // Takes the lock of `root`; prepares root/.staging: empty, or with `resume` the failed run's
    // folder (failed/, else a staging folder a killed run left behind). Logs into staging/run.log.
    RunFolder(std::filesystem::path root, bool resume);
    ~RunFolder();
    RunFolder(const RunFolder&) = delete;
    RunFolder& operator=(const RunFolder&) = delete;

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path staging() const { return root_ / ".staging"; }
    std::filesystem::path failed() const { return root_ / "failed"; }
    // Whether the staging folder holds a failed or interrupted run's output to continue.
    bool resuming_failed_run() const { return resuming_failed_; }

    // For `--resume` of a run that completed (e.g. with a later end time): the previous outputs
    // are copied into the staging folder, so the run continues from its last checkpoint.
    void copy_previous_outputs_to_staging() const;

    // A single-stage run succeeded: the previous run's outputs are removed and everything staged
    // takes their place; failed/ (an older failure) is removed.
    void commit();
    // A pipeline stage completed: staging/<name> replaces root/<name> at once.
    void commit_entry(const std::string& name) const;
    // A pipeline succeeded: the staged top-level files replace root's; failed/ is removed.
    void commit_files();
    // The run failed: the previous results stay; the staging folder becomes failed/ with
    // failure.json holding `record`. Never throws (a full disk must not hide the first error).
    void fail(const nlohmann::json& record) noexcept;

    // Top-level names in root that belong to the last committed run (for commit()).
    std::set<std::string> previous_outputs() const;

private:
    std::filesystem::path root_;
    OutputLock lock_;
    bool resuming_failed_ = false;
    bool finished_ = false;
};

}  // namespace mlf
