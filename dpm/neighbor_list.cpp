#include "dpm/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::dpm {

void NeighborList::configure(double skin, double max_diameter, const Domain& domain, std::size_t particles,
                             double reach) {
    if (!(skin > 0.0)) throw InputError(fmt::format("neighbour skin {} m must be positive", skin));
    if (!(reach >= 0.0)) throw InputError(fmt::format("neighbour reach {} m must not be negative", reach));
    skin_ = skin;
    reach_ = reach;
    double cell = max_diameter + reach + skin;
    // Never more than ~8 cells per particle: a dilute system (one falling sphere in a tall box)
    // would otherwise clear millions of empty cells at every rebuild.
    double volume = 1.0;
    for (int a = 0; a < 3; ++a) volume *= domain.length(a);
    const double max_cells = std::max(64.0, 8.0 * static_cast<double>(particles));
    if (volume / (cell * cell * cell) > max_cells) cell = std::cbrt(volume / max_cells);
    sheared_ = domain.sheared();
    for (int a = 0; a < 3; ++a) {
        lo_[a] = domain.lo[a];
        len_[a] = domain.length(a);
        periodic_[a] = domain.periodic(a);
        nc_[a] = std::max(1, static_cast<int>(std::floor(len_[a] / cell)));
        cell_[a] = cell;
        if (periodic_[a]) {
            if (nc_[a] < 3)
                throw InputError(fmt::format(
                    "dpm: the periodic box edge {} = {:.4g} m is shorter than 3 (d_max + skin) = {:.4g} m; use a "
                    "larger box (more particles) or a smaller skin",
                    "xyz"[a], len_[a], 3.0 * (max_diameter + reach + skin)));
            cell_[a] = len_[a] / nc_[a];  // cells tile the period exactly
        }
    }
    builds_ = 0;
}

bool NeighborList::needs_rebuild(const Particles& p, int threads, double offset) const {
    if (x0_.size() != p.size()) return true;
    const double drift = std::fabs(offset - offset_at_build_);
    if (drift >= skin_) return true;
    const double half = 0.5 * (skin_ - drift);
    const double limit2 = drift == 0.0 ? 0.25 * skin_ * skin_ : half * half;
    const std::size_t n = p.size();
    bool rebuild = false;
#pragma omp parallel for reduction(|| : rebuild) schedule(static) num_threads(threads) if (threads > 1)
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
        rebuild = rebuild || (dx * dx + dy * dy + dz * dz > limit2);
    }
    return rebuild;
}

namespace {
struct OldPair {
    std::uint32_t a, b;
    double h[3];
};
struct Candidate {
    std::uint32_t b;
    ImageShift s;
};
}  // namespace

