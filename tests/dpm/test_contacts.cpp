// Validation of the soft-sphere contact model against the exact solution of the damped linear
// oscillator (docs/physics/dpm.md §4): restitution and contact duration of normal particle–wall and
// particle–particle impacts in zero gravity, for both contact-end definitions; energy conservation
// of a frictionless elastic gas; sticking and sliding regimes of oblique impacts; the overlap and
// time-step limits.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dem_fixture.hpp"

using namespace mlf;
using namespace mlf::dpm;
using namespace mlf::dpm::test;

namespace {

DemSettings zero_g_box(double dt_fraction = 0.02) {
    DemSettings s;
    s.box_lo = {0, 0, 0};
    s.box_hi = {0.02, 0.02, 0.02};
    s.gravity = {0, 0, 0};
    s.dt_fraction = dt_fraction;
    s.threads = 1;
    return s;
}

struct Impact {
    double e = 0, duration = 0, expected_duration = 0;
};

// Runs one head-on impact; `state` gives (overlap δ, approach speed v_n) of the contact and
// `speed` the separation speed along the normal after the impact. The contact starts when δ
// crosses 0 upwards and ends when δ (overlap end) or k δ + η v_n (force end) crosses 0 downwards;
// both crossings are interpolated linearly between steps.
template <class State>
Impact measure(DemSystem& sys, const ContactCoefficients& c, ContactEnd end, double v0, State state) {
    Impact r;
    r.expected_duration = c.t_c;
    const double dt = sys.dt();
    auto indicator = [&](bool for_end) {
        const auto [delta, vn] = state();
        return (for_end && end == ContactEnd::Force) ? c.k_n * delta + c.eta_n * vn : delta;
    };
    double t_start = -1, t_end = -1;
    double prev_start = indicator(false), prev_end = indicator(true);
    for (long step = 0; step < 200000 && t_end < 0; ++step) {
        sys.step();
        const double now_start = indicator(false), now_end = indicator(true);
        const double t = sys.time();
        if (t_start < 0 && prev_start <= 0 && now_start > 0) t_start = t - dt * now_start / (now_start - prev_start);
        if (t_start >= 0 && prev_end > 0 && now_end <= 0) t_end = t - dt * now_end / (now_end - prev_end);
        prev_start = now_start, prev_end = now_end;
    }
    // Let the particles separate, then read the rebound speed.
    for (int k = 0; k < 2000 && std::get<0>(state()) > -1e-5; ++k) sys.step();
    r.duration = t_end - t_start;
    r.e = -std::get<1>(state()) / v0;
    return r;
}

Impact wall_impact(double e, ContactEnd end) {
    ContactChoice cc;
    cc.e_n = e;
    cc.end = end;
    auto sys = make_system(cc, zero_g_box());
    auto& p = sys->particles();
    const double r = 1.25e-3, v0 = 1.0;
    p.add(sys->species()[0], 0, 0.01, 0.01, r + 2e-5, 0, 0, -v0);
    sys->initialise();
    auto state = [&] { return std::pair<double, double>{r - p.z[0], -p.vz[0]}; };
    return measure(*sys, sys->contacts().wall(0), end, v0, state);
}

Impact pair_impact(double e, ContactEnd end) {
    ContactChoice cc;
    cc.e_n = e;
    cc.end = end;
    auto sys = make_system(cc, zero_g_box());
    auto& p = sys->particles();
    const double r = 1.25e-3, v0 = 1.0;
    p.add(sys->species()[0], 0, 0.01 - r - 1e-5, 0.01, 0.01, 0.5 * v0, 0, 0);
    p.add(sys->species()[0], 0, 0.01 + r + 1e-5, 0.01, 0.01, -0.5 * v0, 0, 0);
    sys->initialise();
    auto state = [&] {
        // Indices may be reordered by the neighbour list: take the left and right particle.
        const int L = p.x[0] < p.x[1] ? 0 : 1, R = 1 - L;
        return std::pair<double, double>{2 * r - (p.x[R] - p.x[L]), p.vx[L] - p.vx[R]};
    };
    return measure(*sys, sys->contacts().pair(0, 0), end, v0, state);
}

}  // namespace

