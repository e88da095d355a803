// Stage caching (content hashes, completion records) and the self-contained report page.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "workflows/report.hpp"
#include "workflows/stage_cache.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("mlf_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

TEST(StageCache, HashesAreStableAndSensitive) {
    // FNV-1a 64 reference values: "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c.
    EXPECT_EQ(mlf::fnv1a_hex(""), "cbf29ce484222325");
    EXPECT_EQ(mlf::fnv1a_hex("a"), "af63dc4c8601ec8c");
    const nlohmann::json a{{"phi", 0.3}, {"re", 10}};
    const nlohmann::json b{{"re", 10}, {"phi", 0.3}};
    EXPECT_EQ(mlf::hash_json(a), mlf::hash_json(b));  // key order does not matter
    EXPECT_NE(mlf::hash_json(a), mlf::hash_json(nlohmann::json{{"phi", 0.31}, {"re", 10}}));
}

TEST(StageCache, CompleteStageIsFreshUntilItsHashOrFilesChange) {
    const fs::path run = fresh_dir("cache");
    mlf::StageCache cache(run);
    EXPECT_FALSE(cache.is_fresh("dpm", "abc"));
    cache.mark_started("dpm", "abc");
    EXPECT_FALSE(cache.is_fresh("dpm", "abc"));  // started but not complete (interrupted)
    std::ofstream(run / "dpm" / "stats.csv") << "x\n1\n";
    cache.mark_complete("dpm", "abc", {"stats.csv"}, 1.5);
    EXPECT_TRUE(cache.is_fresh("dpm", "abc"));
    EXPECT_EQ(cache.recorded_hash("dpm"), "abc");
    EXPECT_FALSE(cache.is_fresh("dpm", "abd"));
    fs::remove(run / "dpm" / "stats.csv");
    EXPECT_FALSE(cache.is_fresh("dpm", "abc"));
    std::ofstream(run / "dpm" / "stage.json") << "{ damaged";
    EXPECT_FALSE(cache.is_fresh("dpm", "abc"));
    fs::remove_all(run);
}

// A cache hit trusts the stage's checkpoint only while it verifies: a damaged one is bad input
// (exit 2) naming the file, not a silent hit and not a silent rerun.
TEST(StageCache, HitVerifiesTheStagesCheckpoint) {
    const fs::path run = fresh_dir("cache_checkpoint");
    mlf::StageCache cache(run);
    cache.mark_started("dpm", "abc");
    {
        mlf::Hdf5File f = mlf::Hdf5File::create(run / "dpm" / "checkpoint.h5");
        const std::vector<double> x{1.0, 2.0};
        f.write("/x", std::span<const double>(x), mlf::Shape{2}, "m");
        mlf::seal_checkpoint(f, "dpm", mlf::checkpoint_version("dpm"));
    }
    cache.mark_complete("dpm", "abc", {"checkpoint.h5"}, 1.0);
    EXPECT_TRUE(cache.is_fresh("dpm", "abc"));
    {
        mlf::Hdf5File f = mlf::Hdf5File::open_read_write(run / "dpm" / "checkpoint.h5");
        const std::vector<double> x{1.0, 2.5};
        f.remove("/x");
        f.write("/x", std::span<const double>(x), mlf::Shape{2}, "m");
    }
    try {
        cache.is_fresh("dpm", "abc");
        ADD_FAILURE() << "a damaged checkpoint counted as a cache hit";
    } catch (const mlf::InputError& e) {
        EXPECT_NE(std::string(e.what()).find((run / "dpm" / "checkpoint.h5").string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
    }
    fs::remove_all(run);
}

TEST(Report, Base64AndEscaping) {
    EXPECT_EQ(mlf::base64_encode(""), "");
    EXPECT_EQ(mlf::base64_encode("f"), "Zg==");
    EXPECT_EQ(mlf::base64_encode("fo"), "Zm8=");
    EXPECT_EQ(mlf::base64_encode("foobar"), "Zm9vYmFy");
    EXPECT_EQ(mlf::html_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}

TEST(Report, PageEmbedsImagesAndTables) {
    const fs::path run = fresh_dir("report");
    std::ofstream(run / "t.csv") << "phi,F_d\n0.1,2.4\n";
    std::ofstream(run / "p.png", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8);
    mlf::Report report("test run");
    report.add({"Drag", "line one\nline two", {run / "p.png"}, {run / "t.csv"}});
    report.write(run / "report.html", run);
    std::ifstream in(run / "report.html");
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(html.find("data:image/png;base64,iVBORw0KGgo="), std::string::npos);
    EXPECT_NE(html.find("<td>2.4</td>"), std::string::npos);
    EXPECT_NE(html.find("p.png"), std::string::npos);
    EXPECT_EQ(report.files_shown().size(), 2u);
    fs::remove_all(run);
}

}  // namespace
