#include "workflows/stages.hpp"

#include "workflows/drag_compare.hpp"
#ifdef MLF_HAVE_LBM
#include "lbm/campaign.hpp"
#endif
#ifdef MLF_HAVE_TFM
#include "tfm/tfm_scene.hpp"
#endif
#ifdef MLF_HAVE_FITTING
#include "fitting/fit_stage.hpp"
#endif
#if defined(MLF_HAVE_DPM) && defined(MLF_HAVE_FITTING)
#include <filesystem>

#include "dpm/granular_campaign.hpp"
#include "fitting/ktgf_fit.hpp"
#include "workflows/plotting.hpp"
#endif

namespace mlf {

namespace {
#if defined(MLF_HAVE_DPM) && defined(MLF_HAVE_FITTING)
// The "ktgf" stage: granular DEM scenes (dpm), the closure fit (fitting), the chart.
void run_ktgf_stage(const CaseTable& t, Manifest& m) {
    const dpm::GranularCampaignSettings s = dpm::granular_campaign_settings(t);
    const dpm::GranularCampaignResult data = dpm::run_granular_campaign(s, m);
    fitting::KtgfFitSettings f;
    f.e_input = s.material.e_n;
    f.e_binary = data.binary_restitution;
    f.diameter = s.material.diameter;
    f.out = s.out;
    fitting::run_ktgf_fit_stage(f, m);
    for (const auto& png : run_plot_script("ktgf_closures.py", {m.run_dir().string()}))
        m.add_file(std::filesystem::relative(png, m.run_dir()).string(), "chart");
    m.save();
}
#endif

std::vector<Stage> register_builtin_stages() {
    std::vector<Stage> stages;
#ifdef MLF_HAVE_LBM
    stages.push_back({"lbm", "LBM drag campaign on fixed sphere arrays -> drag table",
                      [](const Case& c, Manifest& m, const RunOptions& o) {
                          lbm::run_campaign(lbm::campaign_settings_from_case(c.root.table("lbm")), m, o.resume);
                      }});
#endif
#ifdef MLF_HAVE_FITTING
    stages.push_back({"fit", "Ceres fit of a drag law to a drag table",
                      [](const Case& c, Manifest& m, const RunOptions&) {
                          fitting::run_fit_stage(fitting::fit_settings_from_case(c.root.table("fit")), m);
                      }});
#endif
#ifdef MLF_HAVE_TFM
    stages.push_back({"tfm", "two-fluid model with KTGF: a pseudo-2D bed scene (fields, bubble series)",
                      [](const Case& c, Manifest& m, const RunOptions& o) {
                          tfm::run_tfm_scene(tfm::tfm_scene_from_case(c.root.table("tfm")), o.stage_output("tfm"), m);
                      }});
#endif
#if defined(MLF_HAVE_DPM) && defined(MLF_HAVE_FITTING)
    stages.push_back({"ktgf", "granular DEM scenes (homogeneous cooling, Lees-Edwards shear) -> fitted KTGF closures",
                      [](const Case& c, Manifest& m, const RunOptions&) { run_ktgf_stage(c.root.table("ktgf"), m); }});
#endif
    stages.push_back({"compare", "drag-law comparison: tables and charts",
                      [](const Case& c, Manifest& m, const RunOptions& o) {
                          DragCompareSettings s = compare_settings_from_case(c.root.table("compare"));
                          // "fitted:@fit" names the law the [fit] stage of this case writes.
                          if (c.root.has_table("fit"))
                              s.fit_law = (o.stage_output("fit") / c.root.table("fit").string("out")).string();
                          run_drag_compare(s, m);
                      }});
    return stages;
}
}  // namespace

const std::vector<Stage>& builtin_stages() {
    static const std::vector<Stage> stages = register_builtin_stages();
    return stages;
}

}  // namespace mlf
