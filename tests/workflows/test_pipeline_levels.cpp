// The whole LBM -> fit -> DPM -> KTGF -> TFM pipeline on a tiny case (cases/pipeline_tiny.toml),
// through the mlf executable: every hand-off (the law the DPM loads is the fitted law, the closure
// file the TFM loads holds the fitted values, the LBM campaign is sized from the DPM scene, the
// report names every file it shows), the cache (an unchanged rerun recomputes nothing; a changed
// DPM key reruns the DPM, the KTGF fit and the TFM and nothing upstream), and resume (a pipeline
// killed with SIGKILL in the middle of the DPM stage and resumed ends with the same numbers).
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include "closures/drag_law.hpp"
#include "closures/ktgf/closure_file.hpp"
#include "tests/workflows/pipeline_run.hpp"
#include "workflows/scene_sizing.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

const fs::path kSource = std::getenv("MLF_SOURCE_DIR") ? std::getenv("MLF_SOURCE_DIR") : ".";

using mlf::test::read_json;
using mlf::test::read_text;
using mlf::test::run_mlf;
using mlf::test::stage_cached;

// The tiny case with `replace` applied (a regex on its text), written into `dir`.
fs::path tiny_case(const fs::path& dir, const std::string& name, const std::string& pattern = {},
                   const std::string& replacement = {}) {
    std::string text = read_text(kSource / "cases" / "pipeline_tiny.toml");
    if (!pattern.empty()) {
        const std::string before = text;
        text = std::regex_replace(text, std::regex(pattern), replacement);
        EXPECT_NE(text, before) << "the pattern " << pattern << " is not in cases/pipeline_tiny.toml";
    }
    const fs::path file = dir / (name + ".toml");
    std::ofstream(file) << text;
    return file;
}

class PipelineLevels : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("mlf_levels_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        run_ = dir_ / "run";
        status_ = run_mlf("run " + tiny_case(dir_, "tiny").string() + " --out " + run_.string());
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    static fs::path dir_, run_;
    static int status_;
};
fs::path PipelineLevels::dir_, PipelineLevels::run_;
int PipelineLevels::status_ = -1;

TEST_F(PipelineLevels, RunsEveryStage) {
    ASSERT_EQ(status_, 0);
    for (const char* stage : {"lbm", "fit", "dpm", "ktgf", "tfm"})
        EXPECT_EQ(read_json(run_ / stage / "stage.json")["status"], "complete") << stage;
}

TEST_F(PipelineLevels, LbmCampaignIsSizedFromTheDpmScene) {
    ASSERT_EQ(status_, 0);
    const auto m = read_json(run_ / "manifest.json");
    const auto range = m["derived"]["dpm_estimated_range"];
    const auto lbm_case = read_json(run_ / "lbm" / "manifest.json")["case"];
    const auto phi = lbm_case["phi"].get<std::vector<double>>();
    ASSERT_FALSE(phi.empty());
    EXPECT_GE(phi.front(), std::max(0.05, range["phi_min"].get<double>()) - 1e-3);
    EXPECT_LE(phi.back(), std::min(0.6, range["phi_max"].get<double>()) + 1e-3);
    bool logged = false;
    std::string sizing;
    for (const auto& ch : m["model_choices"]) {
        logged = logged || ch["what"] == "lbm.phi";
        if (ch["what"] == "lbm.sizing") sizing = ch["choice"].get<std::string>();
    }
    EXPECT_TRUE(logged) << "the campaign sizing is not among the model choices";
    // The tiny scene is fluidised (a jet), so its density comes from a first DPM pass.
    EXPECT_EQ(sizing, "first DPM pass");
}

