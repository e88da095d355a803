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

// One name per physical quantity: the old names are refused by `check` and `run` alike, each
// naming file, line and the key that replaced it.
TEST(Cli, RenamedKeysExitTwoNamingTheirSuccessor) {
    const fs::path dir = temp_dir("renamed");
    const fs::path case_file = dir / "old.toml";
    std::ofstream(case_file) << "[lbm]\nphi = [0.1]\nd = [16]\nrho_gas = 1.2\n"
                                "[dpm]\n[[dpm.species]]\nd = 1e-3\nrho = 2500.0\nbed_height = 0.01\n"
                                "[dpm.gas]\nmu = 1.8e-5\nwall = \"no_slip\"\n"
                                "[tfm]\nrho_s = 2500.0\neps_bed = 0.6\nmu_g = 1.8e-5\n";
    for (const char* command : {"check ", "run "}) {
        const fs::path out = dir / "out";
        const auto r = run(command + case_file.string() + (std::string(command) == "run " ? " --out " + out.string() : ""));
        EXPECT_EQ(r.status, 2) << r.out;
        for (const char* expected : {"old.toml:3: 'lbm.d': [lbm] d was renamed to [lbm] cells_per_diameter",
                                     "old.toml:4: 'lbm.rho_gas': [lbm] rho_gas was renamed to [lbm] gas_density",
                                     "old.toml:7: 'dpm.species[0].d': [dpm.species] d was renamed to [dpm.species] diameter",
                                     "old.toml:8: 'dpm.species[0].rho': [dpm.species] rho was renamed to [dpm.species] density",
                                     "old.toml:11: 'dpm.gas.mu': [dpm.gas] mu was renamed to [dpm.gas] gas_viscosity",
                                     "old.toml:12: 'dpm.gas.wall': [dpm.gas] wall was renamed to [dpm.gas] gas_wall",
                                     "old.toml:14: 'tfm.rho_s': [tfm] rho_s was renamed to [tfm] density",
                                     "old.toml:15: 'tfm.eps_bed': [tfm] eps_bed was renamed to [tfm] packing",
                                     "old.toml:16: 'tfm.mu_g': [tfm] mu_g was renamed to [tfm] gas_viscosity"})
            EXPECT_NE(r.out.find(expected), std::string::npos) << command << ": " << expected << "\n" << r.out;
        EXPECT_FALSE(fs::exists(out));
    }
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
