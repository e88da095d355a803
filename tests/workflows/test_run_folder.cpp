// Nothing lost, nothing silent: a run that fails leaves the previous results of its folder byte for
// byte and its own traces in failed/; a pipeline stage that fails damages no cached stage; a busy
// folder is refused naming the pid that holds it; a full disk (a write-failure hook) ends with
// exit 1 naming the file and the reason, no temporary file and no crash; SIGINT stops a run between
// steps with a message, failure.json / stage.json "interrupted" and a checkpoint it resumes from;
// and input defects that once crashed, hung or passed silently exit 2 naming what is wrong.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/interrupt.hpp"
#include "core/run_folder.hpp"
#include "tests/core/scratch_dir.hpp"
#include "tests/workflows/pipeline_run.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using mlf::test::read_json;
using mlf::test::read_text;

struct Result {
    int status;  // exit status, -1 if killed by a signal
    std::string out;
};

// `[ENV] mlf ARGS` with stdout and stderr captured.
Result mlf(const std::string& args, const std::string& env = "") {
    const fs::path out = fs::temp_directory_path() / ("mlf_run_folder_out_" + std::to_string(::getpid()) + ".txt");
    const std::string cmd = env + " " + std::getenv("MLF_EXE") + " " + args + " > " + out.string() + " 2>&1";
    const int raw = std::system(cmd.c_str());
    std::string text = read_text(out);
    fs::remove(out);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text};
}

// Every file under `dir` (but failed/ and the lock) with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string rel = fs::relative(e.path(), dir).string();
        if (!e.is_regular_file() || rel.rfind("failed", 0) == 0 || rel == ".mlf.lock") continue;
        files[rel] = read_text(e.path());
    }
    return files;
}

// The files that differ between two snapshots (added, removed or changed), for a short message.
std::string changed_files(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
    std::string out;
    for (const auto& [name, bytes] : a)
        if (!b.count(name) || b.at(name) != bytes) out += " " + name;
    for (const auto& [name, bytes] : b)
        if (!a.count(name)) out += " +" + name;
    return out;
}

void expect_no_temporary_files(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
}

std::string compare_case(int n_phi, const std::string& extra = "", bool workflow = false) {
    return std::string(workflow ? "[workflow]\nstages = [\"compare\"]\n" : "") +
           "[compare]\nlaws = [\"bvk\", \"ergun\"]\nplots = false\nre = [1.0]\nn_phi = " + std::to_string(n_phi) +
           "\n" + extra;
}

// A small CFD-DEM bed (about 0.3 s of wall time per 0.05 s of bed time).
std::string dpm_case(double end_time, bool workflow, const std::string& gas = "") {
    std::ostringstream s;
    if (workflow) s << "[workflow]\nstages = [\"dpm\"]\nreport = false\n";
    s << "[dpm]\nbox = [0.04, 0.01, 0.12]\ncells = [4, 1, 12]\ndrag = \"bvk\"\nend_time = " << end_time << "\n"
      << "[[dpm.species]]\ndiameter = 2.5e-3\ndensity = 2526.0\nbed_height = 0.03\n"
      << "[dpm.contact]\nk_n = 1e4\ne_n = 0.9\ndt_fraction = 0.1\n[dpm.gas]\nbackground_velocity = 1.0\n" << gas
      << "[dpm.output]\noutput_interval = 0.005\nsnapshot_interval = 0.01\naverage_start = 0.02\ncheckpoint_interval = 0.01\n";
    return s.str();
}

class RunFolderCli : public mlf::test::ScratchDir {
  protected:
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir() / name) << text;
        return dir() / name;
    }
    std::string run_args(const fs::path& case_file, const fs::path& out) const {
        return "-q run " + case_file.string() + " --out " + out.string();
    }
};

// --- nothing lost ------------------------------------------------------------------------------

