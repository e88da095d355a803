#pragma once
// An LBM drag campaign (the [lbm] case table): every combination of array kind x phi x Re x d,
// each point run once with its realisations, a checkpoint after each point (an interrupted
// campaign resumed with --resume skips the points already done), and a drag table as CSV and
// HDF5 with the columns phi, re, F_d, F_t, F_d_stderr, realisations, d, tau, steps, converged,
// wall_s (plus array and re_target) that the fitting stage reads.
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "core/manifest.hpp"
#include "lbm/drag_point.hpp"

namespace mlf::lbm {

struct CampaignSettings {
    std::vector<std::string> arrays{"sc"};
    std::vector<double> phi, re{0.0}, d{16.0};
    DragPointSpec base;  // everything except kind, phi, re, d
    std::string table = "drag_table";
    bool auto_d = true;  // raise d at finite Re to the stable margin (stable_resolution)
};

// Adds the [lbm] table to a case schema (called from workflows/case_schema.cpp).
void add_lbm_schema(CaseSchema& schema);
CampaignSettings campaign_settings_from_case(const CaseTable& lbm);
// Runs the campaign; writes <table>.csv, <table>.h5 and lbm_checkpoint.json under the run folder.
void run_campaign(const CampaignSettings& settings, Manifest& manifest, bool resume);

}  // namespace mlf::lbm
