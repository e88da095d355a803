#pragma once
// The D3Q19 solver for a periodic box of fixed spheres, driven by a body force density g on the
// fluid cells only (Guo forcing inside the collision).
//
// Memory: one array of 19 doubles per cell in structure-of-arrays order (f[i*N + cell]) plus one
// byte of solid flag: 153 B per cell (a 256^3 box is 2.57e9 B = 2.4 GiB), plus 24 B per run of
// fluid cells along x and 32 B + 32 B per boundary link (geometry and slot tables). Propagation is in place with the
// AA pattern (Bailey, Myre, Walsh, Lilja & Saar 2009, ICPP): even steps read and write a cell's
// own slots (post-collision f_i stored in slot opposite(i)), odd steps read from and write to the
// neighbours, so one update moves 19 reads + 19 writes = 304 B and needs no second array.
// Stream and collide are one fused sweep over the cells; sphere boundaries are a second pass over
// the boundary links only, which writes the populations coming out of the wall into the slots the
// next sweep reads and sums the momentum exchange (see boundary.hpp).
#include <array>
#include <cstdint>
#include <vector>

#include "core/huge_page_buffer.hpp"
#include "lbm/boundary.hpp"
#include "lbm/collision.hpp"
#include "lbm/voxel_geometry.hpp"

namespace mlf::lbm {

struct StepMeasure {
    std::array<double, 3> u_sum{};  // sum over fluid cells of u (half-force velocity)
    double rho_sum = 0, rho_min = 0, rho_max = 0;
    double u2_max = 0;                           // largest |u|^2 of a fluid cell
    std::vector<std::array<double, 3>> force;    // momentum exchange per sphere
    std::array<double, 3> total_force() const;
    bool finite() const;
};

class LatticeSolver {
public:
    LatticeSolver(const VoxelGeometry& geometry, CollisionModel collision, BoundaryScheme boundary);

    void set_body_force(const std::array<double, 3>& g) { g_ = g; }
    const std::array<double, 3>& body_force() const { return g_; }
    // Advance `steps` time steps without measuring.
    void advance(long steps);
    // Advance one step and measure velocity, density and the force on every sphere.
    StepMeasure advance_measured();
    // Adds mass delta (per cell) at rest to every fluid cell: f_i += w_i delta in every slot. The
    // interpolated boundaries do not conserve mass exactly; the drag loop puts the loss back.
    void add_mass(double delta);
    long steps() const { return steps_; }
    const VoxelGeometry& geometry() const { return geometry_; }
    const CollisionModel& collision() const { return collision_; }

private:
    struct Span {  // fluid cells x0 <= x < x1 of row (y, z); row = index of (0, y, z)
        std::int64_t row;
        int z, y, x0, x1;
    };
    struct LinkSlots {
        std::int64_t fi_star, fib_star, fi_behind, write;  // offsets into f_
    };
    void step(StepMeasure* m);
    template <class Op, bool Odd, bool Measure>
    void sweep(const Op& op, StepMeasure* m);
    void boundary_pass(bool after_odd, StepMeasure* m);

    const VoxelGeometry& geometry_;
    CollisionModel collision_;
    BoundaryScheme boundary_;
    std::array<double, 3> g_{0, 0, 0};
    HugePageBuffer f_;  // population i of cell c at f_[i * stride_ + c]
    std::int64_t stride_ = 0;
    std::vector<Span> spans_;
    std::vector<LinkSlots> even_slots_, odd_slots_;
    long steps_ = 0;
};

}  // namespace mlf::lbm
