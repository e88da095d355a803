#pragma once
// The fluid-packed storage of the D3Q19 solver (lattice_solver.hpp), for porous geometries: the
// 19 populations are stored for the fluid cells only, in row order (z, y, x), structure of arrays
// (f[i * stride + p] for the p-th fluid cell), each stored plane padded to a multiple of 8 cells.
// The same AA pattern (Bailey et al. 2009) and the same discrete equations as the dense storage:
// even steps read and write a cell's own slots, odd steps slot i of the neighbour x + c_i (read
// as population opposite(i), written as population i).
//
// Work unit: a group of 8 consecutive packed cells (one AVX-512 register per population), so no
// run of fluid cells ends in a masked tail except at the ends of planes. Even steps are one plain
// aligned vector loop. Odd steps need the neighbours' packed positions: per group and direction,
// the lanes whose neighbour is fluid split into segments with a common offset in the packed array;
// one segment (87 % of group-directions in the random phi = 0.3, d = 24 array) is one masked
// contiguous load and store, two (12.6 %) are two, more (0.4 %) use a gather and a scatter with
// per-lane indices.
//
// Boundary links without wall slots: a solid neighbour has no storage. The population
// f_ib(x_f, t+1) that leaves the wall on link (x_f, i) (ib = opposite(i)) is w = p + beta b, the
// closures of boundary.hpp split into the part p = alpha a + gamma t known after x_f's collision
// (a = f_i*(x_f), t = f_ib*(x_f)) and beta b, b = f_i(x_f, t+1) the population x_f streams in next.
// Each sweep saves p after the collision into one stream in (group, direction, lane) order, and
// the next one adds beta b to it. Even sweeps work on blocks of 4 groups, eight links per vector:
// b gathered from slot i of x_f and w scattered into slot opposite(i) (which nothing streamed
// into: its source x_f + c_i is solid) one block ahead, then, after the block's cells, a and t
// gathered from the slots just written (32-bit slot offsets per link: the packed storage takes at
// most ~113 million fluid cells, `fits`). Odd sweeps work per group and link direction: p
// expanded over the lanes, w into the scratch the neighbour loads merge from, then p compressed
// from the collided populations. The coefficients (beta, and alpha, gamma for Bouzidi) are
// read-only streams in the same order. A measured sweep also saves a for the momentum exchange. "Materialised" state (after a measured step or a mass
// correction): the stream holds w itself, which the next sweep takes as it is, as the dense
// storage takes it from its wall slot.
//
// Memory: 19 x 8 B per fluid cell (+ the padding of planes to 8 cells); per group of 8 cells
// 37 B of index data (valid lanes, 18 link masks, link directions, link start, kind, segment-table
// index, run start, run ends) and its segment table (72 / 180 / 576 B for one / two / more
// segments); per run of fluid cells 36 B (plane, sums of a measured step); per boundary link
// 32 B (p, beta, a, the two slots; Bouzidi 48 B with alpha, gamma) + 20 B for the momentum exchange
// (packed link, the slot of b for either parity). The random phi = 0.3, d = 24 array: ~203 B per fluid cell (`mlf bench lbm`,
// porous_memory_per_fluid_cell_bytes), against ~274 B per fluid cell in the dense storage.
#include <array>
#include <cstdint>
#include <vector>

#include "core/huge_page_buffer.hpp"
#include "lbm/boundary.hpp"
#include "lbm/voxel_geometry.hpp"

namespace mlf::lbm {

struct StepMeasure;

// The stride between the 19 population arrays for `cells` cells (lattice_solver.cpp).
std::int64_t population_stride(std::int64_t cells);

class PackedLattice {
public:
    PackedLattice(const VoxelGeometry& geometry, BoundaryScheme boundary);
    // Whether this build has the vector kernel (AVX-512F + VL); without it the dense storage runs.
    static bool available();
    // Whether the geometry fits the 32-bit link offsets (else the dense storage runs).
    static bool fits(const VoxelGeometry& geometry);

    // One sweep of the given parity with a two-rate operator (rates w+, w-), body force g; with m,
    // the sums of the step (lattice_solver.hpp) except the forces, which materialise(m) adds.
    void sweep(bool odd, double wp, double wm, const std::array<double, 3>& g, StepMeasure* m);
    // The wall populations of the next sweep (parity `next_odd`) computed and stored; with m, the
    // momentum exchange per sphere and plane.
    void materialise(bool next_odd, StepMeasure* m);
    void set_pending() { materialised_ = false; }
    void add_mass(double delta, bool next_odd);

    double* populations() { return f_.data(); }
    std::int64_t stride() const { return stride_; }
    // The packed cells of stored plane z: [first, first + count).
    std::int64_t plane_first(int z) const { return plane_begin_[std::size_t(z)]; }
    std::int64_t plane_count(int z) const {
        return plane_begin_[std::size_t(z) + 1] - plane_begin_[std::size_t(z)];
    }
    std::int64_t stored_cells() const { return plane_begin_.back(); }
    std::int64_t bytes() const;

private:
    static constexpr int kBounce = 0, kCli = 1, kBouzidi = 2;
    template <bool Odd, bool Measure, int Scheme>
    void sweep_impl(double wp, double wm, const std::array<double, 3>& g, StepMeasure* m);
    double wall_value(std::size_t k, const std::vector<std::int64_t>& b_slot) const;

    const VoxelGeometry& geometry_;
    BoundaryScheme boundary_;
    HugePageBuffer f_;
    std::int64_t stride_ = 0;
    std::vector<std::int64_t> plane_begin_;  // per stored plane, + the end
    std::int64_t own0_ = 0;                  // packed index of the first own cell (a multiple of 8)
    std::int64_t groups_ = 0;
    // Per group.
    std::vector<std::uint8_t> valid_, kind_, run_end_;
    std::vector<std::uint32_t> dmask_;  // per group: bit k-1 set when direction k has links
    std::vector<std::uint8_t> lmask_;  // 18 per group: lanes whose neighbour x + c_k is solid
    std::vector<std::int32_t> link_begin_, meta_, run_first_;
    std::vector<std::int32_t> clean_;  // groups whose lane 0 starts a run (thread chunk borders)
    // Segment tables in group order, group g's at meta_[g]: one segment: the offset per direction;
    // two: offsets a, b per direction and the masks a, b (bytes); more: the packed index per
    // direction and lane.
    std::vector<std::int32_t> meta_blob_;
    // Per link in packed order: the closure's coefficients (alpha, gamma: Bouzidi only), p (or w
    // when materialised), a of a measured sweep.
    std::vector<double> beta_, alpha_, gamma_, part_, wall_a_;
    // Per geometry link: its packed link, the slot of b for the next sweep even / odd (or -1).
    std::vector<std::int32_t> packed_link_;
    // Per link in packed order: slots i and opposite(i) of x_f, from the first own cell.
    std::vector<std::int32_t> slot_i_, slot_ib_;
    std::vector<std::int64_t> b_slot_[2];
    // Runs of fluid cells (own planes, row order): plane, sums of a measured sweep.
    std::vector<int> run_z_;
    std::vector<std::array<double, 4>> run_sums_;
    bool materialised_ = false;
};

}  // namespace mlf::lbm