TEST_F(RunFolderCli, FailedRunLeavesThePreviousResultsByteIdentical) {
    const fs::path out = dir() / "run";
    ASSERT_EQ(mlf(run_args(write("good.toml", compare_case(8)), out)).status, 0);
    const auto before = snapshot(out);
    ASSERT_TRUE(before.count("drag_vs_phi.csv"));
    write("bad.csv", "phi,re,F_d\n0.1,abc,3\n");  // found only at run time
    const auto r = mlf(run_args(write("bad.toml", compare_case(9, "data = \"" + (dir() / "bad.csv").string() + "\"\n")), out));
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("unchanged"), std::string::npos) << r.out;
    EXPECT_EQ(changed_files(before, snapshot(out)), "") << "files the failed run changed";
    const auto failure = read_json(out / "failed" / "failure.json");
    EXPECT_EQ(failure["status"], "failed");
    EXPECT_EQ(failure["exit_status"], 2);
    EXPECT_NE(failure["message"].get<std::string>().find("abc"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "failed" / "run.log"));
    // The next successful run replaces the results and clears the failure.
    ASSERT_EQ(mlf(run_args(write("good2.toml", compare_case(10)), out)).status, 0);
    EXPECT_FALSE(fs::exists(out / "failed"));
    EXPECT_FALSE(fs::exists(out / ".staging"));
    EXPECT_NE(snapshot(out)["drag_vs_phi.csv"], before.at("drag_vs_phi.csv"));
}

TEST_F(RunFolderCli, OutputsOfThePreviousRunThatTheNewOneDoesNotWriteAreRemoved) {
    const fs::path out = dir() / "run";
    ASSERT_EQ(mlf(run_args(write("a.toml", compare_case(8)), out)).status, 0);
    std::ofstream(out / "notes.txt") << "a file of the user's";
    ASSERT_EQ(mlf(run_args(write("b.toml", compare_case(8, "data = \"" + std::string(std::getenv("MLF_SOURCE_DIR")) +
                                                              "/cases/data/example_drag_table.csv\"\n")),
                           out))
                  .status,
              0);
    ASSERT_GT(read_json(out / "manifest.json")["files"].size(), 2u) << "the run with data writes more files";
    ASSERT_EQ(mlf(run_args(write("c.toml", compare_case(8)), out)).status, 0);
    std::vector<std::string> listed;
    const auto manifest = read_json(out / "manifest.json");  // kept: the loop refers into it
    for (const auto& f : manifest["files"]) listed.push_back(f["path"].get<std::string>());
    for (const auto& e : fs::directory_iterator(out)) {
        const std::string name = e.path().filename().string();
        if (name == "manifest.json" || name == "run.log" || name == ".mlf-outputs" || name == "notes.txt") continue;
        EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end()) << name << " is left from the run before";
    }
    EXPECT_TRUE(fs::exists(out / "notes.txt")) << "a file the runs did not write was removed";
}

TEST_F(RunFolderCli, FailedPipelineStageKeepsItsCachedResultAndIsNotMarkedCached) {
    const fs::path out = dir() / "run";
    ASSERT_EQ(mlf(run_args(write("good.toml", compare_case(8, "", true)), out)).status, 0);
    const auto before = snapshot(out);
    write("bad.csv", "phi,re,F_d\n0.1,abc,3\n");
    const fs::path bad = write("bad.toml", compare_case(9, "data = \"" + (dir() / "bad.csv").string() + "\"\n", true));
    const auto r = mlf(run_args(bad, out));
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_EQ(changed_files(before, snapshot(out)), "") << "files the failed run changed";
    EXPECT_EQ(read_json(out / "compare" / "stage.json")["status"], "complete");
    EXPECT_EQ(read_json(out / "failed" / "compare" / "stage.json")["status"], "failed");
    // The same bad case again: the failed stage is not taken for a cached one.
    EXPECT_EQ(mlf(run_args(bad, out)).status, 2);
    // The good case again: the kept result is still current.
    ASSERT_EQ(mlf(run_args(dir() / "good.toml", out)).status, 0);
    EXPECT_TRUE(mlf::test::stage_cached(out, "compare"));
}

