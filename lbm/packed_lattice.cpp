#include "lbm/packed_lattice.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "lbm/collision_trt.hpp"
#include "lbm/d3q19.hpp"
#include "lbm/lattice_solver.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif
#if defined(__AVX512F__) && defined(__AVX512VL__)
#define MLF_LBM_PACKED 1
#include <immintrin.h>
#endif

namespace mlf::lbm {

namespace {
constexpr std::int64_t kParallelCells = 100000;
// Software prefetch distance along the population streams, in doubles (as the dense sweep).
constexpr int kPrefetch = 32;
constexpr int kDirs = kQ - 1;  // the moving directions 1..18
// The same for the links' streams (p, beta, ...), in links (~5 per group of 8 cells): 6 groups ahead.
constexpr int kPrefetchLinks = 32;
// Even sweeps take the links' wall populations one block of kBlock groups ahead (their scattered
// stores long settled when the block's loads come) and prefetch the populations kPrefetchEven
// doubles ahead, so that the block ahead is in cache when its links are gathered.
constexpr int kBlock = 4;
constexpr int kPrefetchEven = 64;

// The closures of boundary.hpp as the packed storage evaluates them: the wall population of link
// (x_f, i) is w = p + beta b with p = alpha a + gamma t (a = f_i*(x_f), t = f_ib*(x_f) after the
// collision, b = f_i(x_f, t+1) the population x_f receives from x_f - c_i). Bounce-back: w = a.
// CLI: w = a + c1 (b - t), c1 = (1 - 2q)/(1 + 2q) (0 where x_f - c_i is solid). Bouzidi:
// w = 2q a + (1 - 2q) b for q < 1/2 (the copy a where x_f - c_i is solid), a / 2q + (2q - 1)/2q t
// for q >= 1/2.
struct LinkCoefficients {
    double alpha, beta, gamma;
};
LinkCoefficients link_coefficients(BoundaryScheme scheme, const BoundaryLink& l) {
    const double q = l.q;
    if (scheme == BoundaryScheme::CentralLinear) {
        const double c1 = l.behind_is_fluid ? (1 - 2 * q) / (1 + 2 * q) : 0.0;
        return {1.0, c1, -c1};
    }
    if (scheme == BoundaryScheme::Bouzidi) {
        if (q >= 0.5) return {1 / (2 * q), 0.0, (2 * q - 1) / (2 * q)};
        if (l.behind_is_fluid) return {2 * q, 1 - 2 * q, 0.0};
    }
    return {1.0, 0.0, 0.0};
}
}  // namespace

// The even sweep's link slots are 32-bit offsets into the 19 population arrays: 19 strides of the
// stored fluid cells (each plane padded to 8 cells) below 2^31, about 113 million fluid cells.
bool PackedLattice::fits(const VoxelGeometry& geometry) {
    const auto& solid = geometry.solid();
    const std::int64_t fluid = std::count(solid.begin(), solid.end(), std::uint8_t(0));
    return geometry.cells() <= std::numeric_limits<std::int32_t>::max() &&
           std::int64_t(kQ) * population_stride(fluid + 8 * std::int64_t(geometry.nz())) <=
               std::numeric_limits<std::int32_t>::max();
}

bool PackedLattice::available() {
#ifdef MLF_LBM_PACKED
    return true;
#else
    return false;
#endif
}

PackedLattice::PackedLattice(const VoxelGeometry& geometry, BoundaryScheme boundary)
    : geometry_(geometry), boundary_(boundary) {
    const int n = geometry.n(), nz = geometry.nz();
    const std::int64_t N = geometry.cells();
    const std::uint8_t* solid = geometry.solid().data();
    if (!fits(geometry))
        throw SolverError(fmt::format("lattice of {} cells: the packed storage addresses its 19 population arrays "
                                      "with 32-bit offsets (about 113 million fluid cells); use the dense storage "
                                      "or more ranks",
                                      N));
    // Packed index of every fluid cell, row order; each stored plane padded to 8 cells.
    std::vector<std::int32_t> pk(std::size_t(N), -1);
    std::vector<std::int64_t> cell_of;
    cell_of.reserve(std::size_t(N));
    plane_begin_.assign(std::size_t(nz) + 1, 0);
    std::int64_t p = 0;
    for (int z = 0; z < nz; ++z) {
        plane_begin_[std::size_t(z)] = p;
        for (std::int64_t c = std::int64_t(z) * n * n; c < std::int64_t(z + 1) * n * n; ++c)
            if (!solid[c]) {
                pk[std::size_t(c)] = std::int32_t(p++);
                cell_of.push_back(c);
            }
        for (; p % 8; ++p) cell_of.push_back(-1);
    }
    plane_begin_[std::size_t(nz)] = p;
    stride_ = population_stride(p);
    const std::int64_t S = stride_;
    if (std::uint64_t(kQ) * std::uint64_t(S) > std::uint64_t(std::numeric_limits<std::int64_t>::max() / 2))
        throw SolverError("packed lattice too large");
    f_ = HugePageBuffer(std::size_t(kQ) * std::size_t(S));
    // First touch with the sweep's distribution over threads (rest state, rho = 1).
#pragma omp parallel for schedule(static)
    for (std::int64_t c = 0; c < S; ++c)
        for (int i = 0; i < kQ; ++i) f_[std::size_t(i * S + c)] = kW[i];

    own0_ = plane_begin_[std::size_t(geometry.z_own())];
    const std::int64_t own1 = plane_begin_[std::size_t(geometry.z_own() + geometry.own_planes())];
    groups_ = (own1 - own0_) / 8;
    const std::size_t G = std::size_t(groups_);
    valid_.assign(G, 0);
    kind_.assign(G, 0);
    dmask_.assign(G, 0);
    run_end_.assign(G, 0);
    lmask_.assign(G * kDirs, 0);
    link_begin_.assign(G, 0);
    meta_.assign(G, 0);
    run_first_.assign(G, 0);

    const auto& links = geometry.links();
    // The geometry link of (cell, dir): links come in cell order.
    auto geometry_link = [&](std::int64_t cell, int dir) {
        auto it = std::lower_bound(links.begin(), links.end(), cell,
                                   [](const BoundaryLink& l, std::int64_t c) { return l.cell < c; });
        for (; it != links.end() && it->cell == cell; ++it)
            if (it->dir == dir) return std::int32_t(it - links.begin());
        throw SolverError(fmt::format("packed lattice: no boundary link at cell {} direction {}", cell, dir));
    };
    packed_link_.assign(links.size(), -1);
    beta_.reserve(links.size());
    std::int32_t next_link = 0, run = -1;
    std::int32_t idx[kDirs][8];
    std::int32_t last_off[kDirs] = {};
    for (std::size_t g = 0; g < G; ++g) {
        const std::int64_t p0 = own0_ + 8 * std::int64_t(g);
        std::uint8_t valid = 0, ends = 0;
        for (int l = 0; l < 8; ++l) {
            const std::int64_t c = cell_of[std::size_t(p0 + l)];
            for (int k = 0; k < kDirs; ++k) idx[k][l] = -1;
            if (c < 0) continue;
            valid |= std::uint8_t(1u << l);
            const int x = int(c % n);
            if (x == 0 || solid[c - 1]) {  // starts a run
                ++run;
                run_z_.push_back(int(c / (std::int64_t(n) * n)));
                if (l == 0) clean_.push_back(std::int32_t(g));
            }
            if (l == 0 || !(valid & (1u << (l - 1)))) run_first_[g] = run;
            if (x == n - 1 || solid[c + 1]) ends |= std::uint8_t(1u << l);
            for (int k = 0; k < kDirs; ++k) {
                const std::int64_t y = geometry.neighbour(c, kCx[k + 1], kCy[k + 1], kCz[k + 1]);
                if (solid[y]) lmask_[g * kDirs + std::size_t(k)] |= std::uint8_t(1u << l);
                else idx[k][l] = pk[std::size_t(y)];
            }
        }
        if (!(valid & 1)) run_first_[g] = run + 1;  // (never: a group starts with a cell)
        valid_[g] = valid;
        run_end_[g] = ends;
        for (int k = 0; k < kDirs; ++k)
            if (lmask_[g * kDirs + std::size_t(k)]) dmask_[g] |= 1u << k;
        // The group's links, direction by direction, lanes in order.
        link_begin_[g] = next_link;
        for (int k = 0; k < kDirs; ++k)
            for (int l = 0; l < 8; ++l)
                if (lmask_[g * kDirs + std::size_t(k)] & (1u << l)) {
                    const std::int32_t gl = geometry_link(cell_of[std::size_t(p0 + l)], k + 1);
                    packed_link_[std::size_t(gl)] = next_link++;
                    // Slots i and opposite(i) of x_f, from the first own cell (the even sweep's
                    // gathers and scatters).
                    const std::int64_t rel = p0 + l - own0_;
                    slot_i_.push_back(std::int32_t((k + 1) * S + rel));
                    slot_ib_.push_back(std::int32_t(opposite(k + 1) * S + rel));
                    const LinkCoefficients c = link_coefficients(boundary, links[std::size_t(gl)]);
                    beta_.push_back(c.beta);
                    if (boundary == BoundaryScheme::Bouzidi) {
                        alpha_.push_back(c.alpha);
                        gamma_.push_back(c.gamma);
                    }
                }
        // Segments of a common offset per direction.
        int most = 0;
        std::int32_t off[kDirs][8];
        std::uint8_t msk[kDirs][8];
        int segs[kDirs];
        for (int k = 0; k < kDirs; ++k) {
            segs[k] = 0;
            for (int l = 0; l < 8; ++l) {
                if (idx[k][l] < 0) continue;
                const std::int32_t o = std::int32_t(idx[k][l] - (p0 + l));
                int s = 0;
                while (s < segs[k] && off[k][s] != o) ++s;
                if (s == segs[k]) {
                    off[k][s] = o;
                    msk[k][s] = 0;
                    ++segs[k];
                }
                msk[k][s] |= std::uint8_t(1u << l);
            }
            most = std::max(most, segs[k]);
        }
        // The group's segment table, appended to one stream in group order (so that the odd sweep
        // reads it sequentially, as it reads the populations).
        // A segment with no lane still gets an address the sweep touches anyway (the last offset
        // of its direction): a fully masked load measurably costs its line on the EPYC VM.
        meta_[g] = std::int32_t(meta_blob_.size());
        for (int k = 0; k < kDirs; ++k)
            if (segs[k]) last_off[k] = off[k][0];
        if (most <= 1) {
            kind_[g] = 0;
            for (int k = 0; k < kDirs; ++k) meta_blob_.push_back(last_off[k]);
        } else if (most == 2) {
            kind_[g] = 1;
            for (int s = 0; s < 2; ++s)
                for (int k = 0; k < kDirs; ++k) meta_blob_.push_back(s < segs[k] ? off[k][s] : last_off[k]);
            std::uint8_t masks[2 * kDirs + 4] = {};
            for (int s = 0; s < 2; ++s)
                for (int k = 0; k < kDirs; ++k) masks[s * kDirs + k] = s < segs[k] ? msk[k][s] : 0;
            for (int w = 0; w < (2 * kDirs + 3) / 4; ++w) {
                std::int32_t v;
                std::memcpy(&v, masks + 4 * w, 4);
                meta_blob_.push_back(v);
            }
        } else {
            kind_[g] = 2;
            for (int k = 0; k < kDirs; ++k)
                for (int l = 0; l < 8; ++l) meta_blob_.push_back(std::max(idx[k][l], std::int32_t(0)));
        }
    }
    link_begin_.push_back(next_link);  // the end of the last group's links
    if (std::size_t(next_link) != links.size())
        throw SolverError(fmt::format("packed lattice: {} of {} boundary links placed", next_link, links.size()));
    // At rest the wall populations are those of the rest state (what the dense storage's wall
    // slots hold at start): the first sweep takes them as given.
    wall_a_.assign(links.size(), 0.0);
    part_.assign(links.size(), 0.0);
    for (std::size_t k = 0; k < links.size(); ++k) part_[std::size_t(packed_link_[k])] = kW[links[k].dir];
    materialised_ = true;
    run_sums_.assign(run_z_.size(), {0, 0, 0, 0});
    // Where b of each link lies for the next sweep: even, slot i of x_f; odd, slot opposite(i) of
    // x_f - c_i when that is fluid (else b does not enter the closure).
    for (int par = 0; par < 2; ++par) b_slot_[par].assign(links.size(), -1);
    for (std::size_t k = 0; k < links.size(); ++k) {
        const BoundaryLink& l = links[k];
        const int i = l.dir;
        b_slot_[0][k] = i * S + pk[std::size_t(l.cell)];
        const std::int64_t xb = geometry.neighbour(l.cell, -kCx[i], -kCy[i], -kCz[i]);
        if (!solid[xb]) b_slot_[1][k] = opposite(i) * S + pk[std::size_t(xb)];
    }
}

std::int64_t PackedLattice::bytes() const {
    return std::int64_t(kQ) * stride_ * 8 + groups_ * (1 + 1 + 1 + kDirs + 4 + 4 + 4 + 4) +
           std::int64_t(run_z_.size()) * (4 + 32) +
           std::int64_t(meta_blob_.size()) * 4 +
           std::int64_t(beta_.size() + alpha_.size() + gamma_.size() + wall_a_.size() + part_.size()) * 8 +
           std::int64_t(slot_i_.size() + slot_ib_.size()) * 4 +
           std::int64_t(packed_link_.size()) * (4 + 16);
}

void PackedLattice::sweep(bool odd, double wp, double wm, const std::array<double, 3>& g, StepMeasure* m) {
    auto run = [&]<int Scheme>() {
        if (odd) m ? sweep_impl<true, true, Scheme>(wp, wm, g, m) : sweep_impl<true, false, Scheme>(wp, wm, g, m);
        else m ? sweep_impl<false, true, Scheme>(wp, wm, g, m) : sweep_impl<false, false, Scheme>(wp, wm, g, m);
    };
    switch (boundary_) {
        case BoundaryScheme::BounceBack: run.template operator()<kBounce>(); break;
        case BoundaryScheme::CentralLinear: run.template operator()<kCli>(); break;
        case BoundaryScheme::Bouzidi: run.template operator()<kBouzidi>(); break;
    }
    materialised_ = false;
}

template <bool Odd, bool Measure, int Scheme>
void PackedLattice::sweep_impl(double wp, double wm, const std::array<double, 3>& gv, StepMeasure* m) {
#ifdef MLF_LBM_PACKED
    using V = VecD8;
    double* const f = f_.data();
    const std::int64_t S = stride_;
    const std::int64_t G = groups_;
    const double gx = gv[0], gy = gv[1], gz = gv[2];
    // After a measured step or a mass correction the own slot holds the wall population itself.
    const bool add_b = !materialised_ && Scheme != kBounce;
    double* const A = wall_a_.data();
    double* const P = part_.data();
    const double* const Be = beta_.data();
    const double* const Al = alpha_.data();
    const double* const Ga = gamma_.data();
    struct Sums {
        double rmin = std::numeric_limits<double>::infinity(), rmax = -std::numeric_limits<double>::infinity(), u2m = 0;
    } tot;
#pragma omp parallel if (G * 8 > kParallelCells)
    {
        int T_ = 1, t = 0;
#ifdef _OPENMP
        T_ = omp_get_num_threads();
        t = omp_get_thread_num();
#endif
        // Thread chunks begin at groups that begin a run, so a run's sums stay on one thread.
        auto border = [&](int k) -> std::int64_t {
            if (k == 0) return 0;
            if (k == T_) return G;
            const auto it = std::lower_bound(clean_.begin(), clean_.end(), std::int32_t(k * G / T_));
            return it == clean_.end() ? G : *it;
        };
        const std::int64_t g0 = border(t), g1 = border(t + 1);
        Sums acc;
        double sx = 0, sy = 0, sz = 0, rs = 0;
        std::int32_t r_idx = g0 < G ? run_first_[std::size_t(g0)] : 0;
        // Per thread, odd sweeps: the wall populations of a group's links (merged into the
        // neighbour loads), then the group's post-collision populations.
        alignas(64) double W[kQ][8] = {};
        // A per-link coefficient of link direction k spread over the group's lanes.
        // (The expand from memory: 4-6 % faster sweeps on the EPYC VM than a masked load and a
        // register expand. The compress below stays register-to-register, then a masked store.)
        auto coef = [](const double* s, std::int32_t lb, __mmask8 mk) -> V {
            return V(_mm512_maskz_expandloadu_pd(mk, s + lb));
        };
        // p = alpha a + gamma t from the post-collision a = f_k*, t = f_opposite(k)* of the link cells;
        // ld(stream) gives the links' coefficients in the lanes of a (expanded per link direction
        // of a group in odd sweeps, eight consecutive links in even ones).
        auto part = [&](auto ld, V a, V tv) -> V {
            if constexpr (Scheme == kBounce) return a;
            else if constexpr (Scheme == kCli) return V(_mm512_fnmadd_pd(__m512d(ld(Be)), __m512d(tv), __m512d(a)));
            else return V(_mm512_fmadd_pd(__m512d(ld(Ga)), __m512d(tv), __m512d(ld(Al) * a)));
        };
        auto save = [&](double* s, std::int32_t lb, __mmask8 mk, V v) {
            const __mmask8 lo = __mmask8((1u << std::popcount(unsigned(mk))) - 1);
            _mm512_mask_storeu_pd(s + lb, lo, _mm512_maskz_compress_pd(mk, __m512d(v)));
        };
        auto prefetch_links = [&](std::int32_t lb) {
            __builtin_prefetch(P + lb + kPrefetchLinks);
            if constexpr (Scheme != kBounce) __builtin_prefetch(Be + lb + kPrefetchLinks);
            if constexpr (Scheme == kBouzidi) {
                __builtin_prefetch(Al + lb + kPrefetchLinks);
                __builtin_prefetch(Ga + lb + kPrefetchLinks);
            }
        };
        // The wall populations w = p + beta b, b = bf() (read only where it enters).
        auto wall = [&](auto ld, auto bf) -> V {
            const V pv = ld(P);
            if (!add_b) return pv;
            return V(_mm512_fmadd_pd(__m512d(ld(Be)), __m512d(bf()), __m512d(pv)));
        };
        // Even sweeps, per block of kBlock groups: the wall populations w = p + beta b of the
        // block's links, eight links per vector (b gathered from slot i of x_f, w scattered into
        // slot opposite(i), which nothing streamed into: its source x_f + c_i is solid), one block
        // ahead; after the block's cells, the next p = alpha a + gamma t from a = f_i*(x_f) and
        // t = f_ib*(x_f), gathered from slots opposite(i) and i. (One vector loop over a block's
        // links instead of one iteration per group and link direction: the even sweep ran 15 %
        // faster on the EPYC VM. The odd sweep's links stay per group: its wall populations enter
        // the neighbour loads, which a scatter just before them would stall.)
        double* const f0 = f + own0_;
        const std::int32_t* const SI = slot_i_.data();
        const std::int32_t* const SIB = slot_ib_.data();
        auto tail = [](std::int32_t n) -> __mmask8 { return n >= 8 ? __mmask8(0xFF) : __mmask8((1u << n) - 1); };
        auto even_links_before = [&](std::int64_t ga, std::int64_t gb) {
            const std::int32_t j1 = link_begin_[std::size_t(gb)];
            for (std::int32_t j = link_begin_[std::size_t(ga)]; j < j1; j += 8) {
                prefetch_links(j);
                __builtin_prefetch(SI + j + kPrefetchLinks);
                __builtin_prefetch(SIB + j + kPrefetchLinks);
                const __mmask8 m = tail(j1 - j);
                const V w = wall([&](const double* c) { return V(_mm512_maskz_loadu_pd(m, c + j)); }, [&] {
                    return V(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, _mm256_maskz_loadu_epi32(m, SI + j), f0, 8));
                });
                _mm512_mask_i32scatter_pd(f0, m, _mm256_maskz_loadu_epi32(m, SIB + j), __m512d(w), 8);
            }
        };
        auto even_links_after = [&](std::int64_t ga, std::int64_t gb) {
            const std::int32_t j1 = link_begin_[std::size_t(gb)];
            for (std::int32_t j = link_begin_[std::size_t(ga)]; j < j1; j += 8) {
                const __mmask8 m = tail(j1 - j);
                auto gather = [&](const std::int32_t* slots) {
                    return V(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, _mm256_maskz_loadu_epi32(m, slots + j), f0, 8));
                };
                const V a = gather(SIB);
                if constexpr (Measure) _mm512_mask_storeu_pd(A + j, m, __m512d(a));
                const V tv = Scheme == kBounce ? a : gather(SI);
                const V p = part([&](const double* c) { return V(_mm512_maskz_loadu_pd(m, c + j)); }, a, tv);
                _mm512_mask_storeu_pd(P + j, m, __m512d(p));
            }
        };
        // Kind: the segment table's (one, two, more segments); Full: 8 cells (unmasked loads and
        // stores where no lane is a link); Links: the group has links.
        auto group = [&]<int Kind, bool Full, bool Links>(std::integral_constant<int, Kind>, std::bool_constant<Full>,
                                                          std::bool_constant<Links>, std::int64_t g) {
            const std::int64_t p0 = own0_ + 8 * g;
            const __mmask8 valid = Full ? __mmask8(0xFF) : valid_[std::size_t(g)];
            const std::uint8_t* L = &lmask_[std::size_t(g) * kDirs];
            const std::int32_t* const mb = meta_blob_.data() + meta_[std::size_t(g)];
            const std::int32_t* const o1 = mb;                                                      // Kind 0
            const std::int32_t* const oa = mb;                                                      // Kind 1
            const std::uint8_t* const ma = reinterpret_cast<const std::uint8_t*>(mb + 2 * kDirs);  // Kind 1
            const std::int32_t* const ix = mb;                                                      // Kind 2
            if constexpr (Odd) {
                __builtin_prefetch(mb + 64);
                __builtin_prefetch(mb + 80);
            }
            __builtin_prefetch(L + 4 * kDirs);
            const std::int32_t lb0 = link_begin_[std::size_t(g)];
            // Odd sweeps: population opposite(k) of the group's cells sits in slot k of x + c_k.
            auto nb_load = [&](int k, V src, __mmask8 mk) -> V {
                double* const base = f + k * S + p0;
                V r;
                if constexpr (Kind == 0) {
                    if (Full && !Links) r = V(_mm512_loadu_pd(base + o1[k - 1]));
                    else r = V(_mm512_mask_loadu_pd(__m512d(src), mk, base + o1[k - 1]));
                } else if constexpr (Kind == 1) {
                    const __m512d lo = _mm512_mask_loadu_pd(__m512d(src), ma[k - 1], base + oa[k - 1]);
                    r = V(_mm512_mask_loadu_pd(lo, ma[kDirs + k - 1], base + oa[kDirs + k - 1]));
                } else {
                    const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ix + 8 * (k - 1)));
                    r = V(_mm512_mask_i32gather_pd(__m512d(src), mk, vi, f + k * S, 8));
                }
                return r;
            };
            // Odd sweeps: the wall populations into the scratch the neighbour loads merge from;
            // b is population k of x, streamed from x - c_k (slot opposite(k) of it).
            if constexpr (Odd && Links) {
                prefetch_links(lb0);
                std::int32_t lb = lb0;
                for (std::uint32_t d = dmask_[std::size_t(g)]; d; d &= d - 1) {
                    const int k = std::countr_zero(d) + 1, o = opposite(k);
                    const __mmask8 mk = L[k - 1];
                    const V w = wall([&](const double* c) { return coef(c, lb, mk); },
                                     [&] { return nb_load(o, V(_mm512_setzero_pd()), valid & __mmask8(~L[o - 1])); });
                    _mm512_store_pd(W[k], __m512d(w));
                    lb += std::popcount(unsigned(mk));
                }
            }
            V F[kQ];
            F[0] = Full ? V(_mm512_load_pd(f + p0)) : V(_mm512_maskz_load_pd(valid, f + p0));
            __builtin_prefetch(f + p0 + (Odd ? kPrefetch : kPrefetchEven));
