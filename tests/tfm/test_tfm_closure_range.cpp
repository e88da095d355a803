// A fitted closure file records the solids-fraction range and the particles it was fitted for
// ([ktgf.fitted_for], closures/ktgf/closure_file.hpp). The TFM warns, naming both, when the
// scene's particles differ, and once, naming the range and the solids fraction seen, when the bed
// leaves the range (the quickstart's TFM scene: 2.5 mm glass, a bed at ε_s = 0.6, run 20 ms, with
// closures "fitted" over 0.1-0.3 for 1 mm particles). The manifest records the TFM's Θ definition
// and the averaging window of its averages.h5.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "closures/ktgf/closure_file.hpp"
#include "core/case_file.hpp"
#include "core/manifest.hpp"
#include "tfm/tfm_scene.hpp"

namespace mlf::tfm {
namespace {

TEST(TfmClosureRange, WarnsForOtherParticlesAndForSolidsFractionsOutsideTheFit) {
    const auto dir = std::filesystem::temp_directory_path() / "mlf_test_tfm_closure_range";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    ktgf::KtgfClosureFile f;
    f.coefficients.e = 0.9;
    f.fitted_for = ktgf::KtgfFitRange{0.1, 0.3, 1e-3, 2500.0, 0.97, 0.1};
    ktgf::write_ktgf_closure_file(dir / "closures.toml", f);

    std::ifstream in("tests/tfm/quickstart_tfm_scene.toml");
    std::stringstream text;
    text << in.rdbuf();
    std::string c = text.str();
    c = c.substr(0, c.find("[tfm.ktgf]")) + c.substr(c.find("[[tfm.jets]]"));
    c.replace(c.find("end_time = 0.3"), 14, "end_time = 0.02");
    c.replace(c.find("[tfm]\n"), 6, "[tfm]\nclosures = \"" + (dir / "closures.toml").string() + "\"\naverage_start = 0.01\n");
    std::ofstream(dir / "case.toml") << c;
    CaseSchema schema;
    add_tfm_schema(schema);
    const TfmScene sc = tfm_scene_from_case(read_case(dir / "case.toml", schema).root.table("tfm"));
    ASSERT_TRUE(sc.closure_fit.has_value());
    Manifest m(dir / "run");
    run_tfm_scene(sc, dir / "run", m);

    int particles = 0, range = 0;
    for (const auto& w : m.json()["warnings"]) {
        const std::string s = w.get<std::string>();
        if (s.find("fitted for particles of d = 0.001 m") != std::string::npos &&
            s.find("the scene's particles are d = 0.0025 m") != std::string::npos)
            ++particles;
        if (s.find("fitted over solids fractions 0.1-0.3") != std::string::npos && s.find("went up to 0.6") != std::string::npos)
            ++range;
    }
    EXPECT_EQ(particles, 1) << m.json()["warnings"].dump(1);
    EXPECT_EQ(range, 1) << m.json()["warnings"].dump(1);

    const auto& theta = m.json()["derived"]["tfm"]["theta"];
    EXPECT_EQ(theta["time_average"]["window_s"][0].get<double>(), 0.01);
    EXPECT_EQ(theta["time_average"]["window_s"][1].get<double>(), 0.02);
    EXPECT_EQ(theta["time_average"]["samples"].get<long>(), 2);
    EXPECT_TRUE(std::filesystem::exists(dir / "run" / "averages.h5"));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mlf::tfm