#ifdef MLF_HAVE_FITTING
// A stage that completes is moved into place at once (so it stays cached), even when a later
// stage of the same run fails.
TEST_F(RunFolderCli, CompletedStagesOfAFailedPipelineStayCached) {
    const fs::path out = dir() / "run";
    const std::string table = std::string(std::getenv("MLF_SOURCE_DIR")) + "/cases/data/example_drag_table.csv";
    auto pipeline = [&](const std::string& form, const std::string& data) {
        return "[workflow]\n[fit]\ntable = \"" + table + "\"\nform = \"" + form +
               "\"\nfolds = 0\n[compare]\nlaws = [\"bvk\", \"fitted:@fit\"]\nplots = false\nre = [1.0]\nn_phi = 8\n" +
               data;
    };
    ASSERT_EQ(mlf(run_args(write("a.toml", pipeline("bvk_like", "")), out)).status, 0);
    for (const fs::path& m : {out / "manifest.json", out / "fit" / "manifest.json"})
        EXPECT_EQ(read_text(m).find(".staging"), std::string::npos) << m << " names a staging path";
    const std::string compare_before = read_text(out / "compare" / "drag_vs_phi.csv");
    write("bad.csv", "phi,re,F_d\n0.1,abc,3\n");
    const auto r = mlf(run_args(write("b.toml", pipeline("koch_hill_like", "data = \"" + (dir() / "bad.csv").string() + "\"\n")), out));
    ASSERT_EQ(r.status, 2) << r.out;
    EXPECT_EQ(read_text(out / "compare" / "drag_vs_phi.csv"), compare_before);
    EXPECT_NE(read_text(out / "fit" / "drag_law.toml").find("koch_hill_like"), std::string::npos)
        << "the completed fit stage was not kept";
    ASSERT_EQ(mlf(run_args(write("c.toml", pipeline("koch_hill_like", "")), out)).status, 0);
    EXPECT_TRUE(mlf::test::stage_cached(out, "fit"));
    EXPECT_FALSE(mlf::test::stage_cached(out, "compare"));
}
#endif

// --- the lock ----------------------------------------------------------------------------------

TEST_F(RunFolderCli, BusyFolderExitsTwoNamingTheHolder) {
    const fs::path out = dir() / "run";
    const fs::path c = write("a.toml", compare_case(8));
    {
        const mlf::OutputLock held(out);
        const auto r = mlf(run_args(c, out));
        EXPECT_EQ(r.status, 2) << r.out;
        EXPECT_NE(r.out.find("pid " + std::to_string(::getpid())), std::string::npos) << r.out;
        EXPECT_FALSE(fs::exists(out / "manifest.json"));
        EXPECT_THROW(mlf::OutputLock second(out), mlf::InputError);
    }
    EXPECT_FALSE(fs::exists(out / ".mlf.lock")) << "the lock file outlived its holder";
    EXPECT_EQ(mlf(run_args(c, out)).status, 0);
}

TEST_F(RunFolderCli, StaleLockOfADeadProcessIsTakenOver) {
    const fs::path out = dir() / "run";
    fs::create_directories(out);
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);  // a pid that no longer runs
    std::ofstream(out / ".mlf.lock") << child << "\n";
    const auto r = mlf("run " + write("a.toml", compare_case(8)).string() + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("taking over the lock left by process " + std::to_string(child)), std::string::npos) << r.out;
}

// --- write failures ------------------------------------------------------------------------------

// The environment that makes every write fail after `bytes` (ASan, in the sanitize build, must
// accept a library loaded before it).
std::string failing_writes(long bytes) {
    return std::string("ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD=") + MLF_WRITE_FAILURE_PRELOAD +
           " MLF_TEST_FAIL_WRITES_AFTER=" + std::to_string(bytes);
}

TEST_F(RunFolderCli, FullDiskOnTextOutputExitsOneNamingFileAndReason) {
    const fs::path out = dir() / "run";
    const fs::path c = write("a.toml", compare_case(400));
    ASSERT_EQ(mlf(run_args(c, out)).status, 0);
    const auto before = snapshot(out);
    const auto r = mlf(run_args(c, out), failing_writes(4000));
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(out.string()), std::string::npos) << "the message names no path: " << r.out;
    EXPECT_EQ(changed_files(before, snapshot(out)), "") << "files the failed run changed";
    expect_no_temporary_files(out);
}

#ifdef MLF_HAVE_DPM
// HDF5 output (snapshots, checkpoints) on a full disk: once a segfault after failed H5Dclose calls.
TEST_F(RunFolderCli, FullDiskOnHdf5OutputExitsOneWithoutCrashing) {
    const fs::path out = dir() / "run";
    const fs::path c = write("dpm.toml", dpm_case(0.03, false));
    ASSERT_EQ(mlf(run_args(c, out)).status, 0);
    const auto before = snapshot(out);
    long total = 0;  // bytes the run leaves; it writes more (series grow, the manifest is rewritten)
    for (const auto& [name, bytes] : before) total += static_cast<long>(bytes.size());
    for (long budget : {total / 10, total / 2, total * 9 / 10}) {
        const auto r = mlf(run_args(c, out), failing_writes(budget));
        EXPECT_EQ(r.status, 1) << "budget " << budget << ": " << r.out;
        EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
        EXPECT_EQ(changed_files(before, snapshot(out)), "") << "files the failed run changed";
        expect_no_temporary_files(out);
    }
}

