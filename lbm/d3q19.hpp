#pragma once
// The D3Q19 lattice (Qian, d'Humieres & Lallemand 1992, Europhys. Lett. 17:479): 19 velocities,
// weights 1/3 (rest), 1/18 (6 faces), 1/36 (12 edges), sound speed c_s^2 = 1/3. Directions 1..9
// and 10..18 are opposite pairs, so opposite(i) = i +- 9: the two-relaxation-time split and the
// bounce-back boundaries use that pairing.
#include <array>

namespace mlf::lbm {

inline constexpr int kQ = 19;
inline constexpr int kHalf = 9;  // directions 1..kHalf, their opposites kHalf+1..2*kHalf
inline constexpr double kCs2 = 1.0 / 3.0;

inline constexpr std::array<int, kQ> kCx{0, 1, 0, 0, 1, 1, 1, 1, 0, 0, -1, 0, 0, -1, -1, -1, -1, 0, 0};
inline constexpr std::array<int, kQ> kCy{0, 0, 1, 0, 1, -1, 0, 0, 1, 1, 0, -1, 0, -1, 1, 0, 0, -1, -1};
inline constexpr std::array<int, kQ> kCz{0, 0, 0, 1, 0, 0, 1, -1, 1, -1, 0, 0, -1, 0, 0, -1, 1, -1, 1};

inline constexpr double kW0 = 1.0 / 3.0, kW1 = 1.0 / 18.0, kW2 = 1.0 / 36.0;
inline constexpr std::array<double, kQ> kW{kW0, kW1, kW1, kW1, kW2, kW2, kW2, kW2, kW2, kW2,
                                           kW1, kW1, kW1, kW2, kW2, kW2, kW2, kW2, kW2};

constexpr int opposite(int i) { return i == 0 ? 0 : (i <= kHalf ? i + kHalf : i - kHalf); }

// Density and velocity of one cell with the half-force correction of second-order forcing
// (Guo, Zheng & Shi 2002, Phys. Rev. E 65:046308): u = (sum_i f_i c_i + g/2)/rho.
struct CellMoments {
    double rho, ux, uy, uz;
};

inline CellMoments moments(const double* f, double gx, double gy, double gz) {
    double rho = 0, jx = 0, jy = 0, jz = 0;
    for (int i = 0; i < kQ; ++i) {
        rho += f[i];
        jx += kCx[i] * f[i];
        jy += kCy[i] * f[i];
        jz += kCz[i] * f[i];
    }
    const double inv = 1.0 / rho;
    return {rho, (jx + 0.5 * gx) * inv, (jy + 0.5 * gy) * inv, (jz + 0.5 * gz) * inv};
}

// Second-order equilibrium, f_i^eq = w_i rho (1 + 3 c.u + 9/2 (c.u)^2 - 3/2 u^2).
inline double equilibrium(int i, double rho, double ux, double uy, double uz) {
    const double cu = kCx[i] * ux + kCy[i] * uy + kCz[i] * uz;
    const double u2 = ux * ux + uy * uy + uz * uz;
    return kW[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * u2);
}

}  // namespace mlf::lbm