// The predicted coverage is the first pass's density inside the hull of the table's points,
// recomputed here from the pass's bins; the DPM stage then measures it with the fitted law. The
// tiny case runs SC arrays in Stokes flow only (its LBM would need d ~ 40 at the bed's Re ~ 300),
// so both are small, and they agree to 0.05: the laws of the pass and of the stage differ, the
// table's hull does not.
TEST_F(PipelineLevels, PredictedCoverageIsTheFirstPassDensityInsideTheHull) {
    ASSERT_EQ(status_, 0);
    const auto m = read_json(run_ / "manifest.json");
    const auto lbm_case = read_json(run_ / "lbm" / "manifest.json")["case"];
    const fs::path pass = run_ / "sizing_pass" / "drag_coverage.csv";
    ASSERT_TRUE(fs::exists(pass));
    const auto phi = lbm_case["phi"].get<std::vector<double>>(), re = lbm_case["re"].get<std::vector<double>>();
    const auto re_limit = lbm_case.contains("re_limit") ? lbm_case["re_limit"].get<std::vector<double>>()
                                                        : std::vector<double>{};
    const double predicted = mlf::predicted_coverage(mlf::force_density_from_csv(pass), phi, re, re_limit);
    ASSERT_TRUE(m["derived"]["lbm_predicted_coverage"].is_number());
    EXPECT_NEAR(m["derived"]["lbm_predicted_coverage"].get<double>(), predicted, 1e-12);
    const double measured = read_json(run_ / "dpm" / "manifest.json")["derived"]["dpm"]["drag_coverage"].get<double>();
    EXPECT_NEAR(measured, predicted, 0.05);
}

TEST_F(PipelineLevels, DpmLoadsTheFittedLaw) {
    ASSERT_EQ(status_, 0);
    const auto d = read_json(run_ / "dpm" / "manifest.json")["derived"]["drag_loaded"];
    const fs::path law_file = run_ / "fit" / "drag_law.toml";
    ASSERT_TRUE(fs::exists(law_file));
    EXPECT_EQ(d["law"].get<std::string>(), "fitted:" + law_file.string());
    const mlf::DragLaw fitted = mlf::make_drag_law("fitted:" + law_file.string());
    ASSERT_FALSE(d["probe"].empty());
    for (const auto& p : d["probe"]) {
        const double phi = p[0].get<double>(), re = p[1].get<double>(), f = p[2].get<double>();
        EXPECT_NEAR(f, fitted.F_d(phi, re), 1e-12 * std::abs(f)) << "phi " << phi << " Re " << re;
    }
}

TEST_F(PipelineLevels, TfmLoadsTheFittedClosures) {
    ASSERT_EQ(status_, 0);
    const auto loaded = read_json(run_ / "tfm" / "manifest.json")["derived"]["closures_loaded"];
    const auto file = mlf::ktgf::read_ktgf_closure_file(run_ / "ktgf" / "closures.toml");
    EXPECT_EQ(loaded["source"].get<std::string>(), (run_ / "ktgf" / "closures.toml").string());
    EXPECT_DOUBLE_EQ(loaded["e"].get<double>(), file.coefficients.e);
    EXPECT_DOUBLE_EQ(loaded["c_p"].get<double>(), file.coefficients.c_p);
    EXPECT_DOUBLE_EQ(loaded["c_mu"].get<double>(), file.coefficients.c_mu);
    EXPECT_DOUBLE_EQ(loaded["c_gamma"].get<double>(), file.coefficients.c_gamma);
    EXPECT_EQ(loaded["viscosity"].get<std::string>(), file.names.viscosity);
    // ... and the fitted restitution is not the default one, so the check above can fail.
    EXPECT_NE(file.coefficients.e, 0.9);
    // The TFM ran on the DPM's scene.
    const auto tfm_case = read_json(run_ / "tfm" / "manifest.json")["case"];
    const auto dpm_case = read_json(run_ / "dpm" / "manifest.json")["case"];
    EXPECT_DOUBLE_EQ(tfm_case["width"].get<double>(), dpm_case["box"][0].get<double>());
    EXPECT_EQ(tfm_case["nz"].get<long>(), dpm_case["cells"][2].get<long>());
    EXPECT_EQ(tfm_case["drag"], dpm_case["drag"]);
    // The standard-closure twin ran too.
    EXPECT_TRUE(fs::exists(run_ / "tfm" / "standard" / "series.csv"));
}

