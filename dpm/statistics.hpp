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
// Bubbles: core/grid/bubbles.hpp.
#include <array>
#include <string>
#include <vector>

#include "core/grid/staggered_grid.hpp"
#include "dpm/particles.hpp"

namespace mlf {
class Hdf5File;
}

namespace mlf::dpm {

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

}  // namespace mlf::dpm