#pragma GCC unroll 18
            for (int k = 1; k < kQ; ++k) {
                double* const base = f + k * S + p0;
                if constexpr (!Odd) {
                    __builtin_prefetch(base + kPrefetchEven);
                    F[k] = Full ? V(_mm512_load_pd(base)) : V(_mm512_maskz_load_pd(valid, base));
                } else {
                    __builtin_prefetch(base + (Kind == 2 ? 0 : o1[k - 1]) + kPrefetch);
                    const V src = Links ? V(_mm512_load_pd(W[k])) : V(_mm512_setzero_pd());
                    F[opposite(k)] = nb_load(k, src, valid & __mmask8(~L[k - 1]));
                }
            }
            V rho, ux, uy, uz;
            collide_two_rate(F, gx, gy, gz, wp, wm, rho, ux, uy, uz);
            if constexpr (Full) _mm512_store_pd(f + p0, __m512d(F[0]));
            else _mm512_mask_store_pd(f + p0, valid, __m512d(F[0]));
#pragma GCC unroll 18
            for (int k = 1; k < kQ; ++k) {
                if constexpr (!Odd) {
                    if constexpr (Full) _mm512_store_pd(f + opposite(k) * S + p0, __m512d(F[k]));
                    else _mm512_mask_store_pd(f + opposite(k) * S + p0, valid, __m512d(F[k]));
                } else {
                    double* const base = f + k * S + p0;
                    const __mmask8 mk = valid & __mmask8(~L[k - 1]);
                    if constexpr (Kind == 0) {
                        if constexpr (Full && !Links) _mm512_storeu_pd(base + o1[k - 1], __m512d(F[k]));
                        else _mm512_mask_storeu_pd(base + o1[k - 1], mk, __m512d(F[k]));
                    } else if constexpr (Kind == 1) {
                        _mm512_mask_storeu_pd(base + oa[k - 1], ma[k - 1], __m512d(F[k]));
                        _mm512_mask_storeu_pd(base + oa[kDirs + k - 1], ma[kDirs + k - 1], __m512d(F[k]));
                    } else {
                        const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ix + 8 * (k - 1)));
                        _mm512_mask_i32scatter_pd(f + k * S, mk, vi, __m512d(F[k]), 8);
                    }
                }
            }
            // Odd sweeps: the next p of the group's links, from a = f_k*(x) and t = f_opposite(k)*(x),
            // kept in the scratch.
            if constexpr (Odd && Links) {
#pragma GCC unroll 18
                for (int k = 1; k < kQ; ++k) _mm512_store_pd(W[k], __m512d(F[k]));
                std::int32_t lb = lb0;
                for (std::uint32_t d = dmask_[std::size_t(g)]; d; d &= d - 1) {
                    const int k = std::countr_zero(d) + 1, o = opposite(k);
                    const __mmask8 mk = L[k - 1];
                    const V a = V(_mm512_load_pd(W[k]));
                    if constexpr (Measure) save(A, lb, mk, a);
                    if constexpr (Scheme == kBounce) {
                        save(P, lb, mk, a);
                    } else {
                        const V tv = V(_mm512_load_pd(W[o]));
                        save(P, lb, mk, part([&](const double* c) { return coef(c, lb, mk); }, a, tv));
                    }
                    lb += std::popcount(unsigned(mk));
                }
            }
            if constexpr (Measure) {
                const unsigned ends = run_end_[std::size_t(g)];
                for (int l = 0; l < 8; ++l) {
                    if (!(valid & (1u << l))) continue;
                    sx += ux[l];
                    sy += uy[l];
                    sz += uz[l];
                    rs += rho[l];
                    acc.rmin = std::min(acc.rmin, rho[l]);
                    acc.rmax = std::max(acc.rmax, rho[l]);
                    const double u2 = ux[l] * ux[l] + uy[l] * uy[l] + uz[l] * uz[l];
                    acc.u2m = std::max(acc.u2m, u2 == u2 ? u2 : std::numeric_limits<double>::infinity());
                    if (ends & (1u << l)) {
                        run_sums_[std::size_t(r_idx++)] = {sx, sy, sz, rs};
                        sx = sy = sz = rs = 0;
                    }
                }
            }
        };
        using K0 = std::integral_constant<int, 0>;
        using K1 = std::integral_constant<int, 1>;
        using K2 = std::integral_constant<int, 2>;
        using Yes = std::true_type;
        using No = std::false_type;
        auto dispatch = [&]<class K>(K, std::int64_t g) {
            const bool full = valid_[std::size_t(g)] == 0xFF, links = dmask_[std::size_t(g)] != 0;
            if (full && !links) group(K{}, Yes{}, No{}, g);
            else if (full) group(K{}, Yes{}, Yes{}, g);
            else group(K{}, No{}, Yes{}, g);
        };
        if constexpr (!Odd) {
            if (g0 < g1) even_links_before(g0, std::min(g0 + kBlock, g1));
            for (std::int64_t ga = g0; ga < g1; ga += kBlock) {
                const std::int64_t gb = std::min(ga + kBlock, g1);
                if (gb < g1) even_links_before(gb, std::min(gb + kBlock, g1));
                for (std::int64_t g = ga; g < gb; ++g) {
                    if (valid_[std::size_t(g)] == 0xFF) group(K0{}, Yes{}, No{}, g);
                    else group(K0{}, No{}, No{}, g);
                }
                even_links_after(ga, gb);
            }
        } else {
            for (std::int64_t g = g0; g < g1; ++g) {
                switch (kind_[std::size_t(g)]) {
                    case 0: dispatch(K0{}, g); break;
                    case 1: dispatch(K1{}, g); break;
                    default: dispatch(K2{}, g); break;
                }
            }
        }
        if constexpr (Measure) {
#pragma omp critical(lbm_packed_sums)
            {
                tot.rmin = std::min(tot.rmin, acc.rmin);
                tot.rmax = std::max(tot.rmax, acc.rmax);
                tot.u2m = std::max(tot.u2m, acc.u2m);
            }
        }
    }
    if constexpr (Measure) {
        m->plane_sums.assign(std::size_t(geometry_.own_planes()), {0, 0, 0, 0});
        for (std::size_t k = 0; k < run_sums_.size(); ++k) {
            auto& p = m->plane_sums[std::size_t(run_z_[k] - geometry_.z_own())];
            for (int j = 0; j < 4; ++j) p[std::size_t(j)] += run_sums_[k][std::size_t(j)];
        }
        m->rho_min = tot.rmin;
        m->rho_max = tot.rmax;
        m->u2_max = tot.u2m;
    }
