#include "core/grid/staggered_grid.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::grid {

StaggeredGrid::StaggeredGrid(std::array<int, 3> cells, std::array<double, 3> spacing, std::array<double, 3> origin)
    : n_(cells), h_(spacing), origin_(origin) {
    static constexpr const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        if (n_[a] < 1) throw InputError(fmt::format("grid: {} cell count {} must be >= 1", names[a], n_[a]));
        if (!(h_[a] > 0.0) || !std::isfinite(h_[a]))
            throw InputError(fmt::format("grid: {} spacing {} m must be positive", names[a], h_[a]));
    }
    active_ = is_2d() ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
}

double cell_average(const StaggeredGrid& g, const FaceField& f, int axis, int i, int j, int k) {
    std::array<int, 3> hi{i, j, k};
    hi[axis] += 1;
    return 0.5 * (f[axis][g.face(axis, i, j, k)] + f[axis][g.face(axis, hi[0], hi[1], hi[2])]);
}

double face_average(const StaggeredGrid& g, const CellField& c, int axis, int i, int j, int k) {
    std::array<int, 3> lo{i, j, k};
    std::array<int, 3> hi{i, j, k};
    lo[axis] = std::max(lo[axis] - 1, 0);
    hi[axis] = std::min(hi[axis], g.n(axis) - 1);
    return 0.5 * (c[g.cell(lo[0], lo[1], lo[2])] + c[g.cell(hi[0], hi[1], hi[2])]);
}

}  // namespace mlf::grid
