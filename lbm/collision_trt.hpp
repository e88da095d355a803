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
#include "lbm/d3q19.hpp"

namespace mlf::lbm {

// The shared kernel: relax f (19 values, in place) with even rate wp and odd rate wm.
inline CellMoments collide_two_rate(double* f, double gx, double gy, double gz, double wp, double wm) {
    const CellMoments m = moments(f, gx, gy, gz);
    const double ux = m.ux, uy = m.uy, uz = m.uz;
    const double u2 = ux * ux + uy * uy + uz * uz;
    const double ug = ux * gx + uy * gy + uz * gz;
    const double ap = 1.0 - 0.5 * wp, am = 1.0 - 0.5 * wm;
    const double rho = m.rho;
    {
        const double feq = kW0 * rho * (1.0 - 1.5 * u2);
        f[0] += -wp * (f[0] - feq) + ap * kW0 * (-3.0 * ug);
    }
    for (int i = 1; i <= kHalf; ++i) {
        const int o = i + kHalf;
        const double w = kW[i];
        const double cu = kCx[i] * ux + kCy[i] * uy + kCz[i] * uz;
        const double cg = kCx[i] * gx + kCy[i] * gy + kCz[i] * gz;
        const double feq_p = w * rho * (1.0 + 4.5 * cu * cu - 1.5 * u2);
        const double feq_m = w * rho * 3.0 * cu;
        const double s_p = w * (9.0 * cu * cg - 3.0 * ug);
        const double s_m = w * 3.0 * cg;
        const double fp = 0.5 * (f[i] + f[o]), fm = 0.5 * (f[i] - f[o]);
        const double dp = -wp * (fp - feq_p) + ap * s_p;
        const double dm = -wm * (fm - feq_m) + am * s_m;
        f[i] += dp + dm;
        f[o] += dp - dm;
    }
    return m;
}

struct Trt {
    double tau;
    double lambda;
    double omega_plus() const { return 1.0 / tau; }
    double omega_minus() const { return 1.0 / (0.5 + lambda / (tau - 0.5)); }
    CellMoments collide(double* f, double gx, double gy, double gz) const {
        return collide_two_rate(f, gx, gy, gz, wp_, wm_);
    }
    Trt(double tau_, double lambda_) : tau(tau_), lambda(lambda_), wp_(omega_plus()), wm_(omega_minus()) {}

private:
    double wp_, wm_;
};

}  // namespace mlf::lbm