#else
    (void)wp, (void)wm, (void)gv, (void)m;
    throw SolverError("the packed lattice needs AVX-512 (build with -march=native on such a machine)");
#endif
}

// The wall population of link k for the next sweep: w = p + beta b (the sweep's formula).
double PackedLattice::wall_value(std::size_t k, const std::vector<std::int64_t>& bs) const {
    const std::size_t pl = std::size_t(packed_link_[k]);
    if (bs[k] < 0 || boundary_ == BoundaryScheme::BounceBack) return part_[pl];
    return std::fma(beta_[pl], f_[std::size_t(bs[k])], part_[pl]);
}

void PackedLattice::materialise(bool next_odd, StepMeasure* m) {
    if (materialised_) return;
    materialised_ = true;
    const auto& links = geometry_.links();
    const std::int64_t L = std::int64_t(links.size());
    const std::vector<std::int64_t>& bs = b_slot_[next_odd ? 1 : 0];
    // Every link's wall population, kept in the place of its p (the next sweep takes it as it is).
    // (Each link reads only its own p, so the values are replaced in place.)
    if (!m) {
#pragma omp parallel for schedule(static) if (L > kParallelCells / 4)
        for (std::int64_t k = 0; k < L; ++k)
            part_[std::size_t(packed_link_[std::size_t(k)])] = wall_value(std::size_t(k), bs);
        return;
    }
    // The momentum exchange per sphere and plane, in the dense storage's order (lattice_solver.hpp):
    // a = f_k*(x_f), saved by the measured sweep, and the wall population.
    PlaneForceSum sum(geometry_, *m);
    for (std::int64_t k = 0; k < L; ++k) {
        const double v = wall_value(std::size_t(k), bs);
        const std::size_t pl = std::size_t(packed_link_[std::size_t(k)]);
        part_[pl] = v;
        sum.add(links[std::size_t(k)], wall_a_[pl] + v);
    }
    sum.finish();
}

void PackedLattice::add_mass(double delta, bool next_odd) {
    materialise(next_odd, nullptr);
    // Before an even sweep the dense storage keeps the wall populations in slots of the fluid
    // cell (which the correction reaches), before an odd one in slots of the solid (which it
    // does not).
    if (!next_odd) {
        const auto& links = geometry_.links();
        for (std::size_t k = 0; k < links.size(); ++k) part_[std::size_t(packed_link_[k])] += kW[links[k].dir] * delta;
    }
    const std::int64_t S = stride_, P = stored_cells();
#pragma omp parallel for schedule(static) if (P > kParallelCells)
    for (std::int64_t c = 0; c < P; ++c)
        for (int i = 0; i < kQ; ++i) f_[std::size_t(i * S + c)] += kW[i] * delta;
}

}  // namespace mlf::lbm