// A rerun whose gas time step breaks the Courant limit (a solver failure, exit 3, found after
// snapshots and series have been written) into a folder with a DPM result: once it replaced that
// result's manifest, fields and particles.
TEST_F(RunFolderCli, DpmRunThatFailsInTheSolverLeavesTheEarlierResult) {
    const fs::path out = dir() / "run";
    ASSERT_EQ(mlf(run_args(write("good.toml", dpm_case(0.03, false)), out)).status, 0);
    const auto before = snapshot(out);
    ASSERT_TRUE(before.count("particles.h5") && before.count("fields.xmf"));
    const auto r = mlf(run_args(write("bad.toml", dpm_case(0.03, false,
                                                                 "dt = 0.004\n[[dpm.jets]]\nx = 0.02\nwidth = 0.01\n"
                                                                 "velocity = 10.0\nstart = 0.005\nduration = 0.02\n")), out));
    EXPECT_EQ(r.status, 3) << r.out;
    EXPECT_NE(r.out.find("Courant"), std::string::npos) << r.out;
    EXPECT_EQ(changed_files(before, snapshot(out)), "") << "files the failed run changed";
    EXPECT_EQ(read_json(out / "failed" / "failure.json")["exit_status"], 3);
    EXPECT_TRUE(fs::exists(out / "failed" / "particles.h5")) << "the failed run's output is not kept for a look";
}

// Starts `mlf -q ARGS` with its output in `log`; returns the pid.
pid_t spawn_mlf(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> argv_s{std::getenv("MLF_EXE"), "-q"};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return rc == 0 ? pid : -1;
}

