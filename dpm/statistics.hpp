#pragma once
// Statistics of a CFD-DEM run on the gas grid (docs/physics/dpm.md §4).
//
// Granular temperature per cell (particles binned by centre, mass-weighted):
//   ensemble  θ_e = ⅓ Σ m |v − ū_cell(t)|² / Σ m  — fluctuations about the instantaneous cell
//             mean, averaged over the samples;
//   single-particle θ_s = ⅓ (⟨|v|²⟩ − |⟨v⟩|²) over all samples of the cell — fluctuations about
//             the time-mean cell velocity (includes the bubble-induced, "mesoscale" motion).
// Bin bias: a resolved gradient ∂ū_a/∂x_b across a bin of width Δ_b adds ⅓ Σ_ab (∂ū_a/∂x_b Δ_b)²/12
// to θ (uniformly filled bin); corrected() subtracts it with the gradient of the cell-mean field
// (central differences), floored at zero.
// Bubbles: cells with porosity above `threshold` (default 0.8), face-connected regions, their
// equivalent diameter (2D grid: √(4A/π) in the x–z plane; 3D: (6V/π)^{1/3}), centroid, and the rise
// velocity from matching each bubble to the nearest one of the previous detection.
#include <array>
#include <string>
#include <vector>

#include "core/grid/staggered_grid.hpp"
#include "dpm/particles.hpp"

namespace mlf {
class Hdf5File;
}

namespace mlf::dpm {

// The ensemble granular temperature of one instant on `grid`, the Θ of the two-fluid model:
// θ_e = Σ m|v − ū|² / (3 Σ m) over the particles whose centre lies in the cell, ū = Σ m v / Σ m
// their mass-weighted mean velocity (translational, per degree of freedom, m²/s², no bin-bias
// correction); NaN in a cell without particles.
std::vector<double> ensemble_theta(const grid::StaggeredGrid& grid, const Particles& p);

class GranularTemperature {
public:
    explicit GranularTemperature(const grid::StaggeredGrid& grid);
    void sample(const Particles& p);
    long samples() const { return samples_; }
    // Time-averaged fields (m²/s²), raw and with the bin-bias correction.
    std::vector<double> ensemble(bool corrected) const;
    std::vector<double> single_particle(bool corrected) const;
    // Time-mean mass-weighted cell velocity, component a.
    std::vector<double> mean_velocity(int a) const;
    // Time-mean solids mass flux Σ m v_a / V_cell, component a, kg/(m² s).
    std::vector<double> mean_flux(int a) const;
    // Checkpoints (dpm/checkpoint.cpp): the accumulated sums.
    void save(Hdf5File& file, const std::string& group) const;
    void load(const Hdf5File& file, const std::string& group);

private:
    double bias(const std::vector<double> (&mean)[3], std::size_t cell) const;
    grid::StaggeredGrid grid_;
    long samples_ = 0;
    std::vector<double> mass_, mom_[3], mv2_;          // accumulated over samples
    std::vector<double> theta_e_sum_, theta_e_count_;  // ensemble θ per sample, summed
    std::vector<double> bias_e_sum_;                   // ensemble bin bias per sample, summed
};

struct Bubble {
    double diameter = 0.0;  // equivalent, m
    double x = 0.0, y = 0.0, z = 0.0;  // centroid, m
    long cells = 0;
    double rise_velocity = 0.0;  // m/s, from the previous detection (0 if unmatched)
    bool freeboard = false;      // the region reaches the top cell row (the space above the bed)
};

std::vector<Bubble> find_bubbles(const grid::StaggeredGrid& grid, const grid::CellField& eps, double threshold = 0.8);
// The bubbles inside the bed: find_bubbles without the freeboard regions, largest first.
std::vector<Bubble> find_bed_bubbles(const grid::StaggeredGrid& grid, const grid::CellField& eps,
                                     double threshold = 0.8);
// Sets rise_velocity of each bubble in `now` from the nearest bubble of `before`, dt apart.
void match_bubbles(const std::vector<Bubble>& before, std::vector<Bubble>& now, double dt);

}  // namespace mlf::dpm
