// The drag-impulse coverage of a CFD-DEM run (dpm/drag_coverage.hpp):
//   - constructed impulses in known (φ, Re) against a known table hull give the exact fraction,
//     and land in the bins they belong to;
//   - against a named law the region is its declared validity box;
//   - a short DPM run writes derived.dpm.drag_coverage, equal to the covered share of the
//     impulse in drag_coverage.csv, and drag_coverage_region.csv with the law's region.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "closures/drag_law.hpp"
#include "core/case_file.hpp"
#include "core/csv.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "dpm/dpm_scene.hpp"
#include "dpm/drag_coverage.hpp"

using namespace mlf;
using namespace mlf::dpm;

namespace {

// A fitted law on a square table φ 0.1–0.5 × Re 1–100, joined to BVK.
DragLaw square_fit() {
    drag::FittedLawSpec s;
    s.form = "bvk_like";
    for (const auto& p : drag::form_parameters(drag::BvkLike{})) {
        s.names.emplace_back(p.name);
        s.values.push_back(p.published);
    }
    s.phi_min = 0.1, s.phi_max = 0.5, s.re_min = 1, s.re_max = 100;
    s.span_phi = {0.1, 0.5, 0.5, 0.1};
    s.span_re = {1.0, 1.0, 100.0, 100.0};
    s.outside = "bvk";
    drag::FittedDrag law(s);
    const auto info = law.info();
    return DragLaw(DragVariant{std::move(law)}, ModelInfo{"fitted:square", "", "", "", ""}, info);
}

TEST(DragCoverage, ConstructedImpulsesAgainstAKnownHull) {
    const DragLaw law = square_fit();
    DragCoverage c;
    // Inside: 3 at (0.3, 10), 4 at (0.45, 50), 0.5 on the corner (0.1, 1). Outside: 1 at (0.6, 10),
    // 2 at (0.2, 1000), 1.5 at (0.3, 0.5).
    const std::vector<double> phi = {0.3, 0.45, 0.1, 0.6, 0.2, 0.3}, re = {10, 50, 1, 10, 1000, 0.5},
                              drag = {30, 40, 5, 10, 20, 15};
    c.add_step(law, phi, re, drag, 0.1);  // impulse = drag · 0.1 s
    EXPECT_NEAR(c.total(), 12.0, 1e-12);
    EXPECT_NEAR(c.covered(), 7.5, 1e-12);
    EXPECT_NEAR(c.fraction(), 7.5 / 12.0, 1e-15);
    // Bins: φ = 0.3 → [0.3, 0.325), Re = 10 → log10 Re = 1 → [1, 1.25).
    EXPECT_EQ(DragCoverage::phi_bin(0.3), 12);
    EXPECT_EQ(DragCoverage::re_bin(10.0), 16);
    EXPECT_NEAR(c.bin(12, 16), 3.0, 1e-12);
    EXPECT_NEAR(c.bin(DragCoverage::phi_bin(0.2), DragCoverage::re_bin(1000.0)), 2.0, 1e-12);
    EXPECT_EQ(DragCoverage::re_bin(0.0), 0);                             // at rest: the first bin
    EXPECT_EQ(DragCoverage::re_bin(1e9), DragCoverage::kReBins - 1);    // beyond: the last
    EXPECT_EQ(DragCoverage::phi_bin(0.8), DragCoverage::kPhiBins - 1);
    // The table sums to the total; its covered column to the covered impulse.
    const CsvTable t = c.table();
    double sum = 0, cov = 0;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        sum += std::stod(t.rows[i][t.column_index("impulse")]);
        cov += std::stod(t.rows[i][t.column_index("covered_impulse")]);
    }
    EXPECT_NEAR(sum, 12.0, 1e-9);
    EXPECT_NEAR(cov, 7.5, 1e-9);
    // The region file: four table points and four hull vertices.
    const CsvTable r = DragCoverage::region_table(law);
    EXPECT_EQ(r.rows.size(), 8u);
}

TEST(DragCoverage, NamedLawAgainstItsValidityBox) {
    const DragLaw bvk = make_drag_law("bvk");  // φ 0.1–0.6, Re 0–1000
    DragCoverage c;
    c.add_step(bvk, {0.05, 0.3, 0.6, 0.3}, {10, 10, 1000, 2000}, {1, 2, 3, 4}, 1.0);
    EXPECT_NEAR(c.fraction(), 5.0 / 10.0, 1e-15);
    EXPECT_TRUE(std::isnan(DragCoverage{}.fraction()));
}

TEST(DragCoverage, ShortDpmRunWritesTheKey) {
    Progress::set_enabled(false);
    CaseSchema schema;
    add_dpm_schema(schema);
    const char* text = R"(
[dpm]
box = [0.04, 0.01, 0.12]
cells = [4, 1, 12]
end_time = 0.01
drag = "bvk"
[[dpm.species]]
count = 300
[dpm.contact]
k_n = 2000.0
[dpm.gas]
background_velocity = 1.0
)";
    const DpmScene s = dpm_scene_from_case(parse_case(text, "test.toml", schema).root.table("dpm"));
    const auto root = std::filesystem::temp_directory_path() / ("mlf_test_drag_coverage_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root);
    Manifest m(root);
    run_dpm_scene(s, root, m, false);
    const auto& d = m.json()["derived"]["dpm"];
    ASSERT_TRUE(d.contains("drag_coverage"));
    ASSERT_TRUE(d["drag_coverage"].is_number());
    const double f = d["drag_coverage"].get<double>();
    const CsvTable t = read_csv(root / "drag_coverage.csv");
    const auto imp = t.numbers("impulse", "drag_coverage.csv"), cov = t.numbers("covered_impulse", "drag_coverage.csv");
    double sum = 0, covered = 0;
    for (std::size_t i = 0; i < imp.size(); ++i) sum += imp[i], covered += cov[i];
    ASSERT_GT(sum, 0.0);
    EXPECT_NEAR(f, covered / sum, 1e-9);
    EXPECT_NEAR(d["drag_impulse_Ns"].get<double>(), sum, 1e-9 * sum);
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    EXPECT_NE(d["drag_coverage_against"].get<std::string>().find("bvk"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(root / "drag_coverage_region.csv"));
    std::filesystem::remove_all(root);
}

}  // namespace
