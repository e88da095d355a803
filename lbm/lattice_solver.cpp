#include "lbm/lattice_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mlf::lbm {

namespace {
constexpr std::int64_t kParallelCells = 100000;
}

std::array<double, 3> StepMeasure::total_force() const {
    std::array<double, 3> t{0, 0, 0};
    for (const auto& f : force)
        for (int k = 0; k < 3; ++k) t[k] += f[k];
    return t;
}

bool StepMeasure::finite() const {
    return std::isfinite(rho_sum) && std::isfinite(u_sum[0]) && std::isfinite(u_sum[1]) && std::isfinite(u_sum[2]) &&
           std::isfinite(u2_max);
}

LatticeSolver::LatticeSolver(const VoxelGeometry& geometry, CollisionModel collision, BoundaryScheme boundary)
    : geometry_(geometry), collision_(std::move(collision)), boundary_(boundary) {
    const std::int64_t N = geometry.cells();
    f_.resize(std::size_t(kQ) * N);
    // Fluid at rest, rho = 1, in the natural layout (what an odd step leaves behind).
#pragma omp parallel for schedule(static)
    for (std::int64_t c = 0; c < N; ++c)
        for (int i = 0; i < kQ; ++i) f_[i * N + c] = kW[i];
    const auto& links = geometry.links();
    even_slots_.reserve(links.size());
    odd_slots_.reserve(links.size());
    for (const auto& l : links) {
        const int i = l.dir, o = opposite(i);
        const std::int64_t xf = l.cell;
        const std::int64_t xs = geometry.neighbour(xf, kCx[i], kCy[i], kCz[i]);
        const std::int64_t xb = geometry.neighbour(xf, -kCx[i], -kCy[i], -kCz[i]);
        // After an even step the post-collision f_j of cell y sits in slot opposite(j) of y; after an
        // odd step it sits in slot j of y + c_j. The next sweep reads f_ib(x_f) from slot i of x_s
        // (odd) or from slot ib of x_f (even).
        even_slots_.push_back({o * N + xf, i * N + xf, o * N + xb, i * N + xs});
        odd_slots_.push_back({i * N + xs, o * N + xb, i * N + xf, o * N + xf});
    }
}

template <class Op, bool Odd, bool Measure>
void LatticeSolver::sweep(const Op& op, StepMeasure* m) {
    const int n = geometry_.n();
    const std::int64_t N = geometry_.cells();
    const std::uint8_t* solid = geometry_.solid().data();
    double* f = f_.data();
    const double gx = g_[0], gy = g_[1], gz = g_[2];
    double sx = 0, sy = 0, sz = 0, rs = 0, u2m = 0;
    double rmin = std::numeric_limits<double>::infinity(), rmax = -rmin;
    // Small boxes run on one thread: below ~1e5 cells the fork-join cost outweighs the sweep.
#pragma omp parallel for collapse(2) schedule(static) reduction(+ : sx, sy, sz, rs) reduction(min : rmin) \
    reduction(max : rmax, u2m) if (N > kParallelCells)
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y) {
            // Row offsets of the 19 neighbours, read side (x - c_i) and write side (x + c_i).
            std::int64_t rd[kQ], wr[kQ];
            for (int i = 0; i < kQ; ++i) {
                const int o = opposite(i);
                rd[i] = o * N + ((std::int64_t((z - kCz[i] + n) % n) * n + (y - kCy[i] + n) % n) * n);
                wr[i] = i * N + ((std::int64_t((z + kCz[i] + n) % n) * n + (y + kCy[i] + n) % n) * n);
            }
            const std::int64_t row = (std::int64_t(z) * n + y) * n;
            for (int x = 0; x < n; ++x) {
                const std::int64_t c = row + x;
                if (solid[c]) continue;
                double fc[kQ];
                if constexpr (Odd) {
                    const bool edge = x == 0 || x == n - 1;
                    for (int i = 0; i < kQ; ++i) {
                        const int xr = edge ? (x - kCx[i] + n) % n : x - kCx[i];
                        fc[i] = f[rd[i] + xr];
                    }
                } else {
                    for (int i = 0; i < kQ; ++i) fc[i] = f[i * N + c];
                }
                const CellMoments mo = op.collide(fc, gx, gy, gz);
                if constexpr (Odd) {
                    const bool edge = x == 0 || x == n - 1;
                    for (int i = 0; i < kQ; ++i) {
                        const int xw = edge ? (x + kCx[i] + n) % n : x + kCx[i];
                        f[wr[i] + xw] = fc[i];
                    }
                } else {
                    for (int i = 0; i < kQ; ++i) f[opposite(i) * N + c] = fc[i];
                }
                if constexpr (Measure) {
                    sx += mo.ux;
                    sy += mo.uy;
                    sz += mo.uz;
                    rs += mo.rho;
                    rmin = std::min(rmin, mo.rho);
                    rmax = std::max(rmax, mo.rho);
                    u2m = std::max(u2m, mo.ux * mo.ux + mo.uy * mo.uy + mo.uz * mo.uz);
                    if (!std::isfinite(mo.rho + mo.ux + mo.uy + mo.uz)) u2m = std::numeric_limits<double>::infinity();
                }
            }
        }
    if constexpr (Measure) {
        m->u_sum = {sx, sy, sz};
        m->rho_sum = rs;
        m->rho_min = rmin;
        m->rho_max = rmax;
        m->u2_max = u2m;
    }
}

