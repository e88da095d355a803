#include "lbm/lattice_solver.hpp"

#include <fmt/format.h>

#include "core/errors.hpp"
#include "lbm/packed_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

// Masked vectors for the last cells of a run need AVX-512F and VL (256-bit masked operations).
#if defined(__AVX512F__) && defined(__AVX512VL__)
#define MLF_LBM_MASKED_TAIL 1
#include <immintrin.h>
#endif

namespace mlf::lbm {

namespace {
constexpr std::int64_t kParallelCells = 100000;

// Wall closures (boundary.hpp) for the population f_ib(x_f, t+1) coming out of link (x_f, i),
// from a = f_i*(x_f), b = f_i*(x_f - c_i) and t = f_ib*(x_f): bounce-back (and the fallback of
// the interpolated schemes where x_f - c_i is solid) copies a; CLI a + c1 (b - t) with
// c1 = (1 - 2q)/(1 + 2q); Bouzidi c1 a + c2 b (q < 1/2: c1 = 2q, c2 = 1 - 2q) or a/c1 + c2 t
// (q >= 1/2: c1 = 2q, c2 = (2q - 1)/(2q)); c2 is computed from c1 (the same doubles).
enum : std::uint8_t { kWallCopy, kWallCentral, kWallBouzidiNear, kWallBouzidiFar };
inline double wall_value(std::uint8_t mode, double c1, double a, double b, double t) {
    switch (mode) {
        case kWallCentral: return a + c1 * (b - t);
        case kWallBouzidiNear: return c1 * a + (1 - c1) * b;
        case kWallBouzidiFar: return a / c1 + (c1 - 1) / c1 * t;
        default: return a;
    }
}
// Software prefetch distance along a stream, in doubles (4 cache lines). The hardware prefetcher
// does not keep 19 (even step) or 38 (odd step) streams ahead on its own: measured on the 2-core
// EPYC VM, 32 doubles ahead lifts the empty 128^3 box from ~47 to ~90 MLUPS on one core; 16 to
// 64 perform alike.
constexpr int kPrefetch = 32;
// The same for the link records and copies, in links (a few cache lines).
constexpr int kPrefetchLinks = 16;

}  // namespace

// Distance in doubles between the 19 population arrays. With a plain stride of N cells (N = 128^3
// = 2^21) all 19 read and 19 write streams of a row start at the same offset modulo 4 KiB, so they
// fall into the same L1 set and the same 4K-alias class, and the 8-way L1 thrashes. A stride of a
// multiple of 512 doubles plus 9 cache lines (576 B) gives the 19 streams 19 different sets.
std::int64_t population_stride(std::int64_t cells) {
    constexpr std::int64_t kPage = 512, kShift = 72;
    return (cells + kPage - 1) / kPage * kPage + kShift;
}

Storage resolve_storage(Storage requested, double solid_fraction, const CollisionModel& collision) {
    const bool two_rate = !std::holds_alternative<Mrt>(collision);
    if (requested == Storage::Dense || !two_rate || !PackedLattice::available()) return Storage::Dense;
    if (requested == Storage::Packed) return Storage::Packed;
    return solid_fraction > kPackedSolidFraction ? Storage::Packed : Storage::Dense;
}

const char* storage_name(Storage s) {
    switch (s) {
        case Storage::Dense: return "dense";
        case Storage::Packed: return "packed";
        default: return "auto";
    }
}

LatticeSolver::~LatticeSolver() = default;
LatticeSolver::LatticeSolver(LatticeSolver&&) noexcept = default;

const double* LatticeSolver::populations() const { return packed_ ? packed_->populations() : f_.data(); }
std::int64_t LatticeSolver::stride() const { return packed_ ? packed_->stride() : stride_; }

std::pair<std::int64_t, std::int64_t> LatticeSolver::plane_span(int z) const {
    if (packed_) return {packed_->plane_first(z), packed_->plane_count(z)};
    const std::int64_t A = std::int64_t(geometry_.n()) * geometry_.n();
    return {z * A, A};
}

std::int64_t LatticeSolver::memory_bytes() const {
    if (packed_) return packed_->bytes();
    return std::int64_t(kQ) * stride_ * 8 + geometry_.cells() + std::int64_t(spans_.size()) * 32 +
           std::int64_t(wall_slots_[0].size()) * 88;
}

std::array<double, 3> StepMeasure::total_force() const {
    std::array<double, 3> t{0, 0, 0};
    for (const auto& f : force)
        for (int k = 0; k < 3; ++k) t[k] += f[k];
    return t;
}

void StepMeasure::sum_planes(int spheres) {
    u_sum = {0, 0, 0};
    rho_sum = 0;
    for (const auto& p : plane_sums) {
        for (int k = 0; k < 3; ++k) u_sum[k] += p[k];
        rho_sum += p[3];
    }
    force.assign(std::size_t(spheres), {0, 0, 0});
    for (const auto& p : plane_forces)
        for (int k = 0; k < 3; ++k) force[std::size_t(p.sphere)][k] += p.f[k];
}

bool StepMeasure::finite() const {
    return std::isfinite(rho_sum) && std::isfinite(u_sum[0]) && std::isfinite(u_sum[1]) && std::isfinite(u_sum[2]) &&
           std::isfinite(u2_max);
}

LatticeSolver::LatticeSolver(const VoxelGeometry& geometry, CollisionModel collision, BoundaryScheme boundary,
                             Storage storage)
    : geometry_(geometry), collision_(std::move(collision)), boundary_(boundary) {
    // (A lattice too large for the packed storage's 32-bit link offsets runs dense unless the
    // packed storage is asked for by name, which then fails with the reason.)
    if (resolve_storage(storage, geometry.voxel_solid_fraction(), collision_) == Storage::Packed &&
        (storage == Storage::Packed || PackedLattice::fits(geometry))) {
        packed_ = std::make_unique<PackedLattice>(geometry, boundary);
        return;
    }
    const std::int64_t N = geometry.cells();
    stride_ = population_stride(N);
    const std::int64_t S = stride_;
    f_ = HugePageBuffer(std::size_t(kQ) * S);
    // Fluid at rest, rho = 1, in the natural layout (what an odd step leaves behind).
#pragma omp parallel for schedule(static)
    for (std::int64_t c = 0; c < N; ++c)
        for (int i = 0; i < kQ; ++i) f_[i * S + c] = kW[i];
    // Runs of consecutive fluid cells along x, row by row (the sweep's work list).
    const int n = geometry.n();
    const std::uint8_t* solid = geometry.solid().data();
    const auto& links = geometry.links();
    // Links come in cell order, the order of the spans.
    std::int32_t next_link = 0;
    auto links_below = [&](std::int64_t cell) {
        while (next_link < std::int32_t(links.size()) && links[std::size_t(next_link)].cell < cell) ++next_link;
        return next_link;
    };
    for (int z = geometry.z_own(); z < geometry.z_own() + geometry.own_planes(); ++z)
        for (int y = 0; y < n; ++y) {
            const std::int64_t row = (std::int64_t(z) * n + y) * n;
            for (int x = 0; x < n;) {
                if (solid[row + x]) {
                    ++x;
                    continue;
                }
                const int x0 = x;
                while (x < n && !solid[row + x]) ++x;
                const std::int32_t l0 = links_below(row + x0);
                spans_.push_back({row, z, y, x0, x, l0, links_below(row + x)});
            }
        }
    // Offsets into f_ of the two slots a sweep touches for link (x_f, i), per parity of the sweep:
    // B where x_f reads f_i (streamed from x_f - c_i) and writes f_ib*, T where it reads f_ib (the
    // wall population) and writes f_i*. Even sweep: slots i and ib of x_f; odd sweep: slot ib of
    // x_f - c_i and slot i of x_f + c_i.
    if (std::uint64_t(kQ) * std::uint64_t(S) > std::numeric_limits<std::uint32_t>::max())
        throw SolverError(fmt::format("lattice of {}^3 cells: the boundary-link tables address at most 2^32 "
                                      "populations (about 600^3 cells); use a smaller box",
                                      n));
    for (auto& w : wall_slots_) w.reserve(links.size());
    for (const auto& l : links) {
        const int i = l.dir, o = opposite(i);
        const std::int64_t xf = l.cell;
        const std::int64_t xs = geometry.neighbour(xf, kCx[i], kCy[i], kCz[i]);
        const std::int64_t xb = geometry.neighbour(xf, -kCx[i], -kCy[i], -kCz[i]);
        const std::int32_t x = std::int32_t(xf % n);
        // The closure of boundary.hpp per scheme and link, coefficients as the formulas write them.
        const double q = l.q;
        std::uint8_t mode = kWallCopy;
        double c1 = 0;
        if (boundary == BoundaryScheme::CentralLinear && l.behind_is_fluid) {
            mode = kWallCentral;
            c1 = (1 - 2 * q) / (1 + 2 * q);
        } else if (boundary == BoundaryScheme::Bouzidi && q < 0.5 && l.behind_is_fluid) {
            mode = kWallBouzidiNear;
            c1 = 2 * q;
        } else if (boundary == BoundaryScheme::Bouzidi && q >= 0.5) {
            mode = kWallBouzidiFar;
            c1 = 2 * q;
        }
        wall_slots_[0].push_back({std::uint32_t(i * S + xf), std::uint32_t(o * S + xf), x, mode, c1});
        wall_slots_[1].push_back({std::uint32_t(o * S + xb), std::uint32_t(i * S + xs), x, mode, c1});
    }
    wall_copy_.assign(2 * links.size(), 0.0);
    span_sums_.assign(spans_.size(), {0, 0, 0, 0});
}

namespace {
// Per-thread sums of one measured sweep.
struct SweepSums {
    double sx = 0, sy = 0, sz = 0, rs = 0, u2m = 0;
    double rmin = std::numeric_limits<double>::infinity(), rmax = -std::numeric_limits<double>::infinity();
};

// One cell: gather from src[i][xr_off[i]], collide, scatter to dst[i][xw_off[i]]. Used for the
// cells of a row whose neighbours wrap around, the short tail of a run, and operators without a
// vector kernel (MRT).
template <class Op, bool Measure>
inline void update_cell(const Op& op, double* const* src, double* const* dst, std::int64_t xr_off[], std::int64_t xw_off[],
                        double gx, double gy, double gz, double& sx, double& sy, double& sz, double& rs, double& u2m,
                        double& rmin, double& rmax) {
    double fc[kQ];
#pragma GCC unroll 19
    for (int i = 0; i < kQ; ++i) fc[i] = src[i][xr_off[i]];
    const CellMoments mo = op.collide(fc, gx, gy, gz);
#pragma GCC unroll 19
    for (int i = 0; i < kQ; ++i) dst[i][xw_off[i]] = fc[i];
    if constexpr (Measure) {
        sx += mo.ux;
        sy += mo.uy;
        sz += mo.uz;
        rs += mo.rho;
        rmin = std::min(rmin, mo.rho);
        rmax = std::max(rmax, mo.rho);
        const double u2 = mo.ux * mo.ux + mo.uy * mo.uy + mo.uz * mo.uz;
        // A non-finite value makes u2 NaN; max() would drop it, so map it to +inf.
        u2m = std::max(u2m, u2 == u2 ? u2 : std::numeric_limits<double>::infinity());
    }
}
template <class Op>
concept TwoRate = requires(const Op& op) { op.rate_plus(); };

// The interior x0 <= x < x1 of a fluid run (no wrap-around). Two-rate operators (TRT, BGK) take
// 8 cells at a time with GCC vector types; population i of neighbouring cells is one unaligned
// vector load from the read stream of direction i and one store to its write stream; `shift` = 1
// on odd steps offsets the read stream by -c_i,x and the write stream by +c_i,x. The last 1-7
// cells of a run are one masked vector with AVX-512 (lanes past the run load the rest state and
// store nothing), else 4 cells and the remainder cell by cell. Other operators go cell by cell.
// before(x_end) runs ahead of the cells below x_end, after(x_end) once they are done.
// Prefetches aim kPrefetch doubles ahead; past x_skip (the end of the run) they skip `gap` cells,
// the solid cells up to the next run, whose lines the sweep does not need.
template <class Op, bool Measure, class Before, class After>
inline void interior_run(const Op& op, double* const* src, double* const* dst, int shift, int x0, int x1, int x_skip,
                         std::int64_t gap, double gx, double gy, double gz, SweepSums& acc, const Before& before,
                         const After& after) {
    int x = x0;
    if constexpr (TwoRate<Op>) {
        const double wp = op.rate_plus(), wm = op.rate_minus();
        const double* rd[kQ];
        double* wr[kQ];
        for (int i = 0; i < kQ; ++i) {
            rd[i] = src[i] - shift * kCx[i];
            wr[i] = dst[i] + shift * kCx[i];
        }
        // `count` cells from x in a vector of `lanes`: one unaligned (or masked) vector load per
        // read stream, the collision, one store per write stream.
        auto cells = [&]<int lanes, bool Masked>(std::integral_constant<int, lanes>, std::bool_constant<Masked>,
                                                  int count) {
            using V = VecOf<lanes>;
            V F[kQ];  // fully unrolled loops keep F in registers (32 with AVX-512VL)
#ifdef MLF_LBM_MASKED_TAIL
            const __mmask8 mask = __mmask8((1u << count) - 1);
#endif
            const std::int64_t ahead = x + kPrefetch < x_skip ? x + kPrefetch : x + kPrefetch + gap;
#pragma GCC unroll 19
            for (int i = 0; i < kQ; ++i) {
                __builtin_prefetch(rd[i] + ahead);
                if constexpr (Masked) {
#ifdef MLF_LBM_MASKED_TAIL
                    if constexpr (lanes == 8) F[i] = V(_mm512_mask_loadu_pd(_mm512_set1_pd(kW[i]), mask, rd[i] + x));
                    else F[i] = V(_mm256_mask_loadu_pd(_mm256_set1_pd(kW[i]), mask, rd[i] + x));
#endif
                } else {
                    std::memcpy(&F[i], rd[i] + x, sizeof(V));
                }
            }
            V rho, ux, uy, uz;
            collide_two_rate(F, gx, gy, gz, wp, wm, rho, ux, uy, uz);
#pragma GCC unroll 19
            for (int i = 0; i < kQ; ++i) {
                if constexpr (Masked) {
#ifdef MLF_LBM_MASKED_TAIL
                    if constexpr (lanes == 8) _mm512_mask_storeu_pd(wr[i] + x, mask, __m512d(F[i]));
                    else _mm256_mask_storeu_pd(wr[i] + x, mask, __m256d(F[i]));
#endif
                } else {
                    std::memcpy(wr[i] + x, &F[i], sizeof(V));
                }
            }
            if constexpr (Measure) {
                for (int b = 0; b < (Masked ? count : lanes); ++b) {
                    acc.sx += ux[b];
                    acc.sy += uy[b];
                    acc.sz += uz[b];
                    acc.rs += rho[b];
                    acc.rmin = std::min(acc.rmin, rho[b]);
                    acc.rmax = std::max(acc.rmax, rho[b]);
                    const double u2 = ux[b] * ux[b] + uy[b] * uy[b] + uz[b] * uz[b];
                    acc.u2m = std::max(acc.u2m, u2 == u2 ? u2 : std::numeric_limits<double>::infinity());
                }
            }
            x += Masked ? count : lanes;
        };
        using Eight = std::integral_constant<int, 8>;
        while (x + 8 <= x1) {
            before(x + 16);  // one vector ahead: its stores settle before the loads
            cells(Eight{}, std::false_type{}, 8);
        }
#ifdef MLF_LBM_MASKED_TAIL
        if (x < x1) {  // 4 lanes cost about half of 8 (two 256-bit halves per 512-bit operation)
            before(x1);
            if (x1 - x <= 4) cells(std::integral_constant<int, 4>{}, std::true_type{}, x1 - x);
            else cells(Eight{}, std::true_type{}, x1 - x);
            after(x);
        }
#else
        if (x + 4 <= x1) {
            before(x + 4);
            cells(std::integral_constant<int, 4>{}, std::false_type{}, 4);
            after(x);
        }
#endif
    }
    std::int64_t ro[kQ], wo[kQ];
    for (; x < x1; ++x) {
        for (int i = 0; i < kQ; ++i) {
            ro[i] = x - shift * kCx[i];
            wo[i] = x + shift * kCx[i];
        }
        before(x + 1);
        update_cell<Op, Measure>(op, src, dst, ro, wo, gx, gy, gz, acc.sx, acc.sy, acc.sz, acc.rs, acc.u2m, acc.rmin,
                                 acc.rmax);
    }
    after(x1);  // the run's data are still in L1
}
}  // namespace

// The fused stream-collide-boundary sweep over the fluid runs of every row (spans_, an OpenMP
// static schedule): no solid test and no branch per cell; the 19 read and 19 write streams of a
// row are unit-stride in x, so the interior of a run goes 8 cells per vector operation
// (interior_run); only cells at x = 0 and x = n-1 (whose neighbours wrap) take the scalar path.
// Even step: read slot i of the cell, write slot opposite(i) of the cell. Odd step: read slot
// opposite(i) of x - c_i, write slot i of x + c_i. Different cells never touch the same slot, so
// the loop carries no dependence. The boundary links of a run (lattice_solver.hpp), one vector
// of cells ahead: the closure from the saved f_i*(x_f), f_ib*(x_f) and b (slot B, what x_f
// streams in as f_i) goes to slot T, which x_f then streams in as f_ib. After the cells, the
// collision of x_f has left the new f_i* in T and the new f_ib* in B (the AA pattern reads and
// writes the same slots), which the sweep saves for the next step. Only x_f reads or writes B
// and T in a sweep, so the links need no ordering beyond their own cell's.
template <class Op, bool Odd, bool Measure>
void LatticeSolver::sweep(const Op& op, StepMeasure* m) {
    const int n = geometry_.n(), nz = geometry_.nz();
    const std::int64_t N = geometry_.cells(), P = stride_;
    double* const f = f_.data();
    const double gx = g_[0], gy = g_[1], gz = g_[2];
    const std::int64_t S = std::int64_t(spans_.size());
    const WallSlots* const slots = wall_slots_[Odd ? 1 : 0].data();
    double* const copy = wall_copy_.data();
    const bool pending = wall_pending_;
    SweepSums tot;
    // Small boxes run on one thread: below ~1e5 cells the fork-join cost outweighs the sweep.
#pragma omp parallel if (N > kParallelCells)
    {
        SweepSums acc;
        double* src[kQ];
        double* dst[kQ];
        std::int64_t nb[3][3];  // row index of (0, y + dy, z + dz) at nb[dz + 1][dy + 1]
        std::int64_t row = -1;
        auto wrap = [n](int x) { return x < 0 ? x + n : (x >= n ? x - n : x); };
        auto wrap_z = [nz](int z) { return z < 0 ? z + nz : (z >= nz ? z - nz : z); };
#pragma omp for schedule(static) nowait
        for (std::int64_t k = 0; k < S; ++k) {
            const Span sp = spans_[std::size_t(k)];
            if (sp.row != row) {  // stream pointers once per row (a row may hold several runs)
                row = sp.row;
                for (int dz = -1; dz <= 1; ++dz)
                    for (int dy = -1; dy <= 1; ++dy)
                        nb[dz + 1][dy + 1] = (std::int64_t(wrap_z(sp.z + dz)) * n + wrap(sp.y + dy)) * n;
                for (int i = 0; i < kQ; ++i) {
                    const int o = opposite(i);
                    if constexpr (Odd) {
                        src[i] = f + o * P + nb[1 - kCz[i]][1 - kCy[i]];
                        dst[i] = f + i * P + nb[1 + kCz[i]][1 + kCy[i]];
                    } else {
                        src[i] = f + i * P + row;
                        dst[i] = f + o * P + row;
                    }
                }
            }
            // The boundary links of the run, in x order: `ahead` = the first whose wall population
            // is still to be written, `behind` = the first whose copies are still to be saved.
            std::int32_t ahead = sp.link0, behind = sp.link0;
            auto before = [&](int x_end) {
                for (; ahead < sp.link1 && slots[ahead].x < x_end; ++ahead) {
                    const WallSlots& w = slots[ahead];
                    __builtin_prefetch(slots + ahead + kPrefetchLinks);
                    __builtin_prefetch(copy + 2 * (ahead + kPrefetchLinks));
                    if (pending) f[w.t] = wall_value(w.mode, w.c1, copy[2 * ahead], f[w.b], copy[2 * ahead + 1]);
                }
            };
            auto after = [&](int x_end) {
                for (; behind < sp.link1 && slots[behind].x < x_end; ++behind) {
                    copy[2 * behind] = f[slots[behind].t];      // f_i*(x_f)
                    copy[2 * behind + 1] = f[slots[behind].b];  // f_ib*(x_f)
                }
            };
            std::int64_t ro[kQ], wo[kQ];
            auto edge_cell = [&](int x) {
                for (int i = 0; i < kQ; ++i) {
                    ro[i] = Odd ? wrap(x - kCx[i]) : x;
                    wo[i] = Odd ? wrap(x + kCx[i]) : x;
                }
                before(x + 1);
                update_cell<Op, Measure>(op, src, dst, ro, wo, gx, gy, gz, acc.sx, acc.sy, acc.sz, acc.rs, acc.u2m,
                                         acc.rmin, acc.rmax);
                after(x + 1);
            };
            // Even steps touch only the cell's own slots, so a whole run is interior; odd steps
            // wrap around at x = 0 and x = n-1.
            int x0 = sp.x0, x1 = sp.x1;
            const bool first = Odd && x0 == 0;
            if (first) ++x0;
            const bool last = Odd && x1 == n && x1 > x0;
            if (last) --x1;
            if (first) edge_cell(0);
            // The next run starts `gap` cells after this one in the frame of this row's streams
            // (exactly on even steps; on odd steps unless the next row wraps around).
            const std::int64_t gap =
                k + 1 < S ? spans_[std::size_t(k + 1)].row + spans_[std::size_t(k + 1)].x0 - sp.row - sp.x1 : 0;
            interior_run<Op, Measure>(op, src, dst, Odd ? 1 : 0, x0, x1, sp.x1, gap, gx, gy, gz, acc, before, after);
            if (last) edge_cell(n - 1);
            if constexpr (Measure) {  // the span's own sums (StepMeasure: a fixed order)
                span_sums_[std::size_t(k)] = {acc.sx, acc.sy, acc.sz, acc.rs};
                acc.sx = acc.sy = acc.sz = acc.rs = 0;
            }
        }
        if constexpr (Measure) {
#pragma omp critical(lbm_sweep_sums)
            {
                tot.rmin = std::min(tot.rmin, acc.rmin);
                tot.rmax = std::max(tot.rmax, acc.rmax);
                tot.u2m = std::max(tot.u2m, acc.u2m);
            }
        }
    }
    if constexpr (Measure) {
        m->plane_sums.assign(std::size_t(geometry_.own_planes()), {0, 0, 0, 0});
        for (std::size_t k = 0; k < spans_.size(); ++k) {
            auto& p = m->plane_sums[std::size_t(spans_[k].z - geometry_.z_own())];
            for (int j = 0; j < 4; ++j) p[std::size_t(j)] += span_sums_[k][std::size_t(j)];
        }
        m->rho_min = tot.rmin;
        m->rho_max = tot.rmax;
        m->u2_max = tot.u2m;
    }
}

void LatticeSolver::materialise(StepMeasure* m) {
    if (!wall_pending_) return;
    wall_pending_ = false;
    // The slots of the next sweep, whose parity is that of steps_.
    const WallSlots* const slots = wall_slots_[steps_ % 2].data();
    double* const f = f_.data();
    const double* const copy = wall_copy_.data();
    const std::int64_t L = std::int64_t(wall_slots_[0].size());
    auto value = [&](std::int64_t k) {
        return wall_value(slots[k].mode, slots[k].c1, copy[2 * k], f[slots[k].b], copy[2 * k + 1]);
    };
    if (!m) {
        // Reads and writes of different links never touch the same slot (lattice_solver.hpp).
#pragma omp parallel for schedule(static) if (L > kParallelCells / 4)
        for (std::int64_t k = 0; k < L; ++k) f[slots[k].t] = value(k);
        return;
    }
    const auto& links = geometry_.links();
    PlaneForceSum sum(geometry_, *m);
    for (std::int64_t k = 0; k < L; ++k) {
        const double star = copy[2 * k];
        const double v = value(k);
        f[slots[k].t] = v;
        sum.add(links[std::size_t(k)], star + v);
    }
    sum.finish();
}

PlaneForceSum::PlaneForceSum(const VoxelGeometry& g, StepMeasure& m)
    : g_(g), m_(m), plane_cells_(std::int64_t(g.n()) * g.n()), F_(std::size_t(g.spheres()), {0, 0, 0}),
      in_plane_(std::size_t(g.spheres()), 0) {
    m_.plane_forces.clear();
}

void PlaneForceSum::add(const BoundaryLink& l, double star_plus_value) {
    if (int(l.cell / plane_cells_) != plane_) {
        flush();
        plane_ = int(l.cell / plane_cells_);
    }
    const int i = l.dir;
    auto& Fs = F_[std::size_t(l.sphere)];
    if (!in_plane_[std::size_t(l.sphere)]) {
        in_plane_[std::size_t(l.sphere)] = 1;
        touched_.push_back(l.sphere);
    }
    Fs[0] += star_plus_value * kCx[i];
    Fs[1] += star_plus_value * kCy[i];
    Fs[2] += star_plus_value * kCz[i];
}

void PlaneForceSum::flush() {
    std::sort(touched_.begin(), touched_.end());
    for (int s : touched_) {
        m_.plane_forces.push_back({g_.z_begin() + plane_ - g_.z_own(), s, F_[std::size_t(s)]});
        F_[std::size_t(s)] = {0, 0, 0};
        in_plane_[std::size_t(s)] = 0;
    }
    touched_.clear();
}

void LatticeSolver::step(StepMeasure* m) {
    const bool odd = (steps_ % 2) == 1;
    if (packed_) {
        std::visit(
            [&](const auto& op) {
                if constexpr (TwoRate<std::decay_t<decltype(op)>>)
                    packed_->sweep(odd, op.rate_plus(), op.rate_minus(), g_, m);
            },
            collision_);
        if (exchange_) exchange_(packed_->populations(), packed_->stride(), odd);
        ++steps_;
        if (m) {
            packed_->materialise(steps_ % 2 == 1, m);
            m->sum_planes(geometry_.spheres());
        }
        return;
    }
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
    if (exchange_) exchange_(f_.data(), stride_, odd);
    wall_pending_ = true;
    ++steps_;
    if (m) {
        materialise(m);
        m->sum_planes(geometry_.spheres());
    }
}

void LatticeSolver::add_mass(double delta) {
    if (packed_) {
        packed_->add_mass(delta, steps_ % 2 == 1);
        return;
    }
    materialise(nullptr);
    const std::int64_t N = geometry_.cells();
    const std::uint8_t* solid = geometry_.solid().data();
    // w_i = w_opposite(i), so the update is the same in the natural and the swapped layout.
#pragma omp parallel for schedule(static) if (N > kParallelCells)
    for (std::int64_t c = 0; c < N; ++c)
        if (!solid[c])
            for (int i = 0; i < kQ; ++i) f_[i * stride_ + c] += kW[i] * delta;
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