TEST_F(PipelineLevels, ReportNamesEveryFileItShows) {
    ASSERT_EQ(status_, 0);
    const std::string html = read_text(run_ / "report.html");
    const auto shown = read_json(run_ / "manifest.json")["derived"]["report_shows"];
    ASSERT_FALSE(shown.empty());
    bool levels_chart = false, dpm_chart = false;
    for (const auto& f : shown) {
        const std::string name = f.get<std::string>();
        EXPECT_TRUE(fs::exists(run_ / name)) << name;
        EXPECT_NE(html.find(name), std::string::npos) << "report.html does not name " << name;
        levels_chart = levels_chart || name.rfind("levels/levels_bubble_diameter", 0) == 0;
        dpm_chart = dpm_chart || (name.rfind("dpm/", 0) == 0 && name.find(".png") != std::string::npos);
    }
    EXPECT_TRUE(levels_chart) << "no DPM-against-TFM chart in the report";
    EXPECT_TRUE(dpm_chart) << "no DPM chart in the report";
    // The drag coverage: the map among the charts, the number in the findings and in the run's
    // manifest, equal to the dpm stage's own record.
    EXPECT_NE(html.find("dpm/plots/dpm_drag_coverage.png"), std::string::npos);
    const auto stage = read_json(run_ / "dpm" / "manifest.json")["derived"]["dpm"];
    const auto top = read_json(run_ / "manifest.json")["derived"]["dpm"];
    ASSERT_TRUE(stage["drag_coverage"].is_number());
    EXPECT_EQ(top["drag_coverage"], stage["drag_coverage"]);
    EXPECT_NE(html.find(fmt::format("DPM drag coverage: {:.3g}", stage["drag_coverage"].get<double>())),
              std::string::npos);
}

TEST_F(PipelineLevels, UnchangedRerunIsCachedAndADpmChangeRerunsDownstreamOnly) {
    ASSERT_EQ(status_, 0);
    const fs::path run = dir_ / "cache_run";
    fs::copy(run_, run, fs::copy_options::recursive);
    // the copy keeps the hashes: the run folder is not part of any input
    ASSERT_EQ(run_mlf("run " + tiny_case(dir_, "tiny").string() + " --out " + run.string()), 0);
    for (const char* stage : {"lbm", "fit", "dpm", "ktgf", "tfm"}) EXPECT_TRUE(stage_cached(run, stage)) << stage;

    const fs::path changed = tiny_case(dir_, "tiny", R"(end_time = ([0-9.]+) # dpm)", "end_time = 0.061 # dpm");
    ASSERT_EQ(run_mlf("run " + changed.string() + " --out " + run.string()), 0);
    EXPECT_TRUE(stage_cached(run, "lbm"));
    EXPECT_TRUE(stage_cached(run, "fit"));
    EXPECT_FALSE(stage_cached(run, "dpm"));
    EXPECT_FALSE(stage_cached(run, "ktgf"));
    EXPECT_FALSE(stage_cached(run, "tfm"));
}

// Runs mlf in the background, kills it with SIGKILL once `marker` exists (unless `too_late` exists
// already), and returns whether it was killed in time.
bool run_and_kill_when(const std::vector<std::string>& args, const fs::path& marker, const fs::path& too_late) {
    std::vector<std::string> argv_s{std::getenv("MLF_EXE"), "-q"};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) return false;
    posix_spawn_file_actions_destroy(&actions);
    bool killed = false;
    for (int i = 0; i < 6000; ++i) {  // at most 60 s
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) return false;
        if (fs::exists(too_late)) break;
        if (fs::exists(marker)) {
            ::kill(pid, SIGKILL);
            killed = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return killed;
}

TEST_F(PipelineLevels, KilledInTheDpmStageAndResumedGivesTheSameNumbers) {
    ASSERT_EQ(status_, 0);
    const fs::path run = dir_ / "killed_run";
    const fs::path case_file = tiny_case(dir_, "tiny");
    const bool killed = run_and_kill_when({"run", case_file.string(), "--out", run.string()},
                                          run / ".staging" / "dpm" / "checkpoint.h5", run / "ktgf");
    ASSERT_TRUE(killed) << "the run finished before its first DPM checkpoint; the tiny case checkpoints too late";
    EXPECT_FALSE(fs::exists(run / "tfm" / "series.csv"));
    ASSERT_EQ(run_mlf("run " + case_file.string() + " --out " + run.string() + " --resume"), 0);
    EXPECT_TRUE(stage_cached(run, "lbm"));
    EXPECT_TRUE(stage_cached(run, "fit"));
    EXPECT_EQ(read_text(run / "dpm" / "series.csv"), read_text(run_ / "dpm" / "series.csv"));
    EXPECT_EQ(read_text(run / "tfm" / "series.csv"), read_text(run_ / "tfm" / "series.csv"));
    EXPECT_EQ(read_text(run / "ktgf" / "closures.toml"), read_text(run_ / "ktgf" / "closures.toml"));
}

}  // namespace
