#include "tfm/bubble.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace mlf::tfm {

std::vector<Bubble> find_bubbles(const grid::StaggeredGrid& g, const grid::CellField& eps_s, double threshold) {
    const int nx = g.n(0), nz = g.n(2);
    std::vector<int> label(g.cell_count(), -1);
    std::vector<Bubble> out;
    std::vector<std::size_t> stack;
    const double cell_area = g.h(0) * g.h(2);
    for (int k0 = nz - 1; k0 >= 0; --k0)
        for (int i0 = 0; i0 < nx; ++i0) {
            const std::size_t c0 = g.cell(i0, 0, k0);
            if (label[c0] >= 0 || 1.0 - eps_s[c0] <= threshold) continue;
            const int id = static_cast<int>(out.size());
            Bubble b;
            bool freeboard = false;
            double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
            label[c0] = id;
            stack.assign(1, c0);
            while (!stack.empty()) {
                const std::size_t c = stack.back();
                stack.pop_back();
                const int i = static_cast<int>(c % static_cast<std::size_t>(nx));
                const int k = static_cast<int>(c / static_cast<std::size_t>(nx));
                if (k == nz - 1) freeboard = true;
                const double x = g.cell_centre(0, i), z = g.cell_centre(2, k);
                ++b.cells;
                b.x += x;
                b.z += z;
                xmin = std::min(xmin, x), xmax = std::max(xmax, x), zmin = std::min(zmin, z), zmax = std::max(zmax, z);
                const int nb[4][2] = {{i - 1, k}, {i + 1, k}, {i, k - 1}, {i, k + 1}};
                for (const auto& n : nb) {
                    if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= nz) continue;
                    const std::size_t cn = g.cell(n[0], 0, n[1]);
                    if (label[cn] < 0 && 1.0 - eps_s[cn] > threshold) {
                        label[cn] = id;
                        stack.push_back(cn);
                    }
                }
            }
            b.area = b.cells * cell_area;
            b.diameter = std::sqrt(4.0 * b.area / kPi);
            b.x /= b.cells;
            b.z /= b.cells;
            b.z_top = zmax;
            b.width = xmax - xmin + g.h(0);
            b.height = zmax - zmin + g.h(2);
            if (freeboard) b.cells = -1;  // marked; removed below (labels must stay unique)
            out.push_back(b);
        }
    out.erase(std::remove_if(out.begin(), out.end(), [](const Bubble& b) { return b.cells < 0; }), out.end());
    std::sort(out.begin(), out.end(), [](const Bubble& a, const Bubble& b) { return a.area > b.area; });
    return out;
}

}  // namespace mlf::tfm
