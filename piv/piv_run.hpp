#pragma once
// `mlf piv RUN_DIR`: virtual PIV and DIA of a DPM run folder. Consecutive particle snapshots are
// the camera's frames (the frame rate is 1/[dpm.output] snapshot_interval); each analysed pair
// (frames k, k+1) gives the PIV velocity of every interrogation area (piv/interrogation.hpp), the
// DIA solids fraction and bubbles (piv/dia.hpp), and the DPM's own front-layer answer on the same
// areas. Files written to OUT (docs/file_formats.md, "piv/"):
//   piv.h5 + piv.xmf   per pair: u_piv, u_dpm (m/s), eps_s_dia, eps_s_dpm, bubble, valid, peak
//   images.h5          the first image of every `image_every`-th pair, 8-bit grey [row z][column x]
//   piv.csv            per pair: time, Δt, valid areas, RMS velocity error, DIA and DPM bubble diameter
//   piv.json           the options, the DIA calibration and the totals
#include <filesystem>
#include <string>

#include "piv/dia.hpp"
#include "piv/render.hpp"

namespace mlf::piv {

struct PivOptions {
    Camera camera;
    int ia = 32;              // interrogation area [px]
    double overlap = 0.5;     // overlap of neighbouring areas
    double min_peak = 0.3;    // smallest normalised correlation peak of a valid vector
    double min_fill = 0.3;    // smallest fraction of non-dark pixels of a valid vector
    double median_threshold = 2.0;  // normalised median test (piv/interrogation.hpp); 0: off
    PixelClasses classes;     // DIA thresholds (defaults follow camera.shade: see check_options)
    double bubble_threshold = 0.8;
    double from = 0.0, to = 1e30;  // analyse the pairs whose first frame lies in [from, to] [s]
    int every = 1;                 // every n-th pair
    int image_every = 10;          // keep the image of every n-th analysed pair (0: none)
};

struct PivTotals {
    std::size_t pairs = 0, vectors = 0, compared = 0;
    double rms_error = 0.0;      // RMS |u_piv − u_dpm| over the compared vectors [m/s]
    double rms_reference = 0.0;  // RMS |u_dpm| over the same vectors [m/s]
    DiaCalibration calibration;
    double bubble_rms_relative = 0.0;  // RMS of d_DIA/d_DPM − 1 over the pairs where both see a bubble
    std::size_t bubble_pairs = 0;
};

// Range checks of the options (InputError naming the option).
void check_options(const PivOptions& o);
// Runs PIV/DIA; nothing is written before the inputs are checked (InputError: exit 2).
PivTotals run_piv(const std::filesystem::path& run_dir, const std::filesystem::path& out, const PivOptions& o);

}  // namespace mlf::piv