bool wait_for(const fs::path& file, pid_t pid) {
    for (int i = 0; i < 3000; ++i) {  // at most 30 s
        if (fs::exists(file)) return true;
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

TEST_F(RunFolderCli, SigintStopsBetweenStepsRecordsItAndResumes) {
    const fs::path out = dir() / "run";
    const fs::path c = write("dpm.toml", dpm_case(0.12, true));
    const fs::path log = dir() / "log.txt";
    const pid_t pid = spawn_mlf({"run", c.string(), "--out", out.string()}, log);
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for(out / ".staging" / "dpm" / "checkpoint.h5", pid)) << read_text(log);
    // A second run into the same folder meanwhile is refused, naming the first.
    const auto second = mlf("-q run " + c.string() + " --out " + out.string());
    EXPECT_EQ(second.status, 2) << second.out;
    EXPECT_NE(second.out.find("pid " + std::to_string(pid)), std::string::npos) << second.out;
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "the run did not exit by itself after SIGINT";
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const std::string message = read_text(log);
    EXPECT_NE(message.find("interrupted (SIGINT) at dpm: gas step"), std::string::npos) << message;
    EXPECT_NE(message.find("--resume"), std::string::npos) << message;
    EXPECT_EQ(read_json(out / "failed" / "dpm" / "stage.json")["status"], "interrupted");
    const auto failure = read_json(out / "failed" / "failure.json");
    EXPECT_EQ(failure["status"], "interrupted");
    EXPECT_EQ(failure["exit_status"], 130);
    EXPECT_FALSE(fs::exists(out / "dpm")) << "an interrupted stage must not appear as a result";
    // The last checkpoint is whole.
    const auto ckpt = mlf::Hdf5File::open_read(out / "failed" / "dpm" / "checkpoint.h5");
    EXPECT_EQ(ckpt.integer_attribute("/", "format_version"), mlf::kHdf5FormatVersion);
    const auto r = mlf("-q run " + c.string() + " --out " + out.string() + " --resume");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(read_json(out / "dpm" / "manifest.json")["derived"]["dpm"]["resumed"].get<bool>());
    EXPECT_FALSE(fs::exists(out / "failed"));
    EXPECT_EQ(read_json(out / "dpm" / "stage.json")["status"], "complete");
}
#endif

TEST(Interrupt, SignalBecomesAnExceptionWithTheShellsExitStatus) {
    EXPECT_NO_THROW(mlf::check_interrupt("nowhere"));
    mlf::simulate_interrupt(SIGTERM);
    try {
        mlf::check_interrupt("step 3 of 10");
        ADD_FAILURE() << "no exception";
    } catch (const mlf::Interrupted& e) {
        EXPECT_EQ(mlf::exit_status_for(e), 143);
        EXPECT_NE(std::string(e.what()).find("SIGTERM"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("step 3 of 10"), std::string::npos);
    }
    mlf::simulate_interrupt(0);
}

// --- input defects -----------------------------------------------------------------------------

TEST_F(RunFolderCli, EmptyLawListIsRejectedByCheckAndRun) {
    const fs::path c = write("empty.toml", "[compare]\nlaws = []\n");
    for (const std::string& command : std::vector<std::string>{"check", "run --out " + (dir() / "run").string()}) {
        const auto r = mlf(command + " " + c.string());
        EXPECT_EQ(r.status, 2) << command << ": " << r.out;
        EXPECT_NE(r.out.find("empty.toml:2"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("compare.laws"), std::string::npos) << r.out;
    }
    EXPECT_FALSE(fs::exists(dir() / "run"));
}

TEST_F(RunFolderCli, OverlongValuesExitTwoNamingTheKey) {
    const fs::path c = write("long.toml", "[compare]\nlaws = [\"bvk\"]\ndata = \"" + std::string(5000, 'x') + "\"\n");
    auto r = mlf("run " + c.string() + " --out " + (dir() / "run").string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("long.toml:3: 'compare.data'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("4096"), std::string::npos) << r.out;
    // A value too long even to parse (once a hang): named without reading the file as TOML.
    const fs::path huge = write("huge.toml", "[compare]\nlaws = [\"bvk\"]\ndata = \"" + std::string(5 << 20, 'x') + "\"\n");
    const auto t0 = std::chrono::steady_clock::now();
    r = mlf("run " + huge.string() + " --out " + (dir() / "run").string());
    EXPECT_EQ(r.status, 2) << r.out.substr(0, 500);
    EXPECT_NE(r.out.find("huge.toml:3: 'compare.data'"), std::string::npos) << r.out.substr(0, 500);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
    EXPECT_FALSE(fs::exists(dir() / "run"));
}

TEST_F(RunFolderCli, UnknownCommandIsNamed) {
    auto r = mlf("frobnicate");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("unknown command 'frobnicate'"), std::string::npos) << r.out;
    r = mlf("drag evl bvk");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("unknown command 'evl'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("did you mean 'eval'"), std::string::npos) << r.out;
    r = mlf("drag");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("'mlf drag' needs a command: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("eval"), std::string::npos) << r.out;
    r = mlf("--bogus");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("unknown option '--bogus'"), std::string::npos) << r.out;
}

#ifdef MLF_HAVE_DPM
TEST_F(RunFolderCli, ContactWithNegativeStiffnessExitsTwo) {
    const auto r = mlf("dpm contact --kn -1");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("--kn"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
}
#endif

#ifdef MLF_HAVE_FITTING
TEST_F(RunFolderCli, FitWithEqualBoundsExitsTwoNamingTheParameter) {
    const std::string table = std::string(std::getenv("MLF_SOURCE_DIR")) + "/cases/data/example_drag_table.csv";
    const auto r = mlf("fit drag " + table + " --form bvk_like --param a_carman=10:10:10 --out " + (dir() / "law.toml").string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("a_carman"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir() / "law.toml"));
}

// A fitted law that is negative inside its range: exit 2 when it is loaded, naming (phi, Re).
TEST_F(RunFolderCli, NegativeFittedLawExitsTwoAtLoadNamingThePoint) {
    const std::string table = std::string(std::getenv("MLF_SOURCE_DIR")) + "/cases/data/example_drag_table.csv";
    const fs::path law = dir() / "law.toml";
    ASSERT_EQ(mlf("fit drag " + table + " --form bvk_like --folds 0 --out " + law.string()).status, 0);
    std::string text = read_text(law);
    const auto at = text.find("\na_carman = ");
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, text.find('\n', at + 1) - at, "\na_carman = -200");
    std::ofstream(dir() / "negative.toml") << text;
    const auto r = mlf("drag eval fitted:" + (dir() / "negative.toml").string() + " --phi 0.3 --re 10");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("negative.toml: the fitted law gives F_d = -"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(phi = 0.1, Re = 1)"), std::string::npos) << r.out;
}
#endif

}  // namespace
