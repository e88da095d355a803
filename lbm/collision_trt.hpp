#pragma once
// Two-relaxation-time collision (Ginzburg, Verhaeghe & d'Humieres 2008, Commun. Comput. Phys.
// 3:427) with Guo forcing split into its even and odd parts:
//   f_i* = f_i - w+ (f_i+ - f_i+eq) - w- (f_i- - f_i-eq) + (1 - w+/2) S_i+ + (1 - w-/2) S_i-,
//   S_i = w_i [3 (c_i - u).g + 9 (c_i.u)(c_i.g)]  (Guo, Zheng & Shi 2002, PRE 65:046308).
// w+ = 1/tau sets the viscosity nu = (tau - 1/2)/3; w- follows from the magic parameter
// Lambda = (1/w+ - 1/2)(1/w- - 1/2). Lambda = 3/16 puts a bounce-back wall exactly half-way in
// Poiseuille flow for every tau, so the drag of a resolved sphere does not drift with tau.
// BGK (collision_bgk.hpp) is the special case w- = w+.
// Valid for tau > 1/2, low Mach number (u << c_s); density rho, lattice units.
#include <utility>

#include "lbm/d3q19.hpp"

namespace mlf::lbm {

namespace detail {
// +v or -v for a lattice component C = +-1 (folded at compile time).
template <int C, class T>
[[gnu::always_inline]] inline T term(T v) {
    if constexpr (C == 1) return v;
    else return -v;
}
// c_P . (x, y, z) with only the non-zero components of c_P (a D3Q19 velocity has at most two):
// no multiplications by 0, which the compiler may not drop without -ffast-math.
template <int P, class T>
[[gnu::always_inline]] inline T cdot(T x, T y, T z) {
    constexpr int a = kCx[P], b = kCy[P], c = kCz[P];
    if constexpr (a != 0 && b != 0) return term<a>(x) + term<b>(y);
    else if constexpr (a != 0 && c != 0) return term<a>(x) + term<c>(z);
    else if constexpr (b != 0 && c != 0) return term<b>(y) + term<c>(z);
    else if constexpr (a != 0) return term<a>(x);
    else if constexpr (b != 0) return term<b>(y);
    else return term<c>(z);
}

// Per-cell terms shared by the pairs of one weight class W (faces 1/18, edges 1/36), so that a
// pair costs five multiply-adds: with fp2 = f_P + f_O and fm2 = f_P - f_O,
//   even change dp = W[wp rho (1 - 3/2 u^2) - 3 ap u.g] + c.u (9/2 wp W rho c.u + 9 ap W c.g) - wp fp2/2,
//   odd change  dm = 3 wm W rho c.u + 3 am W c.g - wm fm2/2,
// which is -wp (f+ - f+eq) + ap S+ and -wm (f- - f-eq) + am S- of the header, expanded.
template <class T>
struct WeightTerms {
    T base, k_even, k_odd;
};

// Relaxation of the pair (P, P + 9): even part with wp, odd part with wm, Guo source split alike.
// c.g is uniform (the body force is), so its terms are scalars the compiler hoists out of a sweep.
template <int P, class T>
[[gnu::always_inline]] inline void relax_pair(T* f, T ux, T uy, T uz, const WeightTerms<T>& wt, double gx, double gy,
                                              double gz, double wp, double wm, double ap, double am) {
    constexpr int O = P + kHalf;
    constexpr double w = kW[P];
    const double cg = cdot<P>(gx, gy, gz);
    const double even_force = 9.0 * ap * w * cg, odd_force = 3.0 * am * w * cg;
    const T cu = cdot<P>(ux, uy, uz);
    const T fp2 = f[P] + f[O], fm2 = f[P] - f[O];
    const T dp = wt.base + cu * (wt.k_even * cu + even_force) - (0.5 * wp) * fp2;
    const T dm = wt.k_odd * cu + odd_force - (0.5 * wm) * fm2;
    f[P] += dp + dm;
    f[O] += dp - dm;
}

// Straight-line kernel over the 9 pairs (no loops left), for T = double (one cell) or a GCC vector
// of doubles (several cells at once, lane-wise). Returns rho and the half-force velocity.
template <class T, int... P>
[[gnu::always_inline]] inline void collide_two_rate(T* f, double gx, double gy, double gz, double wp, double wm, T& rho,
                                                    T& ux, T& uy, T& uz, std::integer_sequence<int, P...>) {
    static_assert(kCx[1] == 1 && kCy[2] == 1 && kCz[3] == 1 && kCx[4] == 1 && kCy[4] == 1 && kCy[5] == -1 &&
                      kCz[6] == 1 && kCz[7] == -1 && kCy[8] == 1 && kCz[8] == 1 && kCz[9] == -1,
                  "momentum sums below assume the D3Q19 ordering of d3q19.hpp");
    rho = f[0] + ((f[P] + f[P + kHalf]) + ...);
    // c_(P+9) = -c_P, so j = sum_P c_P (f_P - f_(P+9)).
    const T d1 = f[1] - f[10], d2 = f[2] - f[11], d3 = f[3] - f[12], d4 = f[4] - f[13], d5 = f[5] - f[14];
    const T d6 = f[6] - f[15], d7 = f[7] - f[16], d8 = f[8] - f[17], d9 = f[9] - f[18];
    const T jx = d1 + d4 + d5 + d6 + d7;
    const T jy = d2 + d4 - d5 + d8 + d9;
    const T jz = d3 + d6 - d7 + d8 - d9;
    const T inv = 1.0 / rho;
    ux = (jx + 0.5 * gx) * inv;
    uy = (jy + 0.5 * gy) * inv;
    uz = (jz + 0.5 * gz) * inv;
    const T u2 = ux * ux + uy * uy + uz * uz;
    const T ug = ux * gx + uy * gy + uz * gz;
    const double ap = 1.0 - 0.5 * wp, am = 1.0 - 0.5 * wm;
    const T rest = rho * (1.0 - 1.5 * u2);
    f[0] += -wp * (f[0] - kW0 * rest) - (3.0 * ap * kW0) * ug;
    const WeightTerms<T> face{(wp * kW1) * rest - (3.0 * ap * kW1) * ug, (4.5 * wp * kW1) * rho, (3.0 * wm * kW1) * rho};
    const WeightTerms<T> edge{(wp * kW2) * rest - (3.0 * ap * kW2) * ug, (4.5 * wp * kW2) * rho, (3.0 * wm * kW2) * rho};
    (relax_pair<P>(f, ux, uy, uz, kW[P] == kW1 ? face : edge, gx, gy, gz, wp, wm, ap, am), ...);
}
inline constexpr auto kPairs = std::integer_sequence<int, 1, 2, 3, 4, 5, 6, 7, 8, 9>{};
}  // namespace detail

// The shared kernel: relax f (19 values, in place) with even rate wp and odd rate wm.
[[gnu::always_inline]] inline CellMoments collide_two_rate(double* f, double gx, double gy, double gz, double wp,
                                                           double wm) {
    CellMoments m{};
    detail::collide_two_rate(f, gx, gy, gz, wp, wm, m.rho, m.ux, m.uy, m.uz, detail::kPairs);
    return m;
}

// The same on several cells at once, for a GCC vector type V of doubles: f[i] holds population i
// of the cells. The sweep takes 8 cells (one AVX-512 register) where a run allows and 4 for
// the remainder.
// (Explicit types: GCC drops vector_size on an alias template with a dependent size.)
using VecD4 = double __attribute__((vector_size(4 * sizeof(double))));
using VecD8 = double __attribute__((vector_size(8 * sizeof(double))));
template <int Lanes>
struct VecOfLanes;
template <>
struct VecOfLanes<4> {
    using type = VecD4;
};
template <>
struct VecOfLanes<8> {
    using type = VecD8;
};
template <int Lanes>
using VecOf = typename VecOfLanes<Lanes>::type;
template <class V>
[[gnu::always_inline]] inline void collide_two_rate(V* f, double gx, double gy, double gz, double wp, double wm,
                                                    V& rho, V& ux, V& uy, V& uz) {
    detail::collide_two_rate(f, gx, gy, gz, wp, wm, rho, ux, uy, uz, detail::kPairs);
}

struct Trt {
    double tau;
    double lambda;
    double omega_plus() const { return 1.0 / tau; }
    double omega_minus() const { return 1.0 / (0.5 + lambda / (tau - 0.5)); }
    [[gnu::always_inline]] CellMoments collide(double* f, double gx, double gy, double gz) const {
        return collide_two_rate(f, gx, gy, gz, wp_, wm_);
    }
    double rate_plus() const { return wp_; }
    double rate_minus() const { return wm_; }
    Trt(double tau_, double lambda_) : tau(tau_), lambda(lambda_), wp_(omega_plus()), wm_(omega_minus()) {}

private:
    double wp_, wm_;
};

}  // namespace mlf::lbm
