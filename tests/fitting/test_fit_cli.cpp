// The fit and compare commands end to end through the mlf executable ($MLF_EXE): the --json
// object, the law file used by name, the cases, and exit status 2 with no output for bad input.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct CmdResult {
    int status;
    std::string out;  // stdout
    std::string err;  // stderr
};

std::filesystem::path scratch(const std::string& name, const std::string& text = {}) {
    const auto dir = std::filesystem::temp_directory_path() / ("mlf_test_fit_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    if (!text.empty()) std::ofstream(dir / name) << text;
    return dir / name;
}

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

CmdResult mlf(const std::string& args) {
    const char* exe = std::getenv("MLF_EXE");
    EXPECT_NE(exe, nullptr) << "MLF_EXE is not set (run through ctest)";
    const auto err = scratch("stderr.txt");
    const std::string cmd = std::string(exe) + " -q " + args + " 2>" + err.string();
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, slurp(err)};
}

const std::string kTable = "cases/data/example_drag_table.csv";

TEST(FitCli, JsonObjectAndLawFileUsedByName) {
    const auto law = scratch("law.toml");
    std::filesystem::remove(law);
    const CmdResult r = mlf("fit drag " + kTable + " --form bvk_like --out " + law.string() + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"form", "parameters", "stderr", "rms_rel_error", "max_rel_error", "cv_rms_rel_error",
                            "n_points", "correlation", "reduced_chi2", "aic", "bic"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["form"], "bvk_like");
    EXPECT_EQ(j["n_points"], 36);
    // The table is BVK with 3 % noise and sigma = 3 %: the fit recovers the published a_carman = 10
    // within 3 standard errors and its residual scatter is the noise.
    const double a = j["parameters"]["a_carman"], sa = j["stderr"]["a_carman"];
    EXPECT_LT(std::abs(a - 10.0), 3 * sa);
    EXPECT_NEAR(j["rms_rel_error"].get<double>(), 0.03, 0.012);
    ASSERT_TRUE(std::filesystem::exists(law));
    const CmdResult e = mlf("drag eval fitted:" + law.string() + " --phi 0.3 --re 10 --json");
    ASSERT_EQ(e.status, 0) << e.err;
    const auto ej = nlohmann::json::parse(e.out);
    EXPECT_FALSE(ej["extrapolated"].get<bool>());
    EXPECT_NEAR(ej["F_d"].get<double>(), 8.28, 0.3);  // BVK: 8.28 at (0.3, 10), docs/physics/drag.md §2.12
    const CmdResult x = mlf("drag eval fitted:" + law.string() + " --phi 0.65 --re 10 --json");
    EXPECT_TRUE(nlohmann::json::parse(x.out)["extrapolated"].get<bool>());
}

TEST(FitCli, ExpressionFitFromTheIssue) {
    const auto law = scratch("expr_law.toml");
    const CmdResult r = mlf("fit drag " + kTable +
                      " --expr \"a*10*phi/(1-phi)^2 + b*(1-phi)^2*(1+1.5*sqrt(phi))\" --param a=1 --param b=1:0:10 --json"
                      " --out " + law.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["form"], "expression");
    EXPECT_EQ(j["parameters"].size(), 2u);
    // A Stokes-only form on finite-Re data: the fit must say it does not describe them.
    EXPECT_FALSE(j["warnings"].empty());
    // The expression law file evaluates the expression with the fitted parameters.
    const double a = j["parameters"]["a"], b = j["parameters"]["b"], phi = 0.3;
    const double expected = a * 10 * phi / ((1 - phi) * (1 - phi)) + b * (1 - phi) * (1 - phi) * (1 + 1.5 * std::sqrt(phi));
    const CmdResult e = mlf("drag eval fitted:" + law.string() + " --phi 0.3 --re 10 --json");
    ASSERT_EQ(e.status, 0) << e.err;
    EXPECT_NEAR(nlohmann::json::parse(e.out)["F_d"].get<double>(), expected, 1e-12 * expected);
}

void expect_bad_input(const std::string& args, const std::string& fragment) {
    const auto law = scratch("bad_law.toml");
    std::filesystem::remove(law);
    const CmdResult r = mlf(args + " --out " + law.string());
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << args << "\nstderr: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(law)) << "partial output for: " << args;
}

