// KTGF closure files: written files read back to the same set; strict reading names file, line, key.
#include <filesystem>

#include <gtest/gtest.h>

#include "closures/ktgf/closure_file.hpp"
#include "core/errors.hpp"

namespace mlf::ktgf {
namespace {

std::string error_of(const std::string& text) {
    try {
        parse_ktgf_closure_file(text, "fit.toml");
    } catch (const InputError& err) {
        return err.what();
    }
    return "";
}

TEST(KtgfClosureFile, RoundTripKeepsNamesAndCoefficients) {
    KtgfClosureFile f;
    f.names.rdf = "ma_ahmadi";
    f.names.dissipation = "jenkins_savage";
    f.coefficients.e = 0.8712345678901234;
    f.coefficients.c_mu = 1.37;
    f.coefficients.c_gamma = 0.91;
    f.slip_production = true;
    f.meta["source"] = "runs/cooling/fit.json";
    const auto path = std::filesystem::temp_directory_path() / "mlf_test_ktgf_closure.toml";
    write_ktgf_closure_file(path, f);
    const KtgfClosureFile g = read_ktgf_closure_file(path);
    std::filesystem::remove(path);
    EXPECT_EQ(g.names.rdf, "ma_ahmadi");
    EXPECT_EQ(g.names.dissipation, "jenkins_savage");
    EXPECT_EQ(g.coefficients.e, f.coefficients.e);  // exact: 17 significant digits
    EXPECT_EQ(g.coefficients.c_mu, 1.37);
    EXPECT_EQ(g.coefficients.c_gamma, 0.91);
    EXPECT_TRUE(g.slip_production);
    EXPECT_EQ(g.meta.at("source"), "runs/cooling/fit.json");
    const KtgfSet set = make_ktgf_set(g);
    EXPECT_TRUE(std::holds_alternative<MaAhmadi>(set.rdf));
    EXPECT_TRUE(set.use_slip_production);
}

TEST(KtgfClosureFile, AbsentKeysKeepDefaults) {
    const KtgfClosureFile f = parse_ktgf_closure_file("[ktgf]\n[ktgf.coefficients]\ne = 0.95\n", "fit.toml");
    EXPECT_EQ(f.coefficients.e, 0.95);
    EXPECT_EQ(f.coefficients.c_p, 1.0);
    EXPECT_EQ(f.names.rdf, "carnahan_starling");
}

TEST(KtgfClosureFile, StrictReadingNamesLineAndKey) {
    const std::string unknown = error_of("[ktgf]\nrdf = \"carnahan_starling\"\n[ktgf.coefficients]\nc_mux = 1.0\n");
    EXPECT_NE(unknown.find("fit.toml:4"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("c_mu"), std::string::npos) << unknown;
    const std::string model = error_of("[ktgf]\nviscosity = \"gidaspov\"\n");
    EXPECT_NE(model.find("fit.toml:2"), std::string::npos) << model;
    EXPECT_NE(model.find("gidaspow"), std::string::npos) << model;
    EXPECT_NE(error_of("[ktgf]\n[ktgf.coefficients]\ne = \"high\"\n").find("must be a number"), std::string::npos);
    EXPECT_NE(error_of("[ktgf]\n[ktgf.coefficients]\ne = 1.5\n").find("(0, 1]"), std::string::npos);
    EXPECT_NE(error_of("[ktgf]\nformat_version = 7\n").find("format_version"), std::string::npos);
    EXPECT_NE(error_of("[drag]\nx = 1\n").find("unknown key 'drag'"), std::string::npos);
    EXPECT_NE(error_of("[ktgf\n").find("fit.toml:1"), std::string::npos);
    EXPECT_THROW(read_ktgf_closure_file("/nonexistent/ktgf.toml"), InputError);
}

}  // namespace
}  // namespace mlf::ktgf
