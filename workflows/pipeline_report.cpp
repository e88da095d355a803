#include "workflows/pipeline_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/strings.hpp"
#include "workflows/plotting.hpp"
#include "workflows/report.hpp"
#include "workflows/stages.hpp"

namespace mlf {

namespace {

bool is_small_table(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string line;
    int lines = 0;
    while (std::getline(in, line) && lines <= 41) ++lines;
    return lines <= 41;
}

// core/csv has no quoting: a comma inside a reason becomes a semicolon.
std::string csv_cell(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), ',', ';');
    return text;
}

// model_choices.csv: every decision the program took for the user, with its reason.
std::filesystem::path write_model_choices(Manifest& manifest) {
    std::string text = "what,choice,reason\n";
    for (const auto& ch : manifest.json()["model_choices"])
        text += csv_cell(ch["what"].get<std::string>()) + "," + csv_cell(ch["choice"].get<std::string>()) + "," +
                csv_cell(ch["reason"].get<std::string>()) + "\n";
    const auto file = manifest.path("model_choices.csv");
    write_file_atomic(file, text);
    manifest.add_file("model_choices.csv", "the model choices the program made, with their reasons");
    return file;
}

// What to read from each chart, by file name (a prefix of the stem).
std::string chart_caption(const std::filesystem::path& png) {
    static const std::vector<std::pair<std::string, std::string>> captions{
        {"lbm_error_cost", "LBM error against cost: each curve one boundary and collision model; the lower left is the best buy."},
        {"lbm_stability", "LBM stability map in (tau, Re): where BGK and TRT stay stable; failed points mark the limits."},
        {"fit_band", "The fitted drag law over the LBM points with its uncertainty band: points outside the band are misfits; "
                     "the faint parts of a curve lie outside the table's hull (extrapolated)."},
        {"deviation_map", "Deviation of each law from the fitted one in (phi, Re): the colour says by how much the classic "
                          "laws differ where the bed's drag lies."},
        {"speed_accuracy", "Cost of each drag law against its deviation from the LBM data."},
        {"fig2_drag", "Drag against solids fraction at Re = 1 in the convention of the reference figure: the LBM points and "
                      "every law; their spread is the model uncertainty."},
        {"drag_vs_phi", "Drag against solids fraction at fixed Re: the LBM points against every law."},
        {"drag_vs_re", "Drag against Re at fixed solids fraction: the LBM points against every law."},
        {"dpm_series", "DPM time series: the pressure drop should reach the bed weight per area once the bed is fluidised; "
                       "the bed height and the bubble's own diameter (the jet channel cut off) follow the jet."},
        {"dpm_bubble_snapshots", "DPM porosity at the snapshot times, particles on top: the bubble and the jet channel below it."},
        {"dpm_time_averaged", "DPM time averages over the averaging window: solids fraction and granular temperature "
                              "(ensemble and single-particle), each on its own colour scale."},
        {"dpm_drag_coverage", "Where the DPM's drag impulse lies in (phi, log10 Re), against the region the drag law was built on: "
                              "impulse outside it used an extrapolated law."},
        {"ktgf_groups", "KTGF fit: the DEM measurements of pressure, viscosity and dissipation against the closures with the "
                        "fitted prefactors; a prefactor far from 1 means the standard closure misses the material."},
        {"ktgf_cooling", "Homogeneous cooling: the DEM's granular temperature against Haff's law with the fitted effective "
                         "restitution."},
        {"levels_bubble_diameter", "The bubble's own equivalent diameter against the time after the jet opens: the DPM seeds "
                                   "(their spread is the DPM's uncertainty) against the TFM with fitted and standard closures."},
        {"levels_pressure_drop", "Pressure drop against the time after the jet opens at every level; a negative value is "
                                 "non-physical."},
        {"levels_time_averaged_maps", "Time-averaged solids fraction and granular temperature over the same window at every "
                                      "level, each panel on its own colour scale (read the colour bars)."},
        {"levels_bubble_shape", "Porosity at the same times after the jet opens: the bubble's shape and the jet channel at each level."},
        {"levels_speed_accuracy", "Wall time of each level against its deviation from the level below it."},
        {"levels_error_grid", "Error of each TFM metric against the DPM, per grid and closure set: which of grid and closures "
                              "is responsible for a miss."}};
    const std::string stem = png.stem().string();
    for (const auto& [prefix, text] : captions)
        if (stem.rfind(prefix, 0) == 0) return text;
    return "";
}

