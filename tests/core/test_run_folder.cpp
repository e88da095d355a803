// core/run_folder: what a commit replaces and keeps, what a failure keeps, how --resume picks up a
// failed run, and the lock.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/run_folder.hpp"
#include "tests/core/scratch_dir.hpp"

namespace mlf {
namespace {

namespace fs = std::filesystem;
using RunFolderTest = test::ScratchDir;

std::string text_of(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void put(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

TEST_F(RunFolderTest, CommitReplacesThePreviousOutputsAndKeepsOtherFiles) {
    const fs::path root = dir() / "run";
    {
        RunFolder f(root, false);
        put(f.staging() / "a.csv", "first a");
        put(f.staging() / "b.csv", "first b");
        f.commit();
    }
    put(root / "notes.txt", "the user's");
    {
        RunFolder f(root, false);
        put(f.staging() / "a.csv", "second a");
        f.commit();
    }
    EXPECT_EQ(text_of(root / "a.csv"), "second a");
    EXPECT_FALSE(fs::exists(root / "b.csv")) << "an output of the run before was left";
    EXPECT_EQ(text_of(root / "notes.txt"), "the user's");
    EXPECT_FALSE(fs::exists(root / ".staging"));
    EXPECT_FALSE(fs::exists(root / ".mlf.lock"));
}

TEST_F(RunFolderTest, FailureKeepsThePreviousOutputsAndResumeContinuesIt) {
    const fs::path root = dir() / "run";
    {
        RunFolder f(root, false);
        put(f.staging() / "a.csv", "good");
        f.commit();
    }
    {
        RunFolder f(root, false);
        put(f.staging() / "a.csv", "partial");
        put(f.staging() / "checkpoint.h5", "state");
        f.fail({{"status", "failed"}});
    }
    EXPECT_EQ(text_of(root / "a.csv"), "good");
    EXPECT_EQ(text_of(root / "failed" / "a.csv"), "partial");
    EXPECT_EQ(nlohmann::json::parse(text_of(root / "failed" / "failure.json"))["status"], "failed");
    {
        RunFolder f(root, true);
        EXPECT_TRUE(f.resuming_failed_run());
        EXPECT_EQ(text_of(f.staging() / "checkpoint.h5"), "state");
        EXPECT_FALSE(fs::exists(f.staging() / "failure.json"));
        EXPECT_FALSE(fs::exists(root / "failed"));
        f.commit();
    }
    EXPECT_EQ(text_of(root / "a.csv"), "partial");
}

TEST_F(RunFolderTest, AStagingFolderLeftByAKilledRunIsResumedOrDiscarded) {
    const fs::path root = dir() / "run";
    put(root / ".staging" / "checkpoint.h5", "state");
    {
        RunFolder f(root, true);
        EXPECT_TRUE(f.resuming_failed_run());
        EXPECT_EQ(text_of(f.staging() / "checkpoint.h5"), "state");
        f.fail({{"status", "failed"}});
    }
    put(root / ".staging" / "checkpoint.h5", "state");
    RunFolder f(root, false);
    EXPECT_FALSE(f.resuming_failed_run());
    EXPECT_FALSE(fs::exists(f.staging() / "checkpoint.h5"));
}

// A folder written before the record of outputs existed: its manifest says what belongs to it.
TEST_F(RunFolderTest, PreviousOutputsComeFromTheManifestWithoutARecord) {
    const fs::path root = dir() / "run";
    put(root / "manifest.json",
        R"({"program": "mlf", "files": [{"path": "series.csv"}, {"path": "fields.xmf"}, {"path": "plots/a.png"}]})");
    RunFolder f(root, false);
    EXPECT_EQ(f.previous_outputs(),
              (std::set<std::string>{"manifest.json", "series.csv", "fields.xmf", "fields.h5", "plots"}));
}

TEST_F(RunFolderTest, PipelineStageFolderIsReplacedWhole) {
    const fs::path root = dir() / "run";
    put(root / "dpm" / "old.csv", "old");
    RunFolder f(root, false);
    put(f.staging() / "dpm" / "new.csv", "new");
    f.commit_entry("dpm");
    EXPECT_FALSE(fs::exists(root / "dpm" / "old.csv"));
    EXPECT_EQ(text_of(root / "dpm" / "new.csv"), "new");
}

// A pipeline into a folder that held a single-stage run: the old outputs do not linger beside it.
TEST_F(RunFolderTest, PipelineAfterASingleStageRunRemovesItsOutputs) {
    const fs::path root = dir() / "run";
    {
        RunFolder f(root, false);
        put(f.staging() / "series.csv", "flat");
        put(f.staging() / "manifest.json", R"({"program": "mlf", "files": [{"path": "series.csv"}]})");
        f.commit();
    }
    RunFolder f(root, false);
    put(f.staging() / "dpm" / "series.csv", "stage");
    f.commit_entry("dpm");
    put(root / "manifest.json", R"({"program": "mlf", "files": [{"path": "dpm/series.csv"}]})");
    f.commit_files();
    EXPECT_FALSE(fs::exists(root / "series.csv"));
    EXPECT_EQ(text_of(root / "dpm" / "series.csv"), "stage");
    EXPECT_TRUE(fs::exists(root / "manifest.json"));
    EXPECT_FALSE(fs::exists(root / ".mlf-outputs"));
}

TEST_F(RunFolderTest, SecondLockOnABusyFolderIsAnInputErrorNamingThePid) {
    const OutputLock first(dir());
    try {
        const OutputLock second(dir());
        ADD_FAILURE() << "a second lock was granted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace mlf
