#include "piv/interrogation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::piv {

AreaGrid make_area_grid(const Image& image, int n, double overlap) {
    if (!(overlap >= 0.0 && overlap < 1.0))
        throw InputError(fmt::format("piv: --overlap = {} must lie in [0, 1)", overlap));
    if (n < 4) throw InputError(fmt::format("piv: --ia = {} px: an interrogation area needs at least 4 px", n));
    if (n > image.nx || n > image.nz)
        throw InputError(fmt::format("piv: the interrogation area of {0} x {0} px is larger than the image of {1} x {2} px "
                                     "({3:.4g} x {4:.4g} m at {5:g} m/px); lower --ia or --pixel",
                                     n, image.nx, image.nz, image.nx * image.pixel, image.nz * image.pixel, image.pixel));
    AreaGrid g;
    g.n = n;
    g.step = std::max(1, static_cast<int>(std::lround(n * (1.0 - overlap))));
    g.nx = (image.nx - n) / g.step + 1;
    g.nz = (image.nz - n) / g.step + 1;
    g.pixel = image.pixel, g.x0 = image.x0, g.z0 = image.z0;
    return g;
}

std::vector<double> extract(const Image& image, int i0, int j0, int n) {
    std::vector<double> w(static_cast<std::size_t>(n) * n, 0.0);
    for (int j = 0; j < n; ++j) {
        const int jj = j0 + j;
        if (jj < 0 || jj >= image.nz) continue;
        for (int i = 0; i < n; ++i) {
            const int ii = i0 + i;
            if (ii >= 0 && ii < image.nx) w[static_cast<std::size_t>(j) * n + i] = image.at(ii, jj);
        }
    }
    return w;
}

std::vector<PivVector> piv_field(const Image& a, const Image& b, double dt, const AreaGrid& grid, Correlator& c) {
    std::vector<PivVector> out(grid.count());
    for (int k = 0; k < grid.count(); ++k) {
        const int i0 = grid.corner_i(k), j0 = grid.corner_j(k);
        const Peak p = c.correlate(extract(a, i0, j0, grid.n), extract(b, i0 - grid.n / 2, j0 - grid.n / 2, 2 * grid.n));
        if (!p.valid) continue;
        PivVector& v = out[k];
        v.dx = p.dx, v.dz = p.dz, v.peak = p.height, v.valid = true;
        v.u = p.dx * grid.pixel / dt, v.w = p.dz * grid.pixel / dt;  // eq. 8, M = 1/pixel
    }
    return out;
}

int median_test(std::vector<PivVector>& field, const AreaGrid& grid, double threshold, double eps) {
    auto median = [](std::vector<double>& v) {
        std::sort(v.begin(), v.end());
        const std::size_t h = v.size() / 2;
        return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
    };
    std::vector<char> reject(field.size(), 0);
    std::vector<double> nx, nz, rx, rz;
    for (int k = 0; k < grid.count(); ++k) {
        if (!field[k].valid) continue;
        const int i = k % grid.nx, j = k / grid.nx;
        nx.clear(), nz.clear();
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int ii = i + di, jj = j + dj;
                if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii >= grid.nx || jj >= grid.nz) continue;
                const PivVector& q = field[jj * grid.nx + ii];
                if (q.valid) nx.push_back(q.dx), nz.push_back(q.dz);
            }
        if (nx.size() < 3) continue;
        rx = nx, rz = nz;
        const double mx = median(rx), mz = median(rz);
        for (std::size_t q = 0; q < nx.size(); ++q) rx[q] = std::abs(nx[q] - mx), rz[q] = std::abs(nz[q] - mz);
        const double sx = median(rx), sz = median(rz);
        if (std::abs(field[k].dx - mx) / (sx + eps) > threshold || std::abs(field[k].dz - mz) / (sz + eps) > threshold)
            reject[k] = 1;
    }
    int n = 0;
    for (std::size_t k = 0; k < field.size(); ++k)
        if (reject[k]) field[k].valid = false, ++n;
    return n;
}

std::vector<AreaReference> reference_field(const ParticleFrame& a, const ParticleFrame& b, const Box& box,
                                           double front_depth, const AreaGrid& grid) {
    std::unordered_map<std::int64_t, std::size_t> in_b;
    in_b.reserve(b.size());
    for (std::size_t n = 0; n < b.size(); ++n) in_b.emplace(b.id[n], n);
    std::vector<AreaReference> out(grid.count());
    std::vector<double> volume(grid.count(), 0.0);
    const double len = grid.n * grid.pixel, step = grid.step * grid.pixel;
    for (std::size_t n = 0; n < a.size(); ++n) {
        const double x = a.x[3 * n] - grid.x0, z = a.x[3 * n + 2] - grid.z0;
        // the areas whose window [corner, corner + len) holds the centre
        const int ia1 = std::min(grid.nx - 1, static_cast<int>(std::floor(x / step)));
        const int ja1 = std::min(grid.nz - 1, static_cast<int>(std::floor(z / step)));
        const bool front = in_front_layer(a.x[3 * n + 1], box.lo[1], front_depth);
        double u = a.v[3 * n], w = a.v[3 * n + 2];
        if (const auto it = in_b.find(a.id[n]); it != in_b.end()) {
            u = 0.5 * (u + b.v[3 * it->second]);
            w = 0.5 * (w + b.v[3 * it->second + 2]);
        }
        const double vol = 4.0 / 3.0 * std::numbers::pi * a.r[n] * a.r[n] * a.r[n];
        for (int ja = ja1; ja >= 0 && z - ja * step < len; --ja)
            for (int ia = ia1; ia >= 0 && x - ia * step < len; --ia) {
                const int k = ja * grid.nx + ia;
                volume[k] += vol;
                if (!front) continue;
                out[k].u += u, out[k].w += w, ++out[k].count;
            }
    }
    const double area_volume = len * len * box.depth();
    for (int k = 0; k < grid.count(); ++k) {
        if (out[k].count) out[k].u /= out[k].count, out[k].w /= out[k].count;
        out[k].eps_s = volume[k] / area_volume;
    }
    return out;
}

}  // namespace mlf::piv
