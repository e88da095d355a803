#pragma once
// A sphere array on an n^3 periodic lattice: cell (x, y, z) has its centre at integer coordinates,
// it is solid when its centre lies inside a sphere. Every fluid-to-solid lattice link is a
// boundary link, carrying the owning sphere and q, the fraction of the link from the fluid node to
// the true sphere surface (for interpolated bounce-back and the momentum exchange).
#include <cstdint>
#include <vector>

#include "lbm/sphere_array.hpp"

namespace mlf::lbm {

struct BoundaryLink {
    std::int64_t cell;     // fluid cell
    std::int32_t sphere;   // owner of the solid cell the link points into
    std::int8_t dir;       // lattice direction from the fluid cell into the solid
    bool behind_is_fluid;  // whether x_f - c_dir is fluid (needed by Bouzidi for q < 1/2)
    double q;              // in (0, 1]
};

class VoxelGeometry {
public:
    // The box must hold an integer number of cells: n = box.
    explicit VoxelGeometry(const SphereArray& array);
    // An empty periodic box (benchmarks, tests).
    explicit VoxelGeometry(int n);

    int n() const { return n_; }
    std::int64_t cells() const { return std::int64_t(n_) * n_ * n_; }
    std::int64_t fluid_cells() const { return fluid_cells_; }
    int spheres() const { return spheres_; }
    const std::vector<std::uint8_t>& solid() const { return solid_; }
    const std::vector<BoundaryLink>& links() const { return links_; }
    double voxel_solid_fraction() const { return 1.0 - double(fluid_cells_) / double(cells()); }

    std::int64_t index(int x, int y, int z) const { return (std::int64_t(z) * n_ + y) * n_ + x; }
    // Periodic neighbour of cell `c` along (dx, dy, dz).
    std::int64_t neighbour(std::int64_t c, int dx, int dy, int dz) const;

private:
    int n_ = 0;
    int spheres_ = 0;
    std::int64_t fluid_cells_ = 0;
    std::vector<std::uint8_t> solid_;
    std::vector<BoundaryLink> links_;
};

}  // namespace mlf::lbm
