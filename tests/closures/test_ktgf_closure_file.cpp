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

// A complete file (what the fit writes, without meta); `drop` removes the lines that start with it.
std::string complete(const std::string& drop = "") {
    const std::string lines[] = {"[ktgf]", "rdf = \"carnahan_starling\"", "viscosity = \"gidaspow\"",
                                 "conductivity = \"gidaspow\"", "dissipation = \"lun\"", "friction = \"schaeffer\"",
                                 "[ktgf.coefficients]", "e = 0.95", "c_p = 1", "c_mu = 1", "c_lambda = 1", "c_kappa = 1",
                                 "c_gamma = 1", "[ktgf.fitted_for]", "phi_min = 0.1", "phi_max = 0.4",
                                 "diameter = 0.001", "density = 2500", "e = 0.97", "friction = 0.1"};
    std::string s;
    for (const auto& l : lines)
        if (drop.empty() || l.rfind(drop, 0) != 0) s += l + "\n";
    return s;
}

TEST(KtgfClosureFile, CompleteFileReadsWithItsFitRange) {
    const KtgfClosureFile f = parse_ktgf_closure_file(complete(), "fit.toml");
    EXPECT_EQ(f.coefficients.e, 0.95);
    ASSERT_TRUE(f.fitted_for.has_value());
    EXPECT_EQ(f.fitted_for->phi_max, 0.4);
    EXPECT_EQ(f.fitted_for->friction, 0.1);
    // The range is optional: a hand-written closure set has none.
    const std::string without = complete().substr(0, complete().find("[ktgf.fitted_for]"));
    EXPECT_FALSE(parse_ktgf_closure_file(without, "fit.toml").fitted_for.has_value());
}

// A closure file lacking a coefficient, a model name or a table is bad input naming what is
// missing (exit status 2 through InputError), never a silent default.
TEST(KtgfClosureFile, MissingEntriesAreNamed) {
    const std::string coef = error_of(complete("c_kappa"));
    EXPECT_NE(coef.find("[ktgf.coefficients] lacks c_kappa"), std::string::npos) << coef;
    EXPECT_NE(coef.find("fit.toml:7"), std::string::npos) << coef;
    const std::string name = error_of(complete("viscosity"));
    EXPECT_NE(name.find("[ktgf] lacks viscosity"), std::string::npos) << name;
    const std::string table = error_of("[ktgf]\nrdf = \"carnahan_starling\"\nviscosity = \"gidaspow\"\n"
                                       "conductivity = \"gidaspow\"\ndissipation = \"lun\"\nfriction = \"schaeffer\"\n");
    EXPECT_NE(table.find("[ktgf] lacks coefficients"), std::string::npos) << table;
    const std::string range = error_of(complete("density"));
    EXPECT_NE(range.find("[ktgf.fitted_for] lacks density"), std::string::npos) << range;
    EXPECT_NE(error_of("").find("missing table [ktgf]"), std::string::npos);
}

// The chialvo_sundaresan viscosity carries its jamming fraction in the coefficients.
TEST(KtgfClosureFile, ChialvoSundaresanViscosityNeedsItsJammingFraction) {
    std::string text = complete();
    text.replace(text.find("\"gidaspow\""), 10, "\"chialvo_sundaresan\"");
    EXPECT_NE(error_of(text).find("[ktgf.coefficients] lacks phi_c"), std::string::npos) << error_of(text);
    text.replace(text.find("c_gamma = 1\n"), 12, "c_gamma = 1\nphi_c = 0.61\n");
    const KtgfSet set = make_ktgf_set(parse_ktgf_closure_file(text, "fit.toml"));
    ASSERT_TRUE(std::holds_alternative<ShearViscosityChialvoSundaresan>(set.viscosity));
    EXPECT_EQ(std::get<ShearViscosityChialvoSundaresan>(set.viscosity).phi_c, 0.61);
    text.replace(text.find("phi_c = 0.61"), 12, "phi_c = 0.90");
    EXPECT_NE(error_of(text).find("phi_c = 0.9 must lie in (0, 0.74]"), std::string::npos) << error_of(text);
    KtgfClosureFile f = parse_ktgf_closure_file(complete(), "fit.toml");
    f.names.viscosity = "chialvo_sundaresan";
    f.coefficients.phi_c = 0.605;
    EXPECT_EQ(parse_ktgf_closure_file(to_toml(f), "back.toml").coefficients.phi_c, 0.605);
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
