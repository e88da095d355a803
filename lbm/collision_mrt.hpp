#pragma once
// Multiple-relaxation-time collision for D3Q19 (d'Humieres, Ginzburg, Krafczyk, Lallemand & Luo
// 2002, Phil. Trans. R. Soc. A 360:437), Gram-Schmidt orthogonal moments, with Guo forcing in
// moment space (Yu, Girimaji & Luo 2005 form): m* = m - S (m - m_eq) + (I - S/2) M S_guo.
// Rates of the 2002 paper: s_e = 1.19, s_eps = 1.4, s_q = 1.2, s_pi = 1.4, s_m = 1.98; the five
// stress moments relax with 1/tau (nu = (tau - 1/2)/3). Conserved moments use rate 1, which makes
// the momentum gain exactly g per step with the half-force velocity. Valid for tau > 1/2, u << c_s.
#include <array>

#include "lbm/d3q19.hpp"

namespace mlf::lbm {

class Mrt {
public:
    explicit Mrt(double tau_) : tau(tau_) {
        for (int k = 0; k < kQ; ++k) {
            double norm2 = 0;
            for (int i = 0; i < kQ; ++i) {
                m_[k][i] = basis(k, kCx[i], kCy[i], kCz[i]);
                norm2 += m_[k][i] * m_[k][i];
            }
            inv_norm2_[k] = 1.0 / norm2;
        }
        const double sv = 1.0 / tau_;
        s_ = {1.0, 1.19, 1.4, 1.0, 1.2, 1.0, 1.2, 1.0, 1.2, sv, 1.4, sv, 1.4, sv, sv, sv, 1.98, 1.98, 1.98};
    }

    CellMoments collide(double* f, double gx, double gy, double gz) const {
        const CellMoments c = moments(f, gx, gy, gz);
        const double ug = c.ux * gx + c.uy * gy + c.uz * gz;
        std::array<double, kQ> neq, src;
        for (int i = 0; i < kQ; ++i) {
            neq[i] = f[i] - equilibrium(i, c.rho, c.ux, c.uy, c.uz);
            const double cu = kCx[i] * c.ux + kCy[i] * c.uy + kCz[i] * c.uz;
            const double cg = kCx[i] * gx + kCy[i] * gy + kCz[i] * gz;
            src[i] = kW[i] * (3.0 * (cg - ug) + 9.0 * cu * cg);
        }
        std::array<double, kQ> dm;
        for (int k = 0; k < kQ; ++k) {
            double mn = 0, ms = 0;
            for (int i = 0; i < kQ; ++i) {
                mn += m_[k][i] * neq[i];
                ms += m_[k][i] * src[i];
            }
            dm[k] = (-s_[k] * mn + (1.0 - 0.5 * s_[k]) * ms) * inv_norm2_[k];
        }
        for (int i = 0; i < kQ; ++i) {
            double df = 0;
            for (int k = 0; k < kQ; ++k) df += m_[k][i] * dm[k];
            f[i] += df;
        }
        return c;
    }

    double tau;

private:
    // The orthogonal polynomial basis of d'Humieres et al. 2002, eq. (B.1), in their order.
    static double basis(int k, int x, int y, int z) {
        const double c2 = x * x + y * y + z * z;
        switch (k) {
            case 0: return 1;
            case 1: return 19 * c2 - 30;
            case 2: return (21 * c2 * c2 - 53 * c2 + 24) / 2;
            case 3: return x;
            case 4: return (5 * c2 - 9) * x;
            case 5: return y;
            case 6: return (5 * c2 - 9) * y;
            case 7: return z;
            case 8: return (5 * c2 - 9) * z;
            case 9: return 3 * x * x - c2;
            case 10: return (3 * c2 - 5) * (3 * x * x - c2);
            case 11: return y * y - z * z;
            case 12: return (3 * c2 - 5) * (y * y - z * z);
            case 13: return x * y;
            case 14: return y * z;
            case 15: return x * z;
            case 16: return (y * y - z * z) * x;
            case 17: return (z * z - x * x) * y;
            default: return (x * x - y * y) * z;
        }
    }
    std::array<std::array<double, kQ>, kQ> m_{};
    std::array<double, kQ> inv_norm2_{};
    std::array<double, kQ> s_{};
};

}  // namespace mlf::lbm
