#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/manifest.hpp"
#include "tests/core/scratch_dir.hpp"

namespace mlf {
namespace {

using ManifestTest = test::ScratchDir;

nlohmann::json load(const std::filesystem::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

TEST_F(ManifestTest, RecordsCaseFilesWarningsAndWallTimes) {
    Manifest m(dir() / "run", "mlf run cases/quickstart.toml");
    m.set_case({{"drag", {{"laws", {"bvk", "ergun"}}}}});
    m.set_derived("Re_p", 12.5);
    m.add_wall_time("drag", 0.25);
    m.add_wall_time("total", 0.75);
    m.add_warning("phi = 0.7 is outside the validity range of 'tenneti'");
    m.add_file("drag.csv", "F_d over phi");
    m.add_file("plots/fig2.png", "normalised drag");
    m.add_file("drag.csv", "listed once");

    const auto j = load(dir() / "run" / "manifest.json");
    EXPECT_EQ(j["program"], "mlf");
    EXPECT_EQ(j["version"], program_version());
    EXPECT_EQ(j["git_revision"], git_revision());
    EXPECT_FALSE(j["git_revision"].get<std::string>().empty());
    EXPECT_EQ(j["command"], "mlf run cases/quickstart.toml");
    EXPECT_EQ(j["case"]["drag"]["laws"][1], "ergun");
    EXPECT_EQ(j["derived"]["Re_p"], 12.5);
    EXPECT_EQ(j["wall_times_s"]["drag"], 0.25);
    EXPECT_EQ(j["wall_times_s"]["total"], 0.75);
    ASSERT_EQ(j["warnings"].size(), 1u);
    EXPECT_NE(j["warnings"][0].get<std::string>().find("tenneti"), std::string::npos);
    ASSERT_EQ(j["files"].size(), 2u);
    EXPECT_EQ(j["files"][0]["path"], "drag.csv");
    EXPECT_EQ(j["files"][0]["description"], "F_d over phi");
    EXPECT_EQ(j["files"][1]["path"], "plots/fig2.png");
    EXPECT_EQ(m.path("drag.csv"), dir() / "run" / "drag.csv");
}

TEST_F(ManifestTest, SaveWritesTheCurrentStateAtomically) {
    Manifest m(dir());
    m.add_warning("late warning");
    m.save();
    EXPECT_EQ(load(dir() / "manifest.json"), m.json());
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir())) ++n;
    EXPECT_EQ(n, 1u);  // only manifest.json, no temporary
}

}  // namespace
}  // namespace mlf
