#pragma once
// The drag-law comparison: F_d of each law over φ at given Re, over Re at given φ, and Deen et al.'s
// (2006) Fig. 2 form (F_d·(1−φ)² against φ at Re = 1), as CSV tables and matplotlib charts.
// A fitted law's curves carry F_d_sigma, one standard deviation from the covariance of its free
// parameters (delta method, σ² = J C Jᵀ with J = ∂F_d/∂p; closures/drag/fitted_drag.hpp), which
// the charts shade as a ±1σ band; beyond the join's band (the outer law alone) it is zero.
//
// With a data table (`--data TABLE`, [compare].data: an mlf drag table or a user CSV, read by
// fitting/drag_table.hpp) the curves are drawn at the table's Re values (against φ) and φ values
// (against Re) with the data and its error bars, each law's relative deviation from every data
// point is mapped over (φ, Re), and deviation_summary.csv/.md list RMS and maximum deviation per law.
//
// With a Google Benchmark JSON file of bench/closures/bench_drag_laws (`--bench FILE`,
// [compare].bench; written by `bench_drag_laws --benchmark_out=FILE --benchmark_out_format=json`)
// the chart speed_accuracy.png shows the cost of one evaluation of each law against its RMS
// deviation from the data.
//
// A law named "fitted:@fit" is the law file the [fit] stage of the same run writes (the stage sets
// fit_law to it; on the command line it is drag_law.toml in --out); any other fitted:PATH is
// relative to the working directory.
#include <filesystem>
#include <string>
#include <vector>

#include "core/manifest.hpp"

namespace mlf {

class CaseSchema;
class CaseTable;

struct DragCompareSettings {
    std::vector<std::string> laws;
    std::vector<double> re{1.0, 10.0, 100.0, 300.0};  // curves against φ (replaced by the data's Re values)
    std::vector<double> phi_at{0.1, 0.3, 0.5};        // curves against Re (replaced by the data's φ values)
    double phi_min = 0.01, phi_max = 0.64;
    int n_phi = 128;
    double re_min = 0.1, re_max = 1000.0;
    int n_re = 96;
    bool plots = true;
    std::string data;                      // drag table to compare with ("" = none)
    std::string data_target = "F_d";       // its column: F_d or F_t
    std::string bench;                     // Google Benchmark JSON of bench_drag_laws ("" = none)
    std::string fit_law;  // what fitted:@fit means ("" = drag_law.toml in the run folder)
};

std::vector<std::string> default_compare_laws();

// Adds the [compare] table to a case schema.
void add_compare_schema(CaseSchema& schema);
DragCompareSettings compare_settings_from_case(const CaseTable& compare);

// "fitted:@fit" -> "fitted:<fit_law>" (or "fitted:<run_dir>/drag_law.toml"); other names unchanged.
std::string resolve_law_name(const std::string& name, const std::filesystem::path& run_dir, const std::string& fit_law);

// Writes drag_vs_phi.csv, drag_vs_re.csv, (with data) drag_data.csv, deviation_points.csv,
// deviation_summary.csv/.md, and plots/*.png under manifest.run_dir().
void run_drag_compare(const DragCompareSettings& settings, Manifest& manifest);

}  // namespace mlf
