#include "workflows/scene_sizing.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/strings.hpp"
#include "workflows/stage_cache.hpp"
#ifdef MLF_HAVE_DPM
#include "dpm/dpm_scene.hpp"
#include "dpm/granular_campaign.hpp"
#endif

namespace mlf {

void add_scene_sizing_schema(TableSpec& t) {
    t.key("lbm_phi_points", ValueType::Integer, "solid fractions of an LBM campaign sized from the DPM scene")
        .default_value(std::int64_t{4})
        .min(1)
        .max(50);
    t.key("lbm_re_points", ValueType::Integer, "finite Reynolds numbers (besides Stokes flow) of such a campaign")
        .default_value(std::int64_t{2})
        .min(0)
        .max(50);
    t.key("lbm_re_max", ValueType::Real,
          "largest Re such a campaign runs (above it the fitted law extrapolates, and the report says so)")
        .default_value(300.0)
        .min(0.0, false)
        .max(2000.0);
    t.key("tfm_scene", ValueType::String,
          "dpm: the TFM takes every scene key it does not set itself from [dpm]; own: only its own keys")
        .default_value(std::string("dpm"))
        .choices({"dpm", "own"});
}

namespace {

bool given(const CaseTable& t, const std::string& key) { return t.has(key) && t.line(key) > 0; }

// Sets `key` of `t` from the other level's scene unless the case file set it, and notes it.
void take_unless_given(CaseTable& t, const std::string& key, CaseValue value, std::vector<std::string>& taken) {
    if (given(t, key)) return;
    t.set(key, std::move(value));
    taken.push_back(key);
}

std::string list_text(const std::vector<double>& v) {
    std::vector<std::string> parts;
    for (double x : v) parts.push_back(fmt::format("{:.4g}", x));
    return "[" + join(parts, ", ") + "]";
}

#ifdef MLF_HAVE_DPM
// The DPM scene for an estimate made before the pipeline runs: a fitted law that an upstream stage
// has not written yet is stood in for by min(Ergun, Wen-Yu), the law the seed paper starts from.
dpm::DpmScene scene_for_estimate(const CaseTable& dpm_table, Manifest& m) {
    CaseTable t = dpm_table;
    const std::string drag = t.string("drag");
    // Inside the run folder the law is an upstream stage's output: whether a previous run left it
    // there must not change the estimate (nor, through it, the LBM stage's cache hash).
    if (drag.rfind("fitted:", 0) == 0 &&
        (!std::filesystem::exists(drag.substr(7)) || is_inside(drag.substr(7), m.run_dir()))) {
        t.set("drag", std::string("ergun_wen_yu_min"));
        m.add_choice("dpm.estimate_law", "ergun_wen_yu_min",
                     "the DPM's law (" + drag + ") is written by an upstream stage of this run, so the a-priori (φ, Re) "
                     "estimate uses min(Ergun, Wen-Yu) for U_mf and the terminal velocity");
    }
    return dpm::dpm_scene_from_case(t);
}

// Values rounded to 3 significant digits: a campaign point is a name a person reads.
double round3(double x) {
    if (x == 0) return 0;
    const double scale = std::pow(10.0, 2 - std::floor(std::log10(std::abs(x))));
    return std::round(x * scale) / scale;
}

void size_lbm_from_dpm(Case& c, Manifest& m) {
    CaseTable& lbm = c.root.mutable_tables().at("lbm");
    const CaseTable& wf = c.root.table("workflow");
    const dpm::PhiReRange range = dpm::estimate_phi_re_range(scene_for_estimate(c.root.table("dpm"), m));
    m.set_derived("dpm_estimated_range", {{"phi_min", range.phi_min}, {"phi_max", range.phi_max},
                                          {"re_min", range.re_min}, {"re_max", range.re_max},
                                          {"u_mf_m_s", range.u_mf}, {"u_terminal_m_s", range.u_terminal}});
    if (!given(lbm, "phi")) {
        // The LBM arrays need φ > 0; below 0.05 the drag is within a few per cent of the
        // single-sphere value, so the dilute end is the lowest φ a campaign resolves cheaply.
        // ... and the densest φ the campaign's array kinds can hold (touching spheres: SC 0.5236,
        // BCC 0.6802, FCC 0.7405; random arrays are generated up to 0.6), with a margin.
        double phi_cap = 0.6;
        for (const auto& kind : lbm.strings("arrays"))
            phi_cap = std::min(phi_cap, kind == "sc" ? 0.5 : kind == "bcc" ? 0.65 : kind == "fcc" ? 0.7 : 0.6);
        const double lo = std::max(0.05, range.phi_min), hi = std::min(phi_cap, range.phi_max);
        if (range.phi_max > phi_cap + 1e-9)
            m.add_warning(fmt::format("lbm: the DPM scene reaches φ ≈ {:.3g}, the campaign's arrays ({}) only {:.3g}; the "
                                      "fitted law is extrapolated in between",
                                      range.phi_max, join(lbm.strings("arrays"), ", "), phi_cap));
        const int n = static_cast<int>(wf.integer("lbm_phi_points"));
        std::vector<double> phi;
        for (int k = 0; k < n; ++k) phi.push_back(round3(n == 1 ? hi : lo + (hi - lo) * k / (n - 1)));
        phi.erase(std::unique(phi.begin(), phi.end()), phi.end());
        lbm.set("phi", phi);
        m.add_choice("lbm.phi", list_text(phi),
                     fmt::format("the DPM scene visits φ ≈ {:.3g}…{:.3g} (a-priori estimate: bed packing, bubbles); the "
                                 "campaign covers [{:.3g}, {:.3g}] with [workflow] lbm_phi_points = {} (capped at φ = {:.3g} "
                                 "for its array kinds); give [lbm] phi to override",
                                 range.phi_min, range.phi_max, lo, hi, n, phi_cap));
    } else {
        m.add_choice("lbm.phi", list_text(lbm.reals("phi")), "as given in [lbm] phi");
    }
    if (!given(lbm, "re")) {
        const double re_cap = wf.real("lbm_re_max");
        const double hi = std::min(range.re_max, re_cap), lo = std::min(std::max(range.re_min, 1.0), hi);
        const int n = static_cast<int>(wf.integer("lbm_re_points"));
        std::vector<double> re{0.0};
        for (int k = 0; k < n; ++k)
            re.push_back(round3(n == 1 ? hi : lo * std::pow(hi / lo, static_cast<double>(k) / (n - 1))));
        re.erase(std::unique(re.begin(), re.end()), re.end());
        lbm.set("re", re);
        std::string reason = fmt::format(
            "the DPM scene's particle Reynolds numbers reach ≈ {:.3g} (U_mf = {:.3g} m/s, inflow and jets); the campaign "
            "runs Stokes flow{}; give [lbm] re to override",
            range.re_max, range.u_mf, n == 0 ? std::string(" only") : fmt::format(" and {} Re values log-spaced in [{:.3g}, {:.3g}]", n, lo, hi));
        const double re_top = *std::max_element(re.begin(), re.end());
        if (range.re_max > re_top) {
            reason += fmt::format("; above Re = {:.3g} the fitted law extrapolates ([workflow] lbm_re_max, lbm_re_points)",
                                  re_top);
            m.add_warning(fmt::format("lbm: the DPM scene may reach Re ≈ {:.3g}, beyond the campaign's Re = {:.3g}; "
                                      "the fitted drag law is extrapolated there",
                                      range.re_max, re_top));
        }
        m.add_choice("lbm.re", list_text(re), reason);
    } else {
        m.add_choice("lbm.re", list_text(lbm.reals("re")), "as given in [lbm] re");
    }
}

// The TFM on the DPM's scene: every [tfm] key the file does not set is taken from [dpm].
void tfm_scene_from_dpm(Case& c, Manifest& m) {
    const CaseTable& d = c.root.table("dpm");
    CaseTable& t = c.root.mutable_tables().at("tfm");
    const auto& species = d.table_list("species");
    if (species.size() != 1)
        throw InputError(fmt::format("{}: [workflow] tfm_scene = \"dpm\" needs one [[dpm.species]] (the TFM has one solids "
                                     "phase), the case has {}; set tfm_scene = \"own\" and give the [tfm] scene",
                                     c.file.string(), species.size()));
    const dpm::DpmScene scene = scene_for_estimate(d, m);
    const auto box = d.reals("box");
    const auto cells = d.integers("cells");
    const CaseTable& sp = species.front();
    const CaseTable& gas = d.table("gas");
    const double v_p = std::numbers::pi / 6.0 * std::pow(sp.real("d"), 3);
    const double bed_height = static_cast<double>(scene.particle_count()) * v_p / (scene.packing * box[0] * box[1]);
    std::vector<std::string> taken;
    auto take = [&](const std::string& key, CaseValue value) { take_unless_given(t, key, std::move(value), taken); };
    take("width", box[0]);
    take("depth", box[1]);
    take("height", box[2]);
    take("nx", cells[0]);
    take("nz", cells[2]);
    take("d", sp.real("d"));
    take("rho_s", sp.real("rho"));
    take("rho_g", gas.real("rho"));
    take("mu_g", gas.real("mu"));
    take("background_velocity", gas.real("background_velocity"));
    take("gas_wall", gas.string("wall"));
    take("drag", d.string("drag"));
    take("bed_height", bed_height);
    take("eps_bed", scene.packing);
    take("end_time", d.real("end_time"));
    // Also with a closure file: the standard-closure twin of the pipeline drops the file and then
    // uses [tfm.ktgf], which should describe the same particles.
    if (t.has_table("ktgf") && !given(t.table("ktgf"), "e")) {
        t.mutable_tables().at("ktgf").set("e", d.table("contact").real("e_n"));
        taken.push_back("ktgf.e");
    }
    if (t.table_list("jets").empty() && !d.table_list("jets").empty()) {
        auto& jets = t.mutable_table_lists()["jets"];
        for (const auto& dj : d.table_list("jets")) {
            CaseTable j;
            j.set_path("tfm.jets");
            for (const char* key : {"x", "width", "velocity", "start", "duration"}) j.set(key, dj.real(key));
            jets.push_back(j);
        }
        taken.push_back("jets");
    }
    if (cells[1] != 1)
        m.add_warning(fmt::format("tfm: the DPM gas grid has {} cells through the depth; the TFM is pseudo-2D (one)",
                                  cells[1]));
    m.add_choice("tfm.scene", "the [dpm] scene",
                 fmt::format("so the levels compare on the same scene, the TFM takes from [dpm]: {} (keys set in [tfm] "
                             "are kept; [workflow] tfm_scene = \"own\" takes none)",
                             taken.empty() ? std::string("nothing (every key is set)") : join(taken, ", ")));
}

// The granular scenes of the KTGF fit use the DPM's particles and contacts for every [ktgf] key
// the case does not set, so the fitted closures describe the material the DPM simulated.
void ktgf_from_dpm(Case& c, Manifest& m) {
    const CaseTable& d = c.root.table("dpm");
    CaseTable& k = c.root.mutable_tables().at("ktgf");
    const auto& species = d.table_list("species");
    if (species.empty()) return;
    const CaseTable& contact = d.table("contact");
    std::vector<std::string> taken;
    auto take = [&](const std::string& key, CaseValue value) { take_unless_given(k, key, std::move(value), taken); };
    take("diameter", species.front().real("d"));
    take("density", species.front().real("rho"));
    take("k_n", contact.real("k_n"));
    take("e_n", contact.real("e_n"));
    take("contact_end", contact.string("contact_end"));
    // The full contact model, so the scenes are frictional (rolling-resistant, Hertzian) when the DPM is.
    for (const char* key : {"normal", "tangential", "rolling", "cohesion"}) take(key, contact.string(key));
    for (const char* key : {"friction", "k_t_ratio", "eta_t_ratio", "rolling_friction", "youngs_modulus",
                            "poisson_ratio", "impact_speed"})
        take(key, contact.real(key));
    m.add_choice("ktgf.material", "the [dpm] particles",
                 fmt::format("the closures are fitted for the material the DPM simulates: from [dpm] the granular scenes "
                             "take {} (keys set in [ktgf] are kept)",
                             taken.empty() ? std::string("nothing (every key is set)") : join(taken, ", ")));
}
#endif

}  // namespace

void size_scenes(Case& c, Manifest& m) {
    if (!c.root.has_table("workflow")) return;
#ifdef MLF_HAVE_DPM
    if (c.root.has_table("dpm") && c.root.has_table("lbm")) size_lbm_from_dpm(c, m);
    if (c.root.has_table("dpm") && c.root.has_table("tfm") && c.root.table("workflow").string("tfm_scene") == "dpm")
        tfm_scene_from_dpm(c, m);
    if (c.root.has_table("dpm") && c.root.has_table("ktgf")) ktgf_from_dpm(c, m);
#endif
}

void check_scene_inputs(const Case& c) {
    const bool derivable = c.root.has_table("workflow") && c.root.has_table("dpm");
    if (c.root.has_table("lbm") && !c.root.table("lbm").has("phi") && !derivable)
        throw InputError(fmt::format("{}: [lbm] needs phi (the solid fractions of the campaign), or a [dpm] table in a "
                                     "[workflow] case from whose scene the pipeline derives them",
                                     c.file.string()));
#ifdef MLF_HAVE_DPM
    // The [ktgf] cross-key checks (the shear scenes' domain) before any stage runs.
    if (c.root.has_table("ktgf")) {
        try {
            dpm::granular_campaign_settings(c.root.table("ktgf"));
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: {}", c.file.string(), e.what()));
        }
    }
#endif
}

void check_visited_range(const Case& c, const std::filesystem::path& dpm_manifest, Manifest& m) {
    if (!c.root.has_table("lbm")) return;
    std::ifstream in(dpm_manifest);
    if (!in) return;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
        return;
    }
    const auto visited = j.value("derived", nlohmann::json::object())
                             .value("dpm", nlohmann::json::object())
                             .value("visited", nlohmann::json::object());
    if (!visited.contains("phi_max") || !visited.contains("re_max")) return;
    const auto phi = c.root.table("lbm").reals("phi");
    const auto re = c.root.table("lbm").reals("re");
    const double phi_hi = *std::max_element(phi.begin(), phi.end());
    const double phi_lo = *std::min_element(phi.begin(), phi.end());
    const double re_hi = *std::max_element(re.begin(), re.end());
    const double v_phi_max = visited["phi_max"].get<double>(), v_re_max = visited["re_max"].get<double>();
    const double v_phi_min = visited.value("phi_min", phi_lo);
    std::vector<std::string> out;
    if (v_phi_max > phi_hi * 1.02) out.push_back(fmt::format("φ up to {:.3g} (table: {:.3g})", v_phi_max, phi_hi));
    if (v_phi_min < phi_lo * 0.98 && v_phi_min > 0.0)
        out.push_back(fmt::format("φ down to {:.3g} (table: {:.3g})", v_phi_min, phi_lo));
    if (v_re_max > re_hi * 1.02) out.push_back(fmt::format("Re up to {:.3g} (table: {:.3g})", v_re_max, re_hi));
    m.set_derived("dpm_visited_range", visited);
    if (out.empty()) {
        m.add_choice("lbm.range_check", "inside",
                     fmt::format("the DPM particles stayed inside the LBM table's range (φ ≤ {:.3g}, Re ≤ {:.3g})",
                                 v_phi_max, v_re_max));
        return;
    }
    m.add_warning("dpm: the particles left the LBM table's range: " + join(out, ", ") +
                  "; the fitted drag law was extrapolated there (widen [lbm] phi/re, or raise [workflow] lbm_re_max)");
    m.add_choice("lbm.range_check", "left the table", join(out, ", "));
}

}  // namespace mlf
