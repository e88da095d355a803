#include "piv/dia.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::piv {

std::vector<AreaFractions> classify(const Image& image, const AreaGrid& grid, const PixelClasses& classes) {
    std::vector<AreaFractions> out(grid.count());
    const double inv = 1.0 / (static_cast<double>(grid.n) * grid.n);
    for (int k = 0; k < grid.count(); ++k) {
        long br = 0, sh = 0;
        const int i0 = grid.corner_i(k), j0 = grid.corner_j(k);
        for (int j = j0; j < j0 + grid.n; ++j)
            for (int i = i0; i < i0 + grid.n; ++i) {
                const double v = image.at(i, j);
                br += v > classes.bright;
                sh += v > classes.shaded && v <= classes.bright;
            }
        out[k] = {br * inv, sh * inv};
    }
    return out;
}

double eps_s_2d(const AreaFractions& f, const DiaCalibration& c) {
    return std::clamp(f.bright * c.eps_bright + f.shaded * c.eps_shaded, 0.0, 1.0);  // ε_Da = 0
}

DiaCalibration calibrate(const std::vector<AreaFractions>& f, const std::vector<double>& eps_s_dpm) {
    // normal equations of min Σ (f_Br e_Br + f_Sh e_Sh − y)², y = ε_s,DPM^{2/3}
    double bb = 0, bs = 0, ss = 0, by = 0, sy = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const double y = std::cbrt(eps_s_dpm[k] * eps_s_dpm[k]);
        bb += f[k].bright * f[k].bright, bs += f[k].bright * f[k].shaded, ss += f[k].shaded * f[k].shaded;
        by += f[k].bright * y, sy += f[k].shaded * y;
    }
    if (!(bb > 0.0))
        throw SolverError("piv: DIA calibration: no interrogation area has bright pixels (is the front layer empty, "
                          "or is the bright threshold above the particle brightness?)");
    DiaCalibration c;
    const double det = bb * ss - bs * bs;
    if (ss > 0.0 && det > 1e-9 * bb * ss) {
        c.eps_bright = (by * ss - sy * bs) / det;
        c.eps_shaded = (sy * bb - by * bs) / det;
    } else {
        c.eps_bright = by / bb;
        c.eps_shaded = 0.0;
    }
    double e2 = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const double d = eps_s_3d(eps_s_2d(f[k], c)) - eps_s_dpm[k];
        e2 += d * d;
    }
    c.samples = f.size();
    c.rms = f.empty() ? 0.0 : std::sqrt(e2 / static_cast<double>(f.size()));
    return c;
}

std::vector<AreaBubble> find_area_bubbles(const std::vector<int>& mask, const AreaGrid& grid,
                                          std::vector<int>* in_bubble) {
    std::vector<int> label(mask.size(), -1), stack, top_region;
    std::vector<AreaBubble> out;
    const double cell = grid.step * grid.pixel;
    for (int seed = 0; seed < grid.count(); ++seed) {
        if (!mask[seed] || label[seed] >= 0) continue;
        const int id = seed;
        AreaBubble b;
        bool top = false;
        stack.assign(1, seed);
        label[seed] = id;
        while (!stack.empty()) {
            const int k = stack.back();
            stack.pop_back();
            const int i = k % grid.nx, j = k / grid.nx;
            ++b.areas;
            b.x += grid.centre_x(k), b.z += grid.centre_z(k);
            top = top || j == grid.nz - 1;
            const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
            for (const auto& q : nb) {
                if (q[0] < 0 || q[0] >= grid.nx || q[1] < 0 || q[1] >= grid.nz) continue;
                const int kk = q[1] * grid.nx + q[0];
                if (mask[kk] && label[kk] < 0) label[kk] = id, stack.push_back(kk);
            }
        }
        b.x /= b.areas, b.z /= b.areas;
        b.diameter = std::sqrt(4.0 * b.areas * cell * cell / std::numbers::pi);
        if (!top) out.push_back(b);
        else top_region.push_back(id);
    }
    if (in_bubble) {
        in_bubble->assign(mask.size(), 0);
        for (std::size_t k = 0; k < mask.size(); ++k)
            (*in_bubble)[k] = label[k] >= 0 && std::find(top_region.begin(), top_region.end(), label[k]) == top_region.end();
    }
    std::sort(out.begin(), out.end(), [](const AreaBubble& a, const AreaBubble& b) { return a.areas > b.areas; });
    return out;
}

}  // namespace mlf::piv
