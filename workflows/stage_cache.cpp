#include "workflows/stage_cache.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/checkpoint.hpp"
#include "core/errors.hpp"

namespace mlf {

std::string fnv1a_hex(const std::string& bytes) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return fmt::format("{:016x}", h);
}

std::string hash_json(const nlohmann::json& value) { return fnv1a_hex(value.dump()); }  // nlohmann sorts object keys

bool is_inside(const std::filesystem::path& path, const std::filesystem::path& folder) {
    std::error_code ec;
    const auto rel = std::filesystem::relative(std::filesystem::absolute(path), std::filesystem::absolute(folder), ec);
    return !ec && !rel.empty() && *rel.begin() != "..";
}

std::string hash_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("cannot read input file '{}'", file.string()));
    std::stringstream ss;
    ss << in.rdbuf();
    return fnv1a_hex(ss.str());
}

StageCache::StageCache(std::filesystem::path run_dir) : run_dir_(std::move(run_dir)) {}

namespace {
nlohmann::json read_record(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return nullptr;
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
        return nullptr;  // a damaged record is treated as absent: the stage reruns
    }
}
}  // namespace

std::string StageCache::recorded_hash(const std::string& stage) const {
    const auto rec = read_record(stage_dir(stage) / "stage.json");
    if (!rec.is_object() || rec.value("status", "") != "complete") return {};
    return rec.value("hash", "");
}

bool StageCache::is_fresh(const std::string& stage, const std::string& hash) const {
    const auto rec = read_record(stage_dir(stage) / "stage.json");
    if (!rec.is_object() || rec.value("status", "") != "complete" || rec.value("hash", "") != hash) return false;
    for (const auto& f : rec.value("files", nlohmann::json::array()))
        if (!std::filesystem::exists(stage_dir(stage) / f.get<std::string>())) return false;
    // A hit trusts the stage's checkpoints: each must still be the file it wrote (exit 2 otherwise).
    for (const auto& f : rec.value("files", nlohmann::json::array()))
        if (const auto file = stage_dir(stage) / f.get<std::string>(); is_checkpoint_file(file))
            verify_checkpoint_file(file);
    return true;
}

void StageCache::mark_started(const std::string& stage, const std::string& hash,
                              const std::filesystem::path& folder) const {
    const auto dir = folder.empty() ? stage_dir(stage) : folder;
    std::filesystem::create_directories(dir);
    write_file_atomic(dir / "stage.json",
                      nlohmann::json{{"stage", stage}, {"hash", hash}, {"status", "running"}}.dump(2) + "\n");
}

void StageCache::mark_ended(const std::string& stage, const std::string& hash, const std::string& status,
                            const std::string& message, const std::filesystem::path& folder) const {
    const auto dir = folder.empty() ? stage_dir(stage) : folder;
    write_file_atomic(dir / "stage.json", nlohmann::json{{"stage", stage}, {"hash", hash}, {"status", status},
                                                         {"message", message}}
                                                  .dump(2) +
                                              "\n");
}

void StageCache::mark_complete(const std::string& stage, const std::string& hash,
                               const std::vector<std::string>& files, double wall_s,
                               const std::filesystem::path& folder) const {
    write_file_atomic((folder.empty() ? stage_dir(stage) : folder) / "stage.json",
                      nlohmann::json{{"stage", stage}, {"hash", hash}, {"status", "complete"}, {"files", files},
                                     {"wall_s", wall_s}}
                              .dump(2) +
                          "\n");
}

}  // namespace mlf