void LatticeSolver::boundary_pass(bool after_odd, StepMeasure* m) {
    const auto& links = geometry_.links();
    const auto& slots = after_odd ? odd_slots_ : even_slots_;
    double* f = f_.data();
    const BoundaryScheme scheme = boundary_;
    const std::int64_t L = std::int64_t(links.size());
    auto value = [&](std::int64_t k, double& out_star) {
        const LinkSlots& s = slots[k];
        const BoundaryLink& l = links[k];
        const double a = f[s.fi_star];
        out_star = a;
        if (scheme == BoundaryScheme::BounceBack) return a;
        const double q = l.q;
        if (scheme == BoundaryScheme::CentralLinear)
            return l.behind_is_fluid ? a + (1 - 2 * q) / (1 + 2 * q) * (f[s.fi_behind] - f[s.fib_star]) : a;
        if (q < 0.5) return l.behind_is_fluid ? 2 * q * a + (1 - 2 * q) * f[s.fi_behind] : a;
        return a / (2 * q) + (2 * q - 1) / (2 * q) * f[s.fib_star];
    };
    if (!m) {
        // Reads and writes of different links never touch the same slot (lattice_solver.hpp).
#pragma omp parallel for schedule(static) if (L > kParallelCells / 4)
        for (std::int64_t k = 0; k < L; ++k) {
            double star;
            f[slots[k].write] = value(k, star);
        }
        return;
    }
    m->force.assign(geometry_.spheres(), {0, 0, 0});
    for (std::int64_t k = 0; k < L; ++k) {
        double star;
        const double v = value(k, star);
        f[slots[k].write] = v;
        const int i = links[k].dir;
        auto& F = m->force[links[k].sphere];
        F[0] += (star + v) * kCx[i];
        F[1] += (star + v) * kCy[i];
        F[2] += (star + v) * kCz[i];
    }
}

void LatticeSolver::step(StepMeasure* m) {
    const bool odd = (steps_ % 2) == 1;
    std::visit(
        [&](const auto& op) {
            using Op = std::decay_t<decltype(op)>;
            if (odd) {
                if (m) sweep<Op, true, true>(op, m);
                else sweep<Op, true, false>(op, m);
            } else {
                if (m) sweep<Op, false, true>(op, m);
                else sweep<Op, false, false>(op, m);
            }
        },
        collision_);
    boundary_pass(odd, m);
    ++steps_;
}

void LatticeSolver::add_mass(double delta) {
    const std::int64_t N = geometry_.cells();
    const std::uint8_t* solid = geometry_.solid().data();
    // w_i = w_opposite(i), so the update is the same in the natural and the swapped layout.
#pragma omp parallel for schedule(static) if (N > kParallelCells)
    for (std::int64_t c = 0; c < N; ++c)
        if (!solid[c])
            for (int i = 0; i < kQ; ++i) f_[i * N + c] += kW[i] * delta;
}

void LatticeSolver::advance(long steps) {
    for (long s = 0; s < steps; ++s) step(nullptr);
}

StepMeasure LatticeSolver::advance_measured() {
    StepMeasure m;
    step(&m);
    return m;
}

}  // namespace mlf::lbm