class NormalImpact : public ::testing::TestWithParam<std::tuple<double, ContactEnd>> {};

TEST_P(NormalImpact, WallRestitutionAndDurationWithinOnePercent) {
    const auto [e, end] = GetParam();
    const Impact r = wall_impact(e, end);
    std::printf("wall e_n %.2f %s: e %.5f (%+.3f%%), t_c %.5g s (%+.3f%%)\n", e, to_string(end).c_str(), r.e,
                100 * (r.e / e - 1), r.duration, 100 * (r.duration / r.expected_duration - 1));
    EXPECT_NEAR(r.e / e, 1.0, 0.01) << "e measured " << r.e;
    EXPECT_NEAR(r.duration / r.expected_duration, 1.0, 0.01) << "t measured " << r.duration << " analytic "
                                                             << r.expected_duration;
}

TEST_P(NormalImpact, PairRestitutionAndDurationWithinOnePercent) {
    const auto [e, end] = GetParam();
    const Impact r = pair_impact(e, end);
    std::printf("pair e_n %.2f %s: e %.5f (%+.3f%%), t_c %.5g s (%+.3f%%)\n", e, to_string(end).c_str(), r.e,
                100 * (r.e / e - 1), r.duration, 100 * (r.duration / r.expected_duration - 1));
    EXPECT_NEAR(r.e / e, 1.0, 0.01) << "e measured " << r.e;
    EXPECT_NEAR(r.duration / r.expected_duration, 1.0, 0.01) << "t measured " << r.duration << " analytic "
                                                             << r.expected_duration;
}

INSTANTIATE_TEST_SUITE_P(RestitutionRange, NormalImpact,
                         ::testing::Combine(::testing::Values(0.5, 0.7, 0.9, 0.97),
                                            ::testing::Values(ContactEnd::Overlap, ContactEnd::Force)));

// Frictionless, perfectly elastic spheres in a closed box: kinetic + spring energy is conserved
// by velocity Verlet up to O(Δt²) fluctuations; tolerance 2·10⁻³ of the initial energy at t_c/50.
TEST(DemEnergy, FrictionlessElasticGasConservesEnergy) {
    ContactChoice cc;
    cc.e_n = 1.0;
    cc.friction = 0.0;
    auto sys = make_system(cc, zero_g_box());
    auto& p = sys->particles();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1.25e-3;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 5; ++k)
                p.add(sys->species()[0], 0, 0.002 + 0.004 * i, 0.002 + 0.004 * j, 0.002 + 0.004 * k, u(rng), u(rng),
                      u(rng));
    sys->initialise();
    const double e0 = kinetic_energy(p) + sys->elastic_energy();
    double worst = 0.0;
    for (int s = 0; s < 6000; ++s) {
        sys->step();
        if (s % 10 == 0) worst = std::max(worst, std::fabs(kinetic_energy(p) + sys->elastic_energy() - e0) / e0);
    }
    std::printf("energy: worst relative deviation %.3g over 6000 steps\n", worst);
    EXPECT_LT(worst, 2e-3);
    EXPECT_GT(sys->counters().rebuilds, 1);  // the list was rebuilt on the way
    (void)r;
}

