// Virtual PIV/DIA of a real DPM run: a 40 x 7.5 x 100 mm pseudo-2D bed of 800 spheres of 2.5 mm
// (three diameters deep), settled, then stirred by a 10 mm jet; the particle snapshots every
// 1 ms are the frames of a 1000 frame/s camera. PIV (32 px areas at 0.25 mm/px, 50 % overlap) is
// compared with the DPM's own mean velocity of the front-layer particles of each area
// (piv/interrogation.hpp): the RMS of the difference within 10 % of the RMS speed; the DIA solids
// fraction after calibration with the DPM's within 0.04 RMS.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/case_file.hpp"
#include "core/manifest.hpp"
#include "core/progress.hpp"
#include "dpm/dpm_scene.hpp"
#include "piv/piv_run.hpp"

using namespace mlf;

namespace {
const char* kBed = R"(
[dpm]
box = [0.04, 0.0075, 0.10]
cells = [4, 1, 10]
end_time = 0.14
seed = 2
[[dpm.species]]
count = 800
[dpm.contact]
k_n = 2000.0
[dpm.gas]
background_velocity = 1.0
[[dpm.jets]]
x = 0.02
width = 0.01
velocity = 12.0
start = 0.08
duration = 0.06
[dpm.output]
output_interval = 0.005
snapshot_interval = 0.001
checkpoint_interval = 0
)";
}  // namespace

TEST(PivDpm, VelocityAgainstTheDpmFrontLayer) {
    Progress::set_enabled(false);
    const auto root = std::filesystem::temp_directory_path() / "mlf_test_piv_dpm";
    std::filesystem::remove_all(root);
    CaseSchema schema;
    dpm::add_dpm_schema(schema);
    const dpm::DpmScene s = dpm::dpm_scene_from_case(parse_case(kBed, "bed.toml", schema).root.table("dpm"));
    Manifest m(root);
    dpm::run_dpm_scene(s, root / "dpm", m, false);

    piv::PivOptions o;
    o.from = 0.09;
    o.image_every = 0;
    const piv::PivTotals t = piv::run_piv(root / "dpm", root / "piv", o);
    std::printf("pairs %zu, vectors %zu, compared %zu: RMS error %.4f m/s, RMS DPM speed %.4f m/s; "
                "DIA eps_Br %.3f eps_Sh %.3f RMS eps_s %.4f\n",
                t.pairs, t.vectors, t.compared, t.rms_error, t.rms_reference, t.calibration.eps_bright,
                t.calibration.eps_shaded, t.calibration.rms);
    EXPECT_EQ(t.pairs, 50u);
    EXPECT_GT(t.vectors, t.pairs * 9 * 24 * 95 / 100 / 2);  // the bed fills about half the image
    EXPECT_GT(t.rms_reference, 0.2);                        // the bed moves
    // measured 0.023 m/s = 6.6 % of the RMS speed (0.353 m/s); tolerance 10 %
    EXPECT_LT(t.rms_error, 0.10 * t.rms_reference);
    // DIA after calibration: measured RMS 0.023 in eps_s
    EXPECT_LT(t.calibration.rms, 0.04);
    EXPECT_TRUE(std::filesystem::exists(root / "piv" / "piv.xmf"));
}
