#pragma once
// Normal family "hertz": Hertz's elastic sphere contact with a restitution-based dashpot and
// Mindlin's tangential stiffness (Hertz–Mindlin as in Tsuji, Tanaka & Ishida 1992, Powder Technol.
// 71:239, and in LIGGGHTS' `hertz` model).
//
//   F_n = −(k_H δ^{3/2} + α √(m* k_H) δ^{1/4} v_n) n,   k_H = (4/3) E* √R*
//   k_t = 8 G* √(R* δ)  (Mindlin 1949, no-slip),  η_t = eta_t_ratio · α √(m* k_H) δ^{1/4}
//   1/E* = (1−ν²)/E + (1−ν²)/E,  1/G* = 2(2−ν)(1+ν)/E + 2(2−ν)(1+ν)/E  (one material per pair),
//   R* = r_a r_b/(r_a + r_b) (R* = r at a wall), m* = m_a m_b/(m_a + m_b) (m* = m at a wall).
//
// With this damping the restitution does not depend on the impact speed (Tsuji et al. 1992): in
// units x_s = (m* v²/k_H)^{2/5}, t_s = x_s/v the collision is X'' = −X^{3/2} − α X^{1/4} X',
// X(0) = 0, X'(0) = 1, so e and t_c/t_s are functions of α alone. α(e) is found by integrating
// that equation (dpm/contact/normal_hertz.cpp), so the input e is returned exactly by the continuous
// model — where LIGGGHTS takes α = 2√(5/6)·√(3/2)·|ln e|/√(π² + ln²e) from the linear model, which
// returns a somewhat different e. t_c = τ(α) t_s; at α = 0, τ = 3.2178 (t_c = 2.868 (m*²/(R* E*² v))^{1/5}).
// t_c shortens with the impact speed (∝ v^{−1/5}): the time step is set by t_c at a stated
// characteristic speed (`impact_speed`), and faster impacts are resolved by fewer steps.
// Clip = true: the force-based contact end (F_n never attracts; e then refers to that end).
// Validity: elastic small-strain contacts (δ ≪ R*, no plasticity: impact speeds well below the yield
// speed, ~0.1–1 m/s for glass), 0 < ν < 0.5.
#include <cmath>

#include "dpm/contact/coefficients.hpp"

namespace mlf::dpm {

// The dimensionless Hertz collision with damping α: restitution and duration τ = t_c/t_s.
struct HertzCollision {
    double restitution = 1, duration = 0;
};
HertzCollision hertz_collision(double alpha, bool clip);
// α giving restitution e (0 < e ≤ 1) for the chosen contact end.
double hertz_damping_for_restitution(double e, bool clip);

template <bool Clip>
struct NormalHertz {
    static inline NormalForce force(const ContactCoefficients& c, double delta, double vn) {
        NormalForce f;
        const double s = std::sqrt(delta), q = std::sqrt(s);  // δ^{1/2}, δ^{1/4}
        const double eta = c.hertz_damping * q;
        f.elastic = c.hertz_k * delta * s;
        double fn = f.elastic + eta * vn;
        if constexpr (Clip) fn = fn > 0.0 ? fn : 0.0;
        f.fn = fn;
        f.k_t = c.mindlin_k * s;
        f.eta_t = c.eta_t_ratio * eta;
        return f;
    }
    static inline double energy(const ContactCoefficients& c, double delta) {
        return 0.4 * c.hertz_k * delta * delta * std::sqrt(delta);
    }
    static inline double tangential_stiffness(const ContactCoefficients& c, double delta) {
        return c.mindlin_k * std::sqrt(delta);
    }
};

}  // namespace mlf::dpm
