#pragma once
// A two-fluid scene from a case file's [tfm] table: the pseudo-2D bed (size, cells, particles, gas),
// its boundaries (distributor background velocity, jets, pressure outlet, walls), the drag law and
// the KTGF closure set (names and coefficients, or a closure file written by the fitting module),
// the numerics, and what to record. run_tfm_scene writes fields.h5/.xmf (ε_s, Θ, p, u_g, u_s),
// series.csv (time, dt, bubble size and position, pressure drop, solids mass) and bubbles.csv.
#include <filesystem>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "core/manifest.hpp"
#include "tfm/tfm_solver.hpp"

namespace mlf::tfm {

struct TfmScene {
    TfmSettings settings;  // built from the keys below and the solver's own ones
    // the pseudo-2D box and its grid, the distributor and the side walls, as the case gives them
    double width = 0.15, height = 0.45, depth = 0.015;  // m
    int nx = 15, nz = 45;
    double background_velocity = 0.0;  // superficial, m/s
    std::vector<grid::Jet> jets;
    grid::BoundaryKind gas_wall = grid::BoundaryKind::NoSlipWall;
    // the KTGF closure set: a closure file, or names and restitution ([tfm.ktgf])
    std::string closures;
    ktgf::KtgfModelNames ktgf_names;
    double restitution = 0.9;
    bool slip_production = false;
    double bed_height = 0.15;   // m
    double eps_bed = 0.58;      // initial solids fraction of the bed
    double end_time = 0.2;      // s
    double output_interval = 0.01;  // s between recorded samples / field steps
    bool write_fields = true;
    std::string initial_state;  // a DPM jet_state.h5 (tfm/dpm_initial_state.hpp); empty: the uniform bed
};

// The [tfm] table of the case schema (called from workflows/case_schema.cpp).
void add_tfm_schema(CaseSchema& schema);
TfmScene tfm_scene_from_case(const CaseTable& t);

struct TfmRunResult {
    long steps = 0, rejected = 0;
    double wall_seconds = 0.0;
    double cell_steps_per_s = 0.0;
    double bubble_diameter = 0.0;  // largest bubble at the end [m]
    double bubble_z = 0.0;         // its centroid height [m]
    double rise_velocity = 0.0;    // of its centroid over the last recorded samples [m/s]
};

TfmRunResult run_tfm_scene(const TfmScene& scene, const std::filesystem::path& out, Manifest& manifest);

}  // namespace mlf::tfm