TEST(FitCli, BadInputsExitWithStatus2) {
    const auto empty = scratch("empty.csv", "phi,re,F_d\n");
    const auto nan = scratch("nan.csv", "phi,re,F_d\n0.1,1,2\n0.2,1,NaN\n0.3,1,7\n");
    const auto neg = scratch("neg.csv", "phi,re,F_d\n0.1,1,2\n-0.2,1,4\n0.3,1,7\n");
    expect_bad_input("fit drag " + empty.string() + " --form bvk_like", "no data rows");
    expect_bad_input("fit drag " + nan.string() + " --form bvk_like", "row 2");
    expect_bad_input("fit drag " + neg.string() + " --form bvk_like", "'phi'");
    expect_bad_input("fit drag " + kTable + " --expr \"a*phi + c*re\" --param a=1", "unknown symbol 'c'");
    expect_bad_input("fit drag " + kTable + " --expr \"a*phi\" --param a", "no initial value");
    expect_bad_input("fit drag " + kTable + " --form bvk_lik", "bvk_like");
    expect_bad_input("fit drag " + kTable + " --form bvk_like --target F_x", "F_x");
    expect_bad_input("fit drag /nonexistent.csv --form bvk_like", "does not exist");
    const CmdResult e = mlf("drag eval fitted:/nonexistent/law.toml --phi 0.3 --re 1");
    EXPECT_EQ(e.status, 2);
    // An outer law that does not exist: on the command line, and in a case file with file:line.
    expect_bad_input("fit drag " + kTable + " --form bvk_like --outside bvx", "bvk");
    const auto c = scratch("bad_outside.toml", "[fit]\ntable = \"" + kTable +
                                                   "\"\nform = \"bvk_like\"\noutside = \"bvx\"\n");
    const CmdResult k = mlf("check " + c.string());
    EXPECT_EQ(k.status, 2) << k.err;
    EXPECT_NE(k.err.find(c.string() + ":4"), std::string::npos) << k.err;
    EXPECT_NE(k.err.find("did you mean"), std::string::npos) << k.err;
    EXPECT_NE(k.err.find("bvk"), std::string::npos) << k.err;
}

TEST(FitCli, CasesRunAndCompareWithData) {
    const auto dir = scratch("fit_case");
    std::filesystem::remove_all(dir);
    const CmdResult c = mlf("check cases/fit_example.toml");
    ASSERT_EQ(c.status, 0) << c.err;
    const CmdResult r = mlf("run cases/fit_example.toml --out " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f : {"drag_law.toml", "fit_report.json", "fit_parameters.md", "fit_residuals.csv"})
        EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
    // Compare against the data, the fitted law of that run among the laws (tables only).
    const auto cmp = scratch("compare");
    std::filesystem::remove_all(cmp);
    const CmdResult k = mlf("drag compare --data " + kTable + " --laws bvk,tenneti,fitted:" + (dir / "drag_law.toml").string() +
                      " --no-plots --out " + cmp.string());
    ASSERT_EQ(k.status, 0) << k.err;
    std::ifstream in(cmp / "deviation_summary.csv");
    std::string line;
    std::getline(in, line);
    std::map<std::string, double> rms;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string law, key, v;
        std::getline(ss, law, ',');
        std::getline(ss, key, ',');
        std::getline(ss, v, ',');
        rms[law] = std::stod(v);
    }
    ASSERT_EQ(rms.size(), 3u);
    // The data are BVK with 3 % noise: BVK deviates by the noise, the fitted law no more than
    // BVK plus a little, Tenneti by the known 20-30 % finite-Re discrepancy (docs/physics/drag.md §2.12).
    EXPECT_NEAR(rms["bvk"], 0.03, 0.012);
    EXPECT_LT(rms["fitted:drag_law"], rms["bvk"] + 0.005);
    EXPECT_GT(rms["tenneti"], 0.10);
    EXPECT_TRUE(std::filesystem::exists(cmp / "deviation_summary.md"));
    // The fitted law's curves carry its 1σ from the parameter covariance: inside the table's hull
    // positive and small (36 points, 3 % noise), beyond the join's band zero; named laws have none.
    std::ifstream curves(cmp / "drag_vs_re.csv");
    std::getline(curves, line);
    EXPECT_NE(line.find("F_d_sigma"), std::string::npos) << line;
    int inside = 0, beyond = 0;
    while (std::getline(curves, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        ASSERT_EQ(f.size(), 7u) << line;
        const double re = std::stod(f[2]), F = std::stod(f[3]);
        if (f[0] == "bvk") EXPECT_EQ(f[6], "nan");
        if (f[0] != "fitted:drag_law" || f[1] != "0.3") continue;
        const double sigma = std::stod(f[6]);
        if (re > 2 && re < 200) {
            EXPECT_GT(sigma, 0.0) << line;
            EXPECT_LT(sigma, 0.05 * F) << line;
            ++inside;
        } else if (re < 0.3) {
            EXPECT_EQ(sigma, 0.0) << line;  // more than half a decade below the table's Re = 1
            ++beyond;
        }
    }
    EXPECT_GT(inside, 10);
    EXPECT_GT(beyond, 3);
    // Bad data for compare: exit 2.
    const auto neg = scratch("neg.csv", "phi,re,F_d\n0.1,1,2\n-0.2,1,4\n");
    EXPECT_EQ(mlf("drag compare --data " + neg.string() + " --laws bvk --no-plots --out " + cmp.string()).status, 2);
}

}  // namespace