ReportSection stage_section(const StageOutcome& o, const std::filesystem::path& dir) {
    ReportSection section{"Stage " + o.stage, {}, {}, {}};
    for (const auto& stage : builtin_stages())
        if (stage.table == o.stage) section.text = stage.description;
    std::vector<std::filesystem::path> files;
    if (std::filesystem::exists(dir))
        for (auto it = std::filesystem::recursive_directory_iterator(dir); it != std::filesystem::recursive_directory_iterator(); ++it) {
            // the ensemble runs of the levels stage are read through levels.json, not shown one by one
            if (it->is_directory() && o.stage == "levels") it.disable_recursion_pending();
            if (it->is_regular_file()) files.push_back(it->path());
        }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        if (f.filename().string().front() == '.') continue;
        if (f.extension() == ".png") section.images.push_back(f), section.captions.push_back(chart_caption(f));
        else if (f.extension() == ".csv" && is_small_table(f) && f.filename() != "levels_table.csv") section.csv_tables.push_back(f);
    }
    return section;
}

// The DPM against the TFM on the same scene, fitted against standard closures, speed against
// accuracy across levels; needs at least one of the dpm and tfm stages.
void add_level_charts(Manifest& manifest, ReportSection& section) {
    const auto dir = manifest.path("levels");
    try {
        for (const auto& png : run_plot_script("levels_compare.py", {manifest.run_dir().string(), dir.string()})) {
            section.images.push_back(png);
            section.captions.push_back(chart_caption(png));
            manifest.add_file(std::filesystem::relative(png, manifest.run_dir()).string(), "level comparison chart");
        }
    } catch (const std::exception& e) {
        manifest.add_warning(std::string("report: the level comparison charts could not be drawn: ") + e.what());
    }
    if (std::filesystem::exists(dir / "levels_summary.csv")) {
        section.csv_tables.push_back(dir / "levels_summary.csv");
        manifest.add_file("levels/levels_summary.csv", "level comparison: one row per level and quantity");
    }
    if (std::filesystem::exists(dir / "levels_notes.txt")) {
        std::ifstream in(dir / "levels_notes.txt");
        std::string line;
        while (std::getline(in, line)) section.text += "\nnot shown: " + line;
    }
}

nlohmann::json stage_json(const Manifest& manifest, const std::string& stage) {
    std::ifstream in(manifest.run_dir() / stage / "manifest.json");
    if (!in) return nlohmann::json::object();
    auto j = nlohmann::json::parse(in, nullptr, false);
    return j.is_discarded() ? nlohmann::json::object() : j;
}

const nlohmann::json& at_path(const nlohmann::json& j, std::initializer_list<const char*> keys) {
    static const nlohmann::json null;
    const nlohmann::json* p = &j;
    for (const char* k : keys) {
        if (!p->is_object() || !p->contains(k)) return null;
        p = &(*p)[k];
    }
    return *p;
}

std::string num(const nlohmann::json& v, double scale = 1.0, const char* f = "{:.3g}") {
    return v.is_number() && std::isfinite(v.get<double>()) ? fmt::format(fmt::runtime(f), v.get<double>() * scale)
                                                           : std::string("n/a");
}

