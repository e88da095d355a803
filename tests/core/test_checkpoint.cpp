// Checkpoints carry their kind, format version and a checksum of their data: a sealed file
// verifies; a changed value, a missing version (an older file) or another version is bad input
// naming the file and what is wrong. The same for the JSON checkpoints of the LBM campaign.
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
class Checkpoint : public mlf::test::ScratchDir {};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const mlf::InputError& e) {
        return e.what();
    }
    return "";
}

void write_state(const fs::path& file, bool seal, double x0 = 1.0) {
    mlf::Hdf5File f = mlf::Hdf5File::create(file);
    const std::vector<double> x{x0, 2.0, 3.0};
    const std::vector<std::int64_t> id{7, 8, 9};
    f.write("/dem/particles/x", std::span<const double>(x), mlf::Shape{3}, "m");
    f.write("/dem/particles/id", std::span<const std::int64_t>(id), mlf::Shape{3}, "1");
    if (seal) mlf::seal_checkpoint(f, "dpm", mlf::checkpoint_version("dpm"));
}

TEST_F(Checkpoint, SealedFileVerifies) {
    const fs::path dir = this->dir();
    write_state(dir / "checkpoint.h5", true);
    const mlf::Hdf5File f = mlf::Hdf5File::open_read(dir / "checkpoint.h5");
    EXPECT_NO_THROW(mlf::verify_checkpoint(f, "dpm", 1));
    EXPECT_NO_THROW(mlf::verify_checkpoint_file(dir / "checkpoint.h5"));
    EXPECT_TRUE(mlf::is_checkpoint_file(dir / "checkpoint.h5"));
    EXPECT_FALSE(mlf::is_checkpoint_file(dir / "fields.h5"));
}

TEST_F(Checkpoint, ChangedValueIsDamage) {
    const fs::path dir = this->dir();
    write_state(dir / "checkpoint.h5", true);
    {  // one value changed after sealing, as a damaged file would hold it
        mlf::Hdf5File f = mlf::Hdf5File::open_read_write(dir / "checkpoint.h5");
        const std::vector<double> x{1.0, 2.0, 3.5};
        f.remove("/dem/particles/x");
        f.write("/dem/particles/x", std::span<const double>(x), mlf::Shape{3}, "m");
    }
    const std::string e = error_of([&] { mlf::verify_checkpoint_file(dir / "checkpoint.h5"); });
    EXPECT_TRUE(contains(e, (dir / "checkpoint.h5").string())) << e;
    EXPECT_TRUE(contains(e, "damaged")) << e;
}

TEST_F(Checkpoint, OldAndOtherVersionsAreRefusedNamingBoth) {
    const fs::path dir = this->dir();
    write_state(dir / "old.h5", false);
    const std::string old = error_of([&] { mlf::verify_checkpoint(mlf::Hdf5File::open_read(dir / "old.h5"), "dpm", 1); });
    EXPECT_TRUE(contains(old, (dir / "old.h5").string())) << old;
    EXPECT_TRUE(contains(old, "format version 0")) << old;
    EXPECT_TRUE(contains(old, "version 1")) << old;
    write_state(dir / "new.h5", true);
    {
        mlf::Hdf5File f = mlf::Hdf5File::open_read_write(dir / "new.h5");
        f.set_attribute("/", "checkpoint_version", std::int64_t{2});
    }
    const std::string other = error_of([&] { mlf::verify_checkpoint_file(dir / "new.h5"); });
    EXPECT_TRUE(contains(other, "format version 2, this mlf reads version 1")) << other;
    const std::string kind = error_of([&] { mlf::verify_checkpoint(mlf::Hdf5File::open_read(dir / "new.h5"), "tfm", 2); });
    EXPECT_TRUE(contains(kind, "holds a dpm state, expected a tfm checkpoint")) << kind;
}

TEST_F(Checkpoint, JsonCheckpointsVerifyTheirPoints) {
    const fs::path dir = this->dir();
    const nlohmann::json points = nlohmann::json::array({{{"key", "a"}, {"F_d", 3.25}}, {{"key", "b"}, {"F_d", 4.5}}});
    const fs::path file = dir / "lbm_checkpoint.json";
    std::ofstream(file) << mlf::json_checkpoint_text("lbm", points);
    EXPECT_EQ(mlf::read_json_checkpoint(file, "lbm"), points);
    EXPECT_NO_THROW(mlf::verify_checkpoint_file(file));
    // A value changed by hand.
    std::string text = mlf::json_checkpoint_text("lbm", points);
    text.replace(text.find("4.5"), 3, "4.6");
    std::ofstream(file) << text;
    EXPECT_TRUE(contains(error_of([&] { mlf::read_json_checkpoint(file, "lbm"); }), "damaged"));
    // The array an older campaign wrote.
    std::ofstream(file) << points.dump();
    const std::string old = error_of([&] { mlf::read_json_checkpoint(file, "lbm"); });
    EXPECT_TRUE(contains(old, file.string()) && contains(old, "format version 0")) << old;
    // Truncated.
    std::ofstream(file) << mlf::json_checkpoint_text("lbm", points).substr(0, 40);
    EXPECT_TRUE(contains(error_of([&] { mlf::read_json_checkpoint(file, "lbm"); }), "damaged"));
}

}  // namespace
