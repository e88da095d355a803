#include "workflows/pipeline_report.hpp"

#include <algorithm>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/atomic_file.hpp"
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

ReportSection stage_section(const StageOutcome& o, const std::filesystem::path& dir) {
    ReportSection section{"Stage " + o.stage, {}, {}, {}};
    for (const auto& stage : builtin_stages())
        if (stage.table == o.stage) section.text = stage.description;
    std::vector<std::filesystem::path> files;
    if (std::filesystem::exists(dir))
        for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        if (f.filename().string().front() == '.') continue;
        if (f.extension() == ".png") section.images.push_back(f);
        else if (f.extension() == ".csv" && is_small_table(f)) section.csv_tables.push_back(f);
    }
    return section;
}

// The DPM against the TFM on the same scene, fitted against standard closures, speed against
// accuracy across levels; needs at least one of the dpm and tfm stages.
ReportSection levels_section(Manifest& manifest) {
    ReportSection section{"Levels compared",
                          "The DPM and the TFM on the same scene: bubble size and pressure drop against time, "
                          "time-averaged solids fraction and granular temperature, and each level's wall time "
                          "against its deviation from the level below.",
                          {},
                          {}};
    const auto dir = manifest.path("levels");
    try {
        for (const auto& png : run_plot_script("levels_compare.py", {manifest.run_dir().string(), dir.string()})) {
            section.images.push_back(png);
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
    return section;
}

// Key numbers of the run, each with the manifest key it comes from.
ReportSection findings_section(const Manifest& manifest) {
    ReportSection section{"Findings", {}, {}, {}};
    const auto& derived = manifest.json()["derived"];
    if (derived.contains("dpm") && derived["dpm"].contains("drag_coverage")) {
        const auto& d = derived["dpm"];
        section.text += d["drag_coverage"].is_number()
                            ? fmt::format("DPM drag coverage: {:.3g} of the drag impulse |F_drag| dt lies inside {} "
                                          "(derived.dpm.drag_coverage; the map is in Stage dpm, dpm_drag_coverage.png).\n",
                                          d["drag_coverage"].get<double>(),
                                          d.value("drag_coverage_against", std::string("the drag law's region")))
                            : std::string("DPM drag coverage: no drag acted in the run.\n");
    }
    return section;
}

}  // namespace

void write_pipeline_report(const Case& c, const std::vector<StageOutcome>& outcomes, Manifest& manifest) {
    Report report(fmt::format("mlf run of {}", c.file.string()));
    std::string overview;
    for (const auto& o : outcomes)
        overview += fmt::format("{}: {} ({:.2f} s, inputs hash {})\n", o.stage,
                                o.cached ? "cached result reused" : "computed", o.wall_s, o.hash);
    for (const auto& w : manifest.json()["warnings"]) overview += "warning: " + w.get<std::string>() + "\n";
    report.add({"Stages", overview, {}, {}});
    if (ReportSection findings = findings_section(manifest); !findings.text.empty()) report.add(findings);
    report.add({"Model choices",
                "What the program decided for this run and why; each reason names the case key that overrides it.",
                {},
                {write_model_choices(manifest)}});
    for (const auto& o : outcomes) report.add(stage_section(o, manifest.run_dir() / o.stage));
    const bool has_levels = std::any_of(outcomes.begin(), outcomes.end(),
                                        [](const StageOutcome& o) { return o.stage == "dpm" || o.stage == "tfm"; });
    if (has_levels) report.add(levels_section(manifest));
    report.write(manifest.path("report.html"), manifest.run_dir());
    manifest.add_file("report.html", "self-contained report of the run");
    nlohmann::json shown = nlohmann::json::array();
    for (const auto& f : report.files_shown())
        shown.push_back(std::filesystem::relative(f, manifest.run_dir()).string());
    manifest.set_derived("report_shows", shown);
}

}  // namespace mlf