// Smallest value of a column of a series.csv (NaN when absent).
double column_min(const std::filesystem::path& csv, const std::string& column) {
    if (!std::filesystem::exists(csv)) return std::numeric_limits<double>::quiet_NaN();
    try {
        const CsvTable t = read_csv(csv);
        if (!t.has_column(column)) return std::numeric_limits<double>::quiet_NaN();
        const auto v = t.numbers(column, csv.string());
        return v.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::min_element(v.begin(), v.end());
    } catch (const std::exception&) {
        return std::numeric_limits<double>::quiet_NaN();
    }
}

double column_max(const std::filesystem::path& csv, const std::string& column) {
    if (!std::filesystem::exists(csv)) return std::numeric_limits<double>::quiet_NaN();
    try {
        const CsvTable t = read_csv(csv);
        if (!t.has_column(column)) return std::numeric_limits<double>::quiet_NaN();
        const auto v = t.numbers(column, csv.string());
        return v.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::max_element(v.begin(), v.end());
    } catch (const std::exception&) {
        return std::numeric_limits<double>::quiet_NaN();
    }
}

std::string slurp(const std::filesystem::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Findings first: the scene, each level's headline numbers, the verdict, the wall times, the anomalies.
ReportSection findings_section(const Case& c, const std::vector<StageOutcome>& outcomes, const Manifest& manifest) {
    ReportSection section{"Findings", {}, {}, {}};
    std::string& t = section.text;
    const auto& derived = manifest.json()["derived"];
    const nlohmann::json dpm = stage_json(manifest, "dpm"), tfm = stage_json(manifest, "tfm"), lbm = stage_json(manifest, "lbm"),
                         fit = stage_json(manifest, "fit"), ktgf = stage_json(manifest, "ktgf");
    auto ran = [&](const std::string& s) {
        return std::any_of(outcomes.begin(), outcomes.end(), [&](const StageOutcome& o) { return o.stage == s; });
    };
    // The scene in one line.
    if (c.root.has_table("dpm")) {
        const CaseTable& d = c.root.table("dpm");
        const auto box = d.reals("box");
        std::string particles = "particles";
        if (!d.table_list("species").empty()) {
            const CaseTable& sp = d.table_list("species").front();
            particles = fmt::format("{} spheres of {:.3g} mm, {:.0f} kg/m³", num(at_path(dpm, {"derived", "dpm", "particles"}), 1.0, "{:.0f}"),
                                    1e3 * sp.real("d"), sp.real("rho"));
        }
        std::string jets;
        for (const auto& j : d.table_list("jets"))
            jets += fmt::format("{}a {:.3g} mm jet of {:.3g} m/s for {:.3g} s", jets.empty() ? "" : "; ", 1e3 * j.real("width"),
                                j.real("velocity"), std::min(j.real("duration"), d.real("end_time")));
        const auto& op = at_path(dpm, {"derived", "dpm", "jet_opening"});
        const std::string opening = op.is_object() ? fmt::format(", opening {} at t = {} s", op.value("rule", "") == "settled" ? "once the bed settled" : "at its fixed start",
                                                                 num(op["time_s"], 1.0, "{:.3g}"))
                                                   : std::string();
        t += fmt::format("Scene: {} in a {:.3g} x {:.3g} x {:.3g} mm bed ({} x {} x {} gas cells), gas {:.3g} kg/m³, {:.3g} Pa s at "
                         "{:.3g} m/s; {}{}; {:.3g} s simulated after the jet opens.\n",
                         particles, 1e3 * box[0], 1e3 * box[1], 1e3 * box[2], d.integers("cells")[0], d.integers("cells")[1],
                         d.integers("cells")[2], d.table("gas").real("rho"), d.table("gas").real("mu"),
                         d.table("gas").real("background_velocity"), jets.empty() ? "no jet" : jets, opening, d.real("end_time"));
    }
    // Each level's headline numbers.
    if (ran("lbm"))
        t += fmt::format("LBM: {} drag points (lbm/manifest.json derived.lbm_campaign).\n",
                         num(at_path(lbm, {"derived", "lbm_campaign", "points"}), 1.0, "{:.0f}"));
    if (ran("fit"))
        t += fmt::format("Fit: RMS relative error {} % over {} points, reduced chi² {} (fit/manifest.json derived.fit).\n",
                         num(at_path(fit, {"derived", "fit", "rms_rel_error"}), 100.0), num(at_path(fit, {"derived", "fit", "n_points"}), 1.0, "{:.0f}"),
                         num(at_path(fit, {"derived", "fit", "reduced_chi2"})));
    if (derived.contains("dpm") && derived["dpm"].contains("drag_coverage")) {
        const auto& d = derived["dpm"];
        t += d["drag_coverage"].is_number()
                 ? fmt::format("DPM drag coverage: {:.3g} of the drag impulse |F_drag| dt lies inside {} "
                               "(derived.dpm.drag_coverage; the map is in Stage dpm, dpm_drag_coverage.png).\n",
                               d["drag_coverage"].get<double>(), d.value("drag_coverage_against", std::string("the drag law's region")))
                 : std::string("DPM drag coverage: no drag acted in the run.\n");
    }
    if (ran("dpm"))
        t += fmt::format("DPM: largest bubble {} mm (its own equivalent diameter, over the run), mean pressure drop {} Pa against a bed weight of {} Pa per area, "
                         "{} particle steps/s.\n",
                         num(column_max(manifest.run_dir() / "dpm" / "series.csv", "d_b_m"), 1e3),
                         num(at_path(dpm, {"derived", "dpm", "mean_pressure_drop_Pa"}), 1.0, "{:.0f}"),
                         num(at_path(dpm, {"derived", "dpm", "bed_weight_per_area_Pa"}), 1.0, "{:.0f}"),
                         num(at_path(dpm, {"derived", "dpm", "particle_steps_per_s"})));
    if (ran("ktgf"))
        t += fmt::format("KTGF: effective restitution e = {} ± {} for a contact restitution of {}; prefactors c_p {}, c_mu {}, "
                         "c_gamma {}.\n",
                         num(at_path(ktgf, {"derived", "ktgf_e_eff"}), 1.0, "{:.4g}"), num(at_path(ktgf, {"derived", "ktgf_e_eff_stderr"}), 1.0, "{:.2g}"),
                         c.root.has_table("ktgf") && c.root.table("ktgf").has("e_n") ? fmt::format("{:.3g}", c.root.table("ktgf").real("e_n")) : "n/a",
                         num(at_path(ktgf, {"derived", "ktgf_c_p"})), num(at_path(ktgf, {"derived", "ktgf_c_mu"})),
                         num(at_path(ktgf, {"derived", "ktgf_c_gamma"})));
    if (ran("tfm")) {
        for (const char* key : {"tfm", "tfm_standard"}) {
            const auto& r = at_path(tfm, {"derived", key});
            if (!r.is_object()) continue;
            const auto series = manifest.run_dir() / "tfm" / (std::string(key) == "tfm" ? "" : "standard") / "series.csv";
            t += fmt::format("TFM{}: largest bubble {} mm, lowest pressure drop {} Pa, {} steps (smallest dt {} s), {} s wall.\n",
                             std::string(key) == "tfm" ? (c.root.table("tfm").has("closures") ? " (fitted closures)" : "") : " (standard closures)",
                             num(column_max(series, "d_b_m"), 1e3), num(column_min(series, "dp_Pa"), 1.0, "{:.0f}"),
                             num(r.value("steps", nlohmann::json()), 1.0, "{:.0f}"),
                             num(r.value("dt_min_s", nlohmann::json())), num(r.value("wall_s", nlohmann::json())));
        }
    }
    // The verdict.
    const auto levels_json = manifest.run_dir() / "levels" / "levels.json";
    if (ran("levels") && std::filesystem::exists(levels_json)) {
        auto lj = nlohmann::json::parse(slurp(levels_json), nullptr, false);
        if (lj.is_object()) {
            t += "Verdict: " + lj["verdict"].value("text", std::string()) + "\n";
            for (const auto& line : lj["verdict"].value("per_metric", nlohmann::json::array())) t += "- " + line.get<std::string>() + "\n";
            t += fmt::format("The table: every metric at both levels (time from the jet opening; {}; averaging window {} to {} s). "
                             "DPM: mean ± spread over seeds {}; TFM: value on the DPM's grid ± its grid uncertainty (Richardson "
                             "over the grids {}).\n",
                             lj.value("times_rule", std::string()), num(lj["averaging_window_s"][0]), num(lj["averaging_window_s"][1]),
                             lj["dpm"]["seeds"].dump(), lj["tfm_grids"].dump());
            section.csv_tables.push_back(manifest.run_dir() / "levels" / "levels_table.csv");
        }
    }
    // Wall time per stage and in total.
    double total = 0;
    std::vector<std::string> walls;
    for (const auto& o : outcomes) {
        const auto own = at_path(stage_json(manifest, o.stage), {"wall_times_s", o.stage.c_str()});
        const double w = o.cached && own.is_number() ? own.get<double>() : o.wall_s;
        total += o.cached ? 0.0 : o.wall_s;
        walls.push_back(fmt::format("{} {:.1f} s{}", o.stage, w, o.cached ? " (cached)" : ""));
    }
    if (derived.contains("lbm_sizing_pass"))
        walls.insert(walls.begin(), fmt::format("sizing pass {:.1f} s", derived["lbm_sizing_pass"].value("wall_s", 0.0)));
    t += fmt::format("Wall time: {}; {:.1f} s in the stages of this run.\n", join(walls, ", "), total);
    // Anomalies.
    std::vector<std::string> anomalies;
    for (const auto& w : manifest.json()["warnings"]) {
        const std::string text = w.get<std::string>();
        if (text.find("extrapolat") != std::string::npos || text.find("range") != std::string::npos)
            anomalies.push_back(text);
    }
    const auto tfm_dir = manifest.run_dir() / "tfm";
    if (std::filesystem::exists(tfm_dir / "standard" / "series.csv")) {
        const auto a = read_csv(tfm_dir / "series.csv"), b = read_csv(tfm_dir / "standard" / "series.csv");
        if (a.has_column("d_b_m") && b.has_column("d_b_m") && a.numbers("d_b_m") == b.numbers("d_b_m") &&
            a.numbers("dp_Pa") == b.numbers("dp_Pa"))
            anomalies.push_back("the TFM with the fitted closures gives the same bubble and pressure drop to every printed digit "
                                "as with the standard ones: the fit changed nothing that matters here");
    }
    for (const auto& [name, file] : std::vector<std::pair<std::string, std::filesystem::path>>{
             {"TFM", tfm_dir / "series.csv"}, {"TFM (standard)", tfm_dir / "standard" / "series.csv"},
             {"DPM", manifest.run_dir() / "dpm" / "series.csv"}}) {
        // below zero by more than 1 % of the bed weight (a poured DPM bed starts at -0.5 Pa of gas head noise)
        const double lo = column_min(file, "dp_Pa");
        const double weight = at_path(dpm, {"derived", "dpm", "bed_weight_per_area_Pa"}).is_number()
                                  ? at_path(dpm, {"derived", "dpm", "bed_weight_per_area_Pa"}).get<double>() : 0.0;
        if (std::isfinite(lo) && lo < -0.01 * weight)
            anomalies.push_back(fmt::format("{}: the pressure drop falls to {:.0f} Pa, non-physical ({})", name, lo,
                                            std::filesystem::relative(file, manifest.run_dir()).string()));
    }
    // Closures used outside the solids fractions they were fitted over (the KTGF scenes' fractions).
    if (ran("ktgf") && ran("tfm") && c.root.table("tfm").has("closures")) {
        double phi_fit = 0;
        for (const char* key : {"shear_fractions", "cooling_fractions"})
            for (const auto& x : at_path(ktgf, {"case", key}))
                if (x.is_number()) phi_fit = std::max(phi_fit, x.get<double>());
        const double phi_bed = c.root.table("tfm").has("eps_bed") ? c.root.table("tfm").real("eps_bed") : 0.0;
        if (phi_fit > 0 && phi_bed > phi_fit + 1e-9)
            anomalies.push_back(fmt::format("the KTGF closures were fitted over solids fractions up to {:.2g} ([ktgf] shear_fractions, "
                                            "cooling_fractions); the TFM's bed is at {:.2g}, so the fitted prefactors are used "
                                            "outside their range in the dense bed",
                                            phi_fit, phi_bed));
    }
    if (anomalies.empty()) t += "Anomalies: none found (extrapolation, fitted = standard, negative pressure drop, closures outside their range).\n";
    for (const auto& a : anomalies) t += "Anomaly: " + a + "\n";
    return section;
}

int report_rank(const std::string& stage) {
    static const std::vector<std::string> order{"lbm", "fit", "compare", "dpm", "ktgf", "tfm", "levels"};
    const auto it = std::find(order.begin(), order.end(), stage);
    return static_cast<int>(it - order.begin());
}

}  // namespace

