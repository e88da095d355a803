#pragma once
// The drag-law comparison: F_d of each law over φ at given Re, over Re at given φ, and the seed
// paper's Fig. 2 form (F_d·(1−φ)² against φ at Re = 1), as CSV tables and matplotlib charts.
#include <filesystem>
#include <string>
#include <vector>

#include "core/manifest.hpp"

namespace mlf {

class CaseSchema;
class CaseTable;

struct DragCompareSettings {
    std::vector<std::string> laws;
    std::vector<double> re{1.0, 10.0, 100.0, 300.0};  // curves against φ
    std::vector<double> phi_at{0.1, 0.3, 0.5};        // curves against Re
    double phi_min = 0.01, phi_max = 0.64;
    int n_phi = 128;
    double re_min = 0.1, re_max = 1000.0;
    int n_re = 96;
    bool plots = true;
};

std::vector<std::string> default_compare_laws();

// Adds the [compare] table to a case schema.
void add_compare_schema(CaseSchema& schema);
DragCompareSettings compare_settings_from_case(const CaseTable& compare);

// Writes drag_vs_phi.csv, drag_vs_re.csv and plots/*.png under manifest.run_dir().
void run_drag_compare(const DragCompareSettings& settings, Manifest& manifest);

}  // namespace mlf
