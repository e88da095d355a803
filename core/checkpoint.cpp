#include "core/checkpoint.hpp"

#include <cstring>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"

namespace mlf {

namespace {
struct Fnv1a {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) {
            h ^= p[i];
            h *= 0x100000001b3ULL;
        }
    }
    void add(const std::string& s) { add(s.data(), s.size() + 1); }
    std::string hex() const { return fmt::format("{:016x}", h); }
};

void check_kind_and_version(const std::string& file, const std::string& found_kind, std::int64_t found,
                            const std::string& kind, std::int64_t version) {
    if (found_kind != kind)
        throw InputError(fmt::format("checkpoint {}: holds a {} state, expected a {} checkpoint", file, found_kind, kind));
    if (found != version)
        throw InputError(fmt::format("checkpoint {}: format version {}, this mlf reads version {}; remove it or run "
                                     "without --resume",
                                     file, found, version));
}

void add_group(const Hdf5File& f, const std::string& group, Fnv1a& hash) {
    for (const std::string& name : f.list(group)) {
        const std::string path = group == "/" ? "/" + name : group + "/" + name;
        if (!f.is_dataset(path)) {
            add_group(f, path, hash);
            continue;
        }
        const auto d = f.read_reals(path);
        hash.add(path);
        for (std::size_t n : d.shape) {
            const auto n64 = static_cast<std::uint64_t>(n);
            hash.add(&n64, sizeof n64);
        }
        hash.add(d.values.data(), d.values.size() * sizeof(double));
    }
}

}  // namespace

std::int64_t checkpoint_version(const std::string& kind) {
    if (kind == "dpm" || kind == "lbm") return 1;
    throw InputError(fmt::format("unknown checkpoint kind '{}'; known: dpm, lbm", kind));
}

std::string hdf5_data_checksum(const Hdf5File& f) {
    Fnv1a hash;
    add_group(f, "/", hash);
    return fmt::format("{:016x}", hash.h);
}

void seal_checkpoint(Hdf5File& f, const std::string& kind, std::int64_t version) {
    f.set_attribute("/", "checkpoint_kind", kind);
    f.set_attribute("/", "checkpoint_version", version);
    f.set_attribute("/", "checksum", hdf5_data_checksum(f));
}

void verify_checkpoint(const Hdf5File& f, const std::string& kind, std::int64_t version) {
    const std::string file = f.path().string();
    if (!f.has_attribute("/", "checkpoint_kind") || !f.has_attribute("/", "checkpoint_version"))
        throw InputError(fmt::format("checkpoint {}: no checkpoint_kind/checkpoint_version attributes (written by an "
                                     "older mlf, format version 0); expected a {} checkpoint of version {}. Remove it "
                                     "or run without --resume",
                                     file, kind, version));
    check_kind_and_version(file, f.string_attribute("/", "checkpoint_kind"), f.integer_attribute("/", "checkpoint_version"),
                           kind, version);
    if (!f.has_attribute("/", "checksum"))
        throw InputError(fmt::format("checkpoint {}: no checksum attribute; the file is incomplete", file));
    const std::string recorded = f.string_attribute("/", "checksum"), actual = hdf5_data_checksum(f);
    if (recorded != actual)
        throw InputError(fmt::format("checkpoint {}: damaged (checksum of its data {}, recorded {}); remove it or "
                                     "run without --resume",
                                     file, actual, recorded));
}

std::string json_checkpoint_text(const std::string& kind, const nlohmann::json& points) {
    Fnv1a hash;
    hash.add(points.dump());
    const nlohmann::json j{{"checkpoint_kind", kind}, {"checkpoint_version", checkpoint_version(kind)},
                           {"checksum", hash.hex()}, {"points", points}};
    return j.dump(1) + "\n";
}

nlohmann::json read_json_checkpoint(const std::filesystem::path& path, const std::string& kind) {
    const std::string file = path.string();
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("checkpoint {}: cannot be read", file));
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded())
        throw InputError(fmt::format("checkpoint {}: damaged (not valid JSON); remove it or run without --resume", file));
    if (!j.is_object() || !j.contains("checkpoint_kind") || !j.contains("checkpoint_version"))
        throw InputError(fmt::format("checkpoint {}: no checkpoint_kind/checkpoint_version (written by an older mlf, "
                                     "format version 0); expected a {} checkpoint of version {}. Remove it or run "
                                     "without --resume",
                                     file, kind, checkpoint_version(kind)));
    if (!j["checkpoint_kind"].is_string() || !j["checkpoint_version"].is_number_integer() || !j.contains("points") ||
        !j["points"].is_array() || !j.contains("checksum") || !j["checksum"].is_string())
        throw InputError(fmt::format("checkpoint {}: damaged (kind, version, checksum or points missing)", file));
    check_kind_and_version(file, j["checkpoint_kind"].get<std::string>(), j["checkpoint_version"].get<std::int64_t>(),
                           kind, checkpoint_version(kind));
    Fnv1a hash;
    hash.add(j["points"].dump());
    if (hash.hex() != j["checksum"].get<std::string>())
        throw InputError(fmt::format("checkpoint {}: damaged (checksum of its points {}, recorded {}); remove it or "
                                     "run without --resume",
                                     file, hash.hex(), j["checksum"].get<std::string>()));
    return j["points"];
}

bool is_checkpoint_file(const std::filesystem::path& file) {
    return (file.extension() == ".h5" || file.extension() == ".json") &&
           file.filename().string().find("checkpoint") != std::string::npos;
}

void verify_checkpoint_file(const std::filesystem::path& file) {
    if (file.extension() == ".json") {
        std::ifstream in(file);
        const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
        const std::string kind = j.is_object() && j.contains("checkpoint_kind") && j["checkpoint_kind"].is_string()
                                     ? j["checkpoint_kind"].get<std::string>()
                                     : std::string("lbm");
        read_json_checkpoint(file, kind);
        return;
    }
    const Hdf5File f = Hdf5File::open_read(file);
    const std::string kind =
        f.has_attribute("/", "checkpoint_kind") ? f.string_attribute("/", "checkpoint_kind") : std::string("dpm");
    verify_checkpoint(f, kind, checkpoint_version(kind));
}

}  // namespace mlf