void write_pipeline_report(const Case& c, const std::vector<StageOutcome>& outcomes, Manifest& manifest) {
    Report report(fmt::format("mlf run of {}", c.file.string()));
    report.add(findings_section(c, outcomes, manifest));
    std::string overview;
    for (const auto& o : outcomes)
        overview += fmt::format("{}: {} ({:.2f} s, inputs hash {})\n", o.stage,
                                o.cached ? "cached result reused" : "computed", o.wall_s, o.hash);
    for (const auto& w : manifest.json()["warnings"]) overview += "warning: " + w.get<std::string>() + "\n";
    report.add({"Stages", overview, {}, {}});
    report.add({"Model choices",
                "What the program decided for this run and why; each reason names the case key that overrides it.",
                {},
                {write_model_choices(manifest)}});
    // Stages in the order a reader follows the chain: LBM -> fit -> compare -> DPM -> KTGF -> TFM -> levels.
    std::vector<StageOutcome> shown = outcomes;
    std::stable_sort(shown.begin(), shown.end(),
                     [](const StageOutcome& a, const StageOutcome& b) { return report_rank(a.stage) < report_rank(b.stage); });
    bool levels_added = false;
    const bool has_levels = std::any_of(outcomes.begin(), outcomes.end(),
                                        [](const StageOutcome& o) { return o.stage == "dpm" || o.stage == "tfm"; });
    for (const auto& o : shown) {
        ReportSection section = stage_section(o, manifest.run_dir() / o.stage);
        if (o.stage == "levels") {
            section.title = "Levels compared (stage levels)";
            section.images.clear(), section.captions.clear(), section.csv_tables.clear();  // drawn afresh below
            add_level_charts(manifest, section);
            levels_added = true;
        }
        report.add(std::move(section));
    }
    if (has_levels && !levels_added) {
        ReportSection section{"Levels compared",
                              "The DPM and the TFM on the same scene: bubble size and pressure drop against time, time-averaged "
                              "solids fraction and granular temperature, and each level's wall time against its deviation from "
                              "the level below.",
                              {},
                              {}};
        add_level_charts(manifest, section);
        report.add(std::move(section));
    }
    report.write(manifest.path("report.html"), manifest.run_dir());
    manifest.add_file("report.html", "self-contained report of the run");
    nlohmann::json files = nlohmann::json::array();
    for (const auto& f : report.files_shown())
        files.push_back(std::filesystem::relative(f, manifest.run_dir()).string());
    manifest.set_derived("report_shows", files);
}

}  // namespace mlf
