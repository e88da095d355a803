// The mlf executable as a user meets it: exit statuses 0/2, messages that name the problem, and
// nothing written when the input is bad.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Result {
    int status;
    std::string out;
};

Result run(const std::string& args) {
    const char* exe = std::getenv("MLF_EXE");
    EXPECT_NE(exe, nullptr) << "MLF_EXE not set (run through ctest)";
    const fs::path out_file = fs::temp_directory_path() / ("mlf_cli_test_" + std::to_string(::getpid()) + ".txt");
    const std::string cmd = std::string(exe) + " " + args + " > " + out_file.string() + " 2>&1";
    const int raw = std::system(cmd.c_str());
    std::ifstream in(out_file);
    std::stringstream ss;
    ss << in.rdbuf();
    fs::remove(out_file);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
}

fs::path temp_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("mlf_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

TEST(Cli, DragEvalJsonHasTheKeys) {
    const auto r = run("drag eval tenneti --phi 0.2 --re 10 --json");
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"law", "phi", "re", "F_d", "F_t", "extrapolated"}) EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_NEAR(j["F_d"].get<double>(), 5.13, 0.005);  // docs/physics/drag.md §2.12
    EXPECT_NEAR(j["F_t"].get<double>(), 5.13 / 0.8, 0.01);
    EXPECT_FALSE(j["extrapolated"].get<bool>());
}

TEST(Cli, DragEvalFlagsExtrapolation) {
    const auto r = run("drag eval tenneti --phi 0.6 --re 10 --json");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["extrapolated"].get<bool>());
}

TEST(Cli, BadDragArgumentsExitTwo) {
    auto r = run("drag eval bvk --phi 1.2 --re 1");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("phi"), std::string::npos) << r.out;
    r = run("drag eval bvk --phi 0.3 --re -4");
    EXPECT_EQ(r.status, 2);
    r = run("drag eval tennetti --phi 0.3 --re 1");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("did you mean 'tenneti'"), std::string::npos) << r.out;
    r = run("drag eval bvk --phi abc --re 1");
    EXPECT_EQ(r.status, 2);
}

TEST(Cli, MisspeltCaseKeyExitsTwoAndWritesNothing) {
    const fs::path dir = temp_dir("badcase");
    const fs::path case_file = dir / "bad.toml";
    std::ofstream(case_file) << "[compare]\nlaws = [\"bvk\"]\nphi_mni = 0.1\n";
    const fs::path out = dir / "out";
    const auto r = run("run " + case_file.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("bad.toml:3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("did you mean 'phi_min'"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << "a run with bad input must write nothing";
    const auto c = run("check " + case_file.string());
    EXPECT_EQ(c.status, 2) << c.out;
    fs::remove_all(dir);
}

TEST(Cli, CheckPrintsTheResolvedCase) {
    const fs::path dir = temp_dir("check");
    const fs::path case_file = dir / "ok.toml";
    std::ofstream(case_file) << "[compare]\nlaws = [\"bvk\", \"ergun\"]\n";
    const auto r = run("check " + case_file.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("n_phi = 128"), std::string::npos) << r.out;  // a default, filled in
    EXPECT_FALSE(fs::exists(dir / "runs"));
    fs::remove_all(dir);
}

TEST(Cli, CompareWritesTablesAndManifest) {
    const fs::path dir = temp_dir("compare");
    const auto r = run("drag compare --laws bvk,ergun --re 1,100 --no-plots --out " + (dir / "cmp").string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(fs::exists(dir / "cmp" / "drag_vs_phi.csv"));
    EXPECT_TRUE(fs::exists(dir / "cmp" / "drag_vs_re.csv"));
    std::ifstream in(dir / "cmp" / "manifest.json");
    const auto m = nlohmann::json::parse(in);
    EXPECT_EQ(m["files"].size(), 2u);
    EXPECT_TRUE(m.contains("git_revision"));
    // No temporary files left behind.
    for (const auto& e : fs::directory_iterator(dir / "cmp"))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
    fs::remove_all(dir);
}

TEST(Cli, UnknownLawInCompareExitsTwoBeforeWriting) {
    const fs::path dir = temp_dir("compare_bad");
    const auto r = run("drag compare --laws bvk,ergunn --out " + (dir / "cmp").string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_FALSE(fs::exists(dir / "cmp"));
    fs::remove_all(dir);
}

}  // namespace