void NeighborList::rebuild(Particles& p, std::vector<double>& wall_history, double offset) {
    const std::size_t n = p.size();
    const std::size_t ncell = static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2];
    const bool images = periodic_[0] || periodic_[1] || periodic_[2];
    auto cell_index = [&](double v, int a) {
        return std::clamp(static_cast<int>(std::floor((v - lo_[a]) / cell_[a])), 0, nc_[a] - 1);
    };
    // 1. Bin by cell (counting sort) to get the new order.
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int cx = cell_index(p.x[i], 0), cy = cell_index(p.y[i], 1), cz = cell_index(p.z[i], 2);
        cell_of_[i] = static_cast<std::uint32_t>(cx + nc_[0] * (cy + nc_[1] * static_cast<std::size_t>(cz)));
    }
    cell_start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    order_.resize(n);
    {
        std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
    std::vector<std::uint32_t> new_index(n);
    for (std::size_t a = 0; a < n; ++a) new_index[order_[a]] = static_cast<std::uint32_t>(a);

    // 2. Collect the live pair histories in new indices (only pairs with a spring carry over).
    std::vector<OldPair> old;
    if (offsets_.size() == n + 1) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::uint32_t e = offsets_[i]; e < offsets_[i + 1]; ++e) {
                const double* h = &history_[3 * e];
                if (h[0] == 0.0 && h[1] == 0.0 && h[2] == 0.0) continue;
                std::uint32_t a = new_index[i], b = new_index[neighbors_[e]];
                double s = 1.0;
                if (a > b) std::swap(a, b), s = -1.0;  // ξ is stored as seen from the lower index
                old.push_back({a, b, {s * h[0], s * h[1], s * h[2]}});
            }
        std::sort(old.begin(), old.end(), [](const OldPair& l, const OldPair& r) {
            return l.a != r.a ? l.a < r.a : l.b < r.b;
        });
    }

    // 3. Reorder particles, their wall histories, and the cell membership.
    p.permute(order_);
    {
        std::vector<double> wh(wall_history.size());
        for (std::size_t a = 0; a < n; ++a)
            std::copy_n(&wall_history[18 * order_[a]], 18, &wh[18 * a]);
        wall_history.swap(wh);
        std::vector<std::uint32_t> cells(n);
        for (std::size_t a = 0; a < n; ++a) cells[a] = cell_of_[order_[a]];
        cell_of_.swap(cells);
    }

    // 4. Half list: for particle a, every b > a within r_a + r_b + skin in the 27 surrounding cells
    //    (their periodic images along periodic axes).
    offsets_.assign(n + 1, 0);
    neighbors_.clear();
    shifts_.clear();
    neighbors_.reserve(n * 8);
    if (images) shifts_.reserve(n * 8);
    std::vector<Candidate> row;
    for (std::size_t a = 0; a < n; ++a) {
        row.clear();
        const std::uint32_t c = cell_of_[a];
        const int cx = static_cast<int>(c % nc_[0]), cy = static_cast<int>((c / nc_[0]) % nc_[1]),
                  cz = static_cast<int>(c / (static_cast<std::size_t>(nc_[0]) * nc_[1]));
        for (int dz = -1; dz <= 1; ++dz) {
            int Z = cz + dz, sz = 0;
            if (Z < 0 || Z >= nc_[2]) {
                if (!periodic_[2]) continue;
                sz = Z < 0 ? -1 : 1;
                Z -= sz * nc_[2];
            }
            // Images of the layer sz sit at x_b + sz Δ: search around x_a − sz Δ.
            int cxs = cx;
            if (sheared_ && sz != 0) {
                double xs = p.x[a] - sz * offset - lo_[0];
                xs -= len_[0] * std::floor(xs / len_[0]);
                cxs = std::min(nc_[0] - 1, static_cast<int>(xs / cell_[0]));
            }
            for (int dy = -1; dy <= 1; ++dy) {
                int Y = cy + dy;
                if (Y < 0 || Y >= nc_[1]) {
                    if (!periodic_[1]) continue;
                    Y = (Y + nc_[1]) % nc_[1];
                }
                for (int dx = -1; dx <= 1; ++dx) {
                    int X = cxs + dx;
                    if (X < 0 || X >= nc_[0]) {
                        if (!periodic_[0]) continue;
                        X = (X + nc_[0]) % nc_[0];
                    }
                    const std::size_t nb = X + nc_[0] * (Y + nc_[1] * static_cast<std::size_t>(Z));
                    for (std::uint32_t b = cell_start_[nb]; b < cell_start_[nb + 1]; ++b) {
                        if (b <= a) continue;
                        double rx = p.x[b] - p.x[a], ry = p.y[b] - p.y[a], rz = p.z[b] - p.z[a];
                        ImageShift s;
                        if (images) {
                            rx += sz * offset;
                            rz += sz * len_[2];
                            s.z = static_cast<std::int8_t>(sz);
                            if (periodic_[0]) {
                                const double k = -std::round(rx / len_[0]);
                                rx += k * len_[0];
                                s.x = static_cast<std::int8_t>(k);
                            }
                            if (periodic_[1]) {
                                const double k = -std::round(ry / len_[1]);
                                ry += k * len_[1];
                                s.y = static_cast<std::int8_t>(k);
                            }
                        }
                        const double cut = p.radius[a] + p.radius[b] + reach_ + skin_;
                        if (rx * rx + ry * ry + rz * rz < cut * cut) row.push_back({b, s});
                    }
                }
            }
        }
        std::sort(row.begin(), row.end(), [](const Candidate& l, const Candidate& r) { return l.b < r.b; });
        for (const Candidate& k : row) {
            neighbors_.push_back(k.b);
            if (images) shifts_.push_back(k.s);
        }
        offsets_[a + 1] = static_cast<std::uint32_t>(neighbors_.size());
    }

    // 5. Histories: merge the sorted old pairs into the sorted new rows.
    history_.assign(3 * neighbors_.size(), 0.0);
    std::size_t o = 0;
    for (std::size_t a = 0; a < n && o < old.size(); ++a) {
        std::uint32_t e = offsets_[a];
        while (o < old.size() && old[o].a == a) {
            while (e < offsets_[a + 1] && neighbors_[e] < old[o].b) ++e;
            if (e < offsets_[a + 1] && neighbors_[e] == old[o].b) std::copy_n(old[o].h, 3, &history_[3 * e]);
            ++o;
        }
    }
    x0_ = p.x, y0_ = p.y, z0_ = p.z;
    offset_at_build_ = offset;
    ++builds_;
}

}  // namespace mlf::dpm
