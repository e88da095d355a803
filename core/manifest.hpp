#pragma once
// manifest.json of a run (docs/design.md §5): program version and git revision, the resolved case,
// derived dimensionless numbers, wall times per stage, warnings and the files written. Every
// output of a run goes through here so the list of files is complete; the manifest itself is
// rewritten atomically after each addition, so a crashed run still says what it wrote.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace mlf {

std::string program_version();
std::string git_revision();

class Manifest {
public:
    explicit Manifest(std::filesystem::path run_dir, std::string command = {});

    const std::filesystem::path& run_dir() const { return run_dir_; }
    std::filesystem::path path(const std::string& relative) const { return run_dir_ / relative; }

    void set_case(const nlohmann::json& resolved_case);
    void set_derived(const std::string& key, const nlohmann::json& value);
    void add_wall_time(const std::string& stage, double seconds);
    // Also logged unless `log` is false (a record merged from a stage that logged it already).
    void add_warning(const std::string& message, bool log = true);
    // A modelling decision the program took for the user (docs/design.md §6: a scene gets no more model
    // than it needs): what was decided, the choice and why; the case key that overrides it belongs
    // in the reason. Logged, and listed under "model_choices" (one entry per `what`).
    void add_choice(const std::string& what, const std::string& choice, const std::string& reason, bool log = true);
    void add_file(const std::string& relative, const std::string& description = {});
    const nlohmann::json& json() const { return json_; }
    void save() const;
    // Where save() writes manifest.json (default: the run folder). A pipeline keeps its record in
    // the staging folder until every stage has completed (core/run_folder.hpp).
    void record_in(std::filesystem::path folder);

private:
    std::filesystem::path run_dir_;
    std::filesystem::path record_dir_;
    nlohmann::json json_;
};

}  // namespace mlf
