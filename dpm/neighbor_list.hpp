#pragma once
// Neighbour search: linked cells (cell edge ≥ d_max + skin) build a half Verlet list of every pair
// closer than r_i + r_j + reach + skin; the list stays valid while no particle has moved more than
// skin/2 since the build (docs/physics/dpm.md §4), which the caller checks with needs_rebuild().
// `reach` is the range of a force that acts across a gap (a cohesion family's cut-off; 0 for
// contact-only models): every pair closer than r_i + r_j + reach is then in the list.
//
// A rebuild also sorts the particles by linked cell (spatial locality for the force kernel) and
// carries each contact's tangential spring ξ over to the new list, so the contact history survives
// both the reordering and the rebuild. ξ is stored for the pair (i, j), i < j, as seen from i.
//
// Periodic axes (dpm/domain/periodic.hpp): the cells wrap, every entry also carries the image
// shift of j, and along a Lees–Edwards z the cells of the layer above/below are searched about
// x − s_z Δ. A rebuild then needs 2 max|x − x_build| + |Δ − Δ_build| ≤ skin between builds.
#include <cstdint>
#include <string>
#include <vector>

#include "dpm/domain/domain.hpp"
#include "dpm/domain/periodic.hpp"
#include "dpm/particles.hpp"

namespace mlf {
class Hdf5File;
}

namespace mlf::dpm {

class NeighborList {
public:
    void configure(double skin, double max_diameter, const Domain& domain, std::size_t particles,
                   double reach = 0.0);

    // Sorts `p` by cell, rebuilds the list and remaps the pair and wall histories. `p` must be
    // wrapped into the box along periodic axes; `offset` is the Lees–Edwards Δ (0 without shear).
    // `wall_history` holds 18 doubles per particle (3 per box wall) and is permuted with `p`.
    void rebuild(Particles& p, std::vector<double>& wall_history, double offset = 0.0);
    // `offset`: the current Lees–Edwards Δ (the list remembers Δ at the build).
    bool needs_rebuild(const Particles& p, int threads, double offset = 0.0) const;

    std::size_t pair_count() const { return neighbors_.size(); }
    const std::vector<std::uint32_t>& offsets() const { return offsets_; }  // size N+1
    const std::vector<std::uint32_t>& neighbors() const { return neighbors_; }
    std::vector<double>& history() { return history_; }  // 3 per pair entry
    const std::vector<double>& history() const { return history_; }
    // Image shift per entry; empty when no axis is periodic.
    const std::vector<ImageShift>& shifts() const { return shifts_; }
    long builds() const { return builds_; }
    double skin() const { return skin_; }
    double reach() const { return reach_; }

    // Checkpoints (dpm/checkpoint.cpp): the list, its histories and the build positions, so a
    // restored run continues bitwise; configure() must have been called with the same settings.
    void save(Hdf5File& file, const std::string& group) const;
    void load(const Hdf5File& file, const std::string& group);

private:
    double skin_ = 0.0;
    double reach_ = 0.0;
    double cell_[3] = {0, 0, 0};
    double lo_[3] = {0, 0, 0};
    double len_[3] = {1, 1, 1};
    int nc_[3] = {1, 1, 1};
    bool periodic_[3] = {false, false, false};
    bool sheared_ = false;
    double offset_at_build_ = 0.0;
    std::vector<std::uint32_t> offsets_, neighbors_;
    std::vector<ImageShift> shifts_;
    std::vector<double> history_;
    std::vector<double> x0_, y0_, z0_;
    std::vector<std::uint32_t> cell_start_, cell_of_, order_;
    long builds_ = 0;
};

}  // namespace mlf::dpm
