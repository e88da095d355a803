#pragma once
// Stage caching for the pipeline: each stage's output folder holds stage.json with the
// content hash of everything the stage read (its case tables, the hashes of the stages upstream
// of it, the bytes of any input file, the program version). A rerun whose hash matches and whose
// files are all present skips the stage; any change reruns exactly the stages that depend on it.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mlf {

// 64-bit FNV-1a, printed as 16 hex digits: stable across runs, builds and machines.
std::string fnv1a_hex(const std::string& bytes);
std::string hash_json(const nlohmann::json& value);  // of the canonical (sorted-key) dump
std::string hash_file(const std::filesystem::path& file);  // InputError if unreadable
// Whether `path` lies inside `folder` (both made absolute; no file needs to exist): an input that
// is an upstream stage's output of the run in `folder`.
bool is_inside(const std::filesystem::path& path, const std::filesystem::path& folder);

class StageCache {
public:
    explicit StageCache(std::filesystem::path run_dir);

    std::filesystem::path stage_dir(const std::string& stage) const { return run_dir_ / stage; }
    // True when `stage` completed with this hash and every file it recorded still exists.
    bool is_fresh(const std::string& stage, const std::string& hash) const;
    // The hash recorded for a completed stage ("" if none).
    std::string recorded_hash(const std::string& stage) const;
    // Records completion (atomically) with the files it wrote, relative to the stage folder, in
    // `folder` (default stage_dir(stage); a pipeline passes the stage's staging folder).
    void mark_complete(const std::string& stage, const std::string& hash, const std::vector<std::string>& files,
                       double wall_s, const std::filesystem::path& folder = {}) const;
    // Marks a stage as started (removes any completion record) before it runs.
    void mark_started(const std::string& stage, const std::string& hash, const std::filesystem::path& folder = {}) const;
    // Records that a stage did not complete: status "failed" or "interrupted", with the message.
    void mark_ended(const std::string& stage, const std::string& hash, const std::string& status,
                    const std::string& message, const std::filesystem::path& folder = {}) const;

private:
    std::filesystem::path run_dir_;
};

}  // namespace mlf