// Oblique impact on a wall, v_n = 1 m/s. With k_t = (2/7) k_n and η_t = (2/7) η_n the tangential
// contact-point motion of a solid sphere obeys the same oscillator as the normal one, so
// |F_t|/|F_n| = (2/7) v_t/v_n throughout: the contact sticks for v_t/(μ v_n) ≤ 7/2 and the
// contact-point tangential velocity reverses to −e v_t. For v_t/(μ v_n) > (7/2)(1+e) it slides
// throughout: Δv_t = μ(1+e) v_n and ω = 5 μ (1+e) v_n / (2r) (Coulomb impulse μ J_n).
namespace {
struct Oblique {
    double vt_centre, omega, v_contact;
};
Oblique oblique_impact(double vt, ContactEnd end, double e) {
    ContactChoice cc;
    cc.e_n = e;
    cc.friction = 0.1;
    cc.eta_t_ratio = 2.0 / 7.0;
    cc.end = end;
    auto sys = make_system(cc, zero_g_box());
    auto& p = sys->particles();
    const double r = 1.25e-3;
    p.add(sys->species()[0], 0, 0.005, 0.01, r + 2e-5, vt, 0, -1.0);
    sys->initialise();
    for (int s = 0; s < 20000 && !(p.vz[0] > 0 && p.z[0] > r + 1e-5); ++s) sys->step();
    // Contact point at −r ẑ: v_c = v + ω × (−r ẑ), whose x component is v_x − r ω_y.
    return {p.vx[0], p.wy[0], p.vx[0] - r * p.wy[0]};
}
}  // namespace

TEST(ObliqueImpact, StickingReversesContactVelocityByRestitution) {
    const double e = 0.9, vt = 0.2;  // v_t/(μ v_n) = 2 < 3.5
    // Overlap end: both oscillators run the same half period, so the reversal is exact.
    const Oblique o = oblique_impact(vt, ContactEnd::Overlap, e);
    EXPECT_NEAR(o.v_contact / (-e * vt), 1.0, 0.01) << "contact-point velocity " << o.v_contact;
    // The centre keeps the share of the tangential impulse of a solid sphere: Δv = (2/7) Δv_c.
    EXPECT_NEAR((vt - o.vt_centre) / (2.0 / 7.0 * (1 + e) * vt), 1.0, 0.01);
}

TEST(ObliqueImpact, SlidingFollowsCoulombImpulse) {
    const double e = 0.9, mu = 0.1, vt = 2.0, r = 1.25e-3;  // v_t/(μ v_n) = 20 > 3.5 (1+e)
    const Oblique o = oblique_impact(vt, ContactEnd::Force, e);
    EXPECT_NEAR((vt - o.vt_centre) / (mu * (1 + e)), 1.0, 0.01) << "tangential velocity after " << o.vt_centre;
    EXPECT_NEAR(o.omega / (5.0 * mu * (1 + e) / (2 * r)), 1.0, 0.01) << "spin " << o.omega;
    EXPECT_GT(o.v_contact, 0.0);  // still slipping forwards at the end: gross sliding
}

// An overlap beyond max_overlap_fraction stops the run with SolverError; below it the run goes on.
// δ_max = v √(m_eff/k): for 2.5 mm glass at k = 10⁴ N/m a 2 m/s head-on pair reaches 2.6 % of d,
// a 6 m/s pair 7.7 %; the limit is 5 %.
TEST(DemLimits, OverlapBeyondLimitIsSolverError) {
    for (double v : {2.0, 6.0}) {
        ContactChoice cc;
        cc.e_n = 0.9;
        auto s = zero_g_box();
        s.max_overlap_fraction = 0.05;
        auto sys = make_system(cc, s);
        auto& p = sys->particles();
        const double r = 1.25e-3;
        p.add(sys->species()[0], 0, 0.01 - r - 1e-5, 0.01, 0.01, 0.5 * v, 0, 0);
        p.add(sys->species()[0], 0, 0.01 + r + 1e-5, 0.01, 0.01, -0.5 * v, 0, 0);
        sys->initialise();
        if (v < 4.0) {
            EXPECT_NO_THROW(sys->run(400));
            EXPECT_NEAR(sys->counters().max_overlap_fraction, 0.026, 0.002);
        } else {
            EXPECT_THROW(sys->run(400), SolverError);
        }
    }
}

TEST(DemLimits, TimeStepAboveTenthOfCollisionTimeIsRefused) {
    ContactChoice cc;
    auto ok = zero_g_box(0.1);
    EXPECT_NO_THROW(make_system(cc, ok));
    auto bad = zero_g_box(0.11);
    try {
        make_system(cc, bad);
        FAIL() << "expected InputError";
    } catch (const InputError& err) {
        EXPECT_NE(std::string(err.what()).find("t_c/10"), std::string::npos) << err.what();
    }
}
