// The one DEM engine (dpm/dem_system.hpp) over its domain policies and contact families:
//  - the same pair gives the same forces and torques (frictional, rolling-resistant) under walls,
//    periodic and Lees–Edwards domains when it is far from every boundary, and a pair across a
//    periodic or a Lees–Edwards boundary gives those of the unwrapped pair;
//  - a frictional Lees–Edwards shear conserves momentum (pair forces cancel; the crossings of the
//    sheared boundary change p_x by exactly the recorded jumps) and its contact stress is
//    symmetric within the statistical error, and the shear work equals the dissipation by the
//    dashpots, sliding and rolling resistance;
//  - Hertz: the dimensionless collision against the closed-form elastic duration, and the
//    restitution of binary collisions at two impact speeds against the input e;
//  - homogeneous cooling of rough frictional spheres against the two-temperature theory of Luding,
//    Huthmann, McNamara & Zippelius (1998, Phys. Rev. E 58:3416);
//  - the time-step check names the t_c of the model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "closures/ktgf/g0_carnahan_starling.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dpm/contact/normal_hertz.hpp"
#include "dpm/dem_system.hpp"
#include "dpm/granular_scenes.hpp"

using namespace mlf;
using namespace mlf::dpm;

namespace {

constexpr double kD = 1e-3;

// Frictional, rolling-resistant 1 mm grains (linear normal, Coulomb tangential, constant rolling).
GranularMaterial rough_material() {
    GranularMaterial m;
    m.e_n = 0.8;
    m.model.rolling = "constant";
    m.friction = 0.5;
    m.rolling_friction = 0.1;
    return m;
}

DemSystem box(const GranularMaterial& m, double edge, std::array<Boundary, 3> boundary, double shear_rate = 0.0) {
    DemSettings s;
    s.box_hi = {edge, edge, edge};
    s.boundary = boundary;
    s.shear_rate = shear_rate;
    s.gravity = {0, 0, 0};
    s.dt = granular_time_step(m);
    s.skin_fraction = 0.3;
    s.threads = 1;
    return DemSystem({Species{"grain", m.diameter, m.density, 0}}, granular_table(m), s);
}

struct State {
    double x, y, z, vx, vy, vz, wx, wy, wz;
};

void add(DemSystem& dem, const State& s) {
    auto& p = dem.particles();
    p.add(dem.species()[0], 0, s.x, s.y, s.z, s.vx, s.vy, s.vz);
    p.wx.back() = s.wx, p.wy.back() = s.wy, p.wz.back() = s.wz;
    p.id.back() = static_cast<std::int64_t>(p.size() - 1);
}

std::size_t at(const Particles& p, std::int64_t id) {
    return static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), id) - p.id.begin());
}

// Force and torque on particle `id` after every step of a run.
std::vector<std::array<double, 6>> history_of(DemSystem& dem, std::int64_t id, int steps) {
    std::vector<std::array<double, 6>> out;
    for (int k = 0; k < steps; ++k) {
        dem.step();
        const Particles& p = dem.particles();
        const std::size_t i = at(p, id);
        out.push_back({p.fx[i], p.fy[i], p.fz[i], p.tx[i], p.ty[i], p.tz[i]});
    }
    return out;
}

// An oblique, spinning pair approaching along x: contact after a few steps, sticking then sliding.
State pair_a(double x, double y, double z) { return {x, y, z, 0.05, 0.02, -0.01, 20.0, -5.0, 10.0}; }
State pair_b(double x, double y, double z) { return {x, y, z, -0.05, -0.03, 0.01, -10.0, 15.0, 0.0}; }

void expect_same(const std::vector<std::array<double, 6>>& a, const std::vector<std::array<double, 6>>& b,
                 double rel, const char* what) {
    ASSERT_EQ(a.size(), b.size());
    double scale = 0.0, worst = 0.0;
    for (const auto& s : a)
        for (int c = 0; c < 3; ++c) scale = std::max(scale, std::fabs(s[c]));
    ASSERT_GT(scale, 0.0) << "the pair never touched";
    for (std::size_t k = 0; k < a.size(); ++k)
        for (int c = 0; c < 6; ++c) {
            const double tscale = c < 3 ? scale : scale * 0.5 * kD;
            worst = std::max(worst, std::fabs(a[k][c] - b[k][c]) / tscale);
        }
    std::printf("%s: largest force/torque difference %.3g of the peak\n", what, worst);
    EXPECT_LE(worst, rel) << what;
}

}  // namespace

// A pair in the middle of a 10 d box: walls, periodic and Lees–Edwards domains agree to round-off
// (no wall, image or shift is within reach; the loops differ only in how the compiler fuses the
// separations' arithmetic, 1e-17 of the peak force).
TEST(DomainPolicies, InteriorPairIsTheSameEverywhere) {
    const GranularMaterial m = rough_material();
    const double L = 10 * kD, c = 0.5 * L;
    std::vector<std::vector<std::array<double, 6>>> runs;
    for (int kind = 0; kind < 3; ++kind) {
        std::array<Boundary, 3> b{Boundary::Walls, Boundary::Walls, Boundary::Walls};
        if (kind == 1) b = {Boundary::Periodic, Boundary::Periodic, Boundary::Periodic};
        if (kind == 2) b = {Boundary::Periodic, Boundary::Walls, Boundary::LeesEdwards};
        DemSystem dem = box(m, L, b, kind == 2 ? 50.0 : 0.0);
        add(dem, pair_a(c - 0.51 * kD, c, c));
        add(dem, pair_b(c + 0.51 * kD, c + 0.3 * kD, c));
        dem.initialise();
        runs.push_back(history_of(dem, 0, 400));
    }
    expect_same(runs[0], runs[1], 1e-14, "walls vs periodic");
    expect_same(runs[0], runs[2], 1e-14, "walls vs Lees-Edwards");
}

// The same pair straddling the periodic x boundary, and straddling the Lees–Edwards z boundary
// (b below the box, its image above displaced by Δ and moving with +γ̇ L_z in x), against the
// pair in the middle of the box: equal to round-off in the separations (~1e-16 L).
TEST(DomainPolicies, PairAcrossBoundariesEqualsTheUnwrappedPair) {
    const GranularMaterial m = rough_material();
    const double L = 10 * kD, c = 0.5 * L, rate = 50.0, t0 = 0.0123;
    const std::array<Boundary, 3> periodic{Boundary::Periodic, Boundary::Periodic, Boundary::Periodic};
    const State a = pair_a(c - 0.51 * kD, c, c), b = pair_b(c + 0.51 * kD, c + 0.3 * kD, c);
    DemSystem ref = box(m, L, periodic);
    add(ref, a), add(ref, b);
    ref.initialise();
    const auto r = history_of(ref, 0, 400);

    DemSystem across = box(m, L, periodic);
    State ax = a, bx = b;
    ax.x += 0.5 * L - 0.1 * kD;  // a just inside x = L, b wrapped to just above x = 0
    bx.x += 0.5 * L - 0.1 * kD - L;
    add(across, ax), add(across, bx);
    across.initialise();
    expect_same(r, history_of(across, 0, 400), 1e-9, "across periodic x");

    // Lees–Edwards: a near the top; b's image at (x_b + Δ, y_b, z_b + L) sits where the
    // reference b is, so b = (x_ref − Δ, y_ref, z_ref − L) with vx_ref − γ̇ L.
    DemSystem le = box(m, L, {Boundary::Periodic, Boundary::Periodic, Boundary::LeesEdwards}, rate);
    le.set_time(t0);
    const double delta = le.image_offset();
    ASSERT_GT(delta, 0.5 * kD);
    State az = a, bz = b;
    const double lift = 0.5 * L - 0.6 * kD;  // a at z = L − 0.6 d
    az.z += lift, bz.z += lift - L;
    bz.x -= delta;
    bz.vx -= rate * L;
    // The reference pair has the same relative state: shift it by the same lift (periodic box).
    DemSystem ref2 = box(m, L, periodic);
    State a2 = a, b2 = b;
    a2.z += lift, b2.z += lift;
    add(ref2, a2), add(ref2, b2);
    ref2.initialise();
    const auto r2 = history_of(ref2, 0, 400);
    add(le, az), add(le, bz);
    le.initialise();
    expect_same(r2, history_of(le, 0, 400), 1e-9, "across Lees-Edwards z");
}

// Frictional, rolling-resistant spheres sheared between Lees–Edwards images: the pair forces
// cancel, so p_y and p_z stay at zero and p_x changes only by the jumps of the crossings.
TEST(LeesEdwardsShear, FrictionalShearConservesMomentum) {
    const GranularMaterial m = rough_material();
    const int side = 7;
    const double phi = 0.25, n = side * side * side;
    const double L = std::cbrt(n * kPi * kD * kD * kD / (6.0 * phi)), a = L / side, rate = 200.0;
    DemSystem dem = box(m, L, {Boundary::Periodic, Boundary::Periodic, Boundary::LeesEdwards}, rate);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g(0.0, 0.05);
    for (int k = 0; k < side * side * side; ++k) {
        const double z = (k / (side * side) + 0.5) * a;
        add(dem, {(k % side + 0.5) * a, ((k / side) % side + 0.5) * a, z, g(rng) + dem.domain().mean_flow(z), g(rng),
                  g(rng), 0, 0, 0});
    }
    dem.initialise();
    auto momentum_of = [&](int axis) { return momentum(dem.particles(), axis); };
    const double p0[3] = {momentum_of(0), momentum_of(1), momentum_of(2)};
    double scale = 0.0;
    for (std::size_t i = 0; i < dem.particles().size(); ++i)
        scale += std::fabs(dem.particles().vx[i]) / dem.particles().inv_mass[i];
    dem.run(4000);
    const double jumps = dem.counters().wrap_impulse_x;
    const double dx = momentum_of(0) - p0[0] - jumps, dy = momentum_of(1) - p0[1], dz = momentum_of(2) - p0[2];
    std::printf("LE shear: %ld steps, %ld rebuilds, crossings moved p_x by %.3g; drift (%.2g, %.2g, %.2g) of sum m|v_x| "
                "%.3g kg m/s\n",
                dem.counters().steps, dem.counters().rebuilds, jumps, dx, dy, dz, scale);
    EXPECT_NE(jumps, 0.0) << "no particle crossed the sheared boundary";
    EXPECT_LT(std::fabs(dx), 1e-12 * scale);
    EXPECT_LT(std::fabs(dy), 1e-12 * scale);
    EXPECT_LT(std::fabs(dz), 1e-12 * scale);
}

// Steady frictional simple shear: the antisymmetric part of the contact stress, σ_xz − σ_zx,
// averages to zero (it equals the total contact torque on the spins up to the overlap, and the
// mean spin is steady). Its statistical error is the standard error of the block means (10 blocks
// of the per-sample series; block_average); asserted within 3 standard errors plus 1 % of σ_xz
// for the overlap term. The shear work equals the dissipation by the normal dashpot, the
// tangential dashpot and sliding, and the rolling resistance.
TEST(LeesEdwardsShear, FrictionalContactStressIsSymmetric) {
    GranularMaterial m = rough_material();
    m.e_n = 0.9;
    ShearSettings s;
    s.solid_fraction = 0.3;
    s.particles = 500;
    s.warmup_collisions = 20;
    s.average_collisions = 60;
    const ShearResult r = run_shear(m, s);
    std::printf("frictional shear phi = 0.3: Theta = %.4g, Theta_rot = %.4g, contact sigma_xz = %.4g +- %.2g, sigma_zx = "
                "%.4g +- %.2g, difference %.3g +- %.2g Pa; work/dissipation = %.4f +- %.4f; %ld steps\n",
                r.theta.mean, r.theta_rot.mean, r.contact_xz.mean, r.contact_xz.sigma, r.contact_zx.mean,
                r.contact_zx.sigma, r.contact_antisymmetric.mean, r.contact_antisymmetric.sigma,
                r.shear_work.mean / r.dissipation.mean,
                std::hypot(r.shear_work.sigma / r.shear_work.mean, r.dissipation.sigma / r.dissipation.mean), r.steps);
    ASSERT_GT(r.theta_rot.mean, 0.0) << "frictional contacts spin the grains";
    EXPECT_LT(std::fabs(r.contact_antisymmetric.mean),
              3.0 * r.contact_antisymmetric.sigma + 0.01 * std::fabs(r.contact_xz.mean));
    EXPECT_NEAR(r.shear_work.mean / r.dissipation.mean, 1.0,
                3.0 * std::hypot(r.shear_work.sigma / r.shear_work.mean, r.dissipation.sigma / r.dissipation.mean) +
                    0.01);
}

// The dimensionless Hertz collision: undamped, τ = 2 X_m (2/5) B(2/5, 1/2) with X_m = (5/4)^{2/5}
// (energy conservation ½X'² + (2/5)X^{5/2} = ½), and α(e) returns e.
TEST(HertzContact, DimensionlessCollision) {
    const double xm = std::pow(1.25, 0.4);
    const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    const HertzCollision elastic = hertz_collision(0.0, false);
    EXPECT_NEAR(elastic.duration, 2.0 * xm * 0.4 * beta, 1e-5);
    EXPECT_NEAR(elastic.restitution, 1.0, 1e-6);
    for (double e : {0.5, 0.8, 0.95})
        for (bool clip : {false, true}) {
            const double alpha = hertz_damping_for_restitution(e, clip);
            EXPECT_NEAR(hertz_collision(alpha, clip).restitution, e, 1e-6);
        }
}

// Binary collisions of Hertzian spheres through the engine: the restitution equals the input at
// 0.05 and 0.5 m/s (velocity-independent damping, Tsuji et al. 1992), to the discretisation error
// of t_c/25 steps; the step comes from t_c at the characteristic speed 1 m/s.
TEST(HertzContact, BinaryRestitutionMatchesInput) {
    GranularMaterial m;
    m.model.normal = "hertz";
    m.youngs_modulus = 1e8;
    m.e_n = 0.8;
    for (double v : {0.05, 0.5}) {
        const double e = binary_restitution(m, v);
        std::printf("Hertz binary collision at %.2f m/s: e = %.5f (input 0.8)\n", v, e);
        EXPECT_NEAR(e, 0.8, 0.004);
    }
}

// A step that does not resolve the stiffest contact is refused with the t_c of the model.
TEST(HertzContact, TimeStepCheckNamesTheCollisionTime) {
    GranularMaterial m;
    m.model.normal = "hertz";
    DemSettings s;
    s.dt = granular_table(m).min_collision_time() / 5.0;
    try {
        DemSystem dem({Species{"grain", m.diameter, m.density, 0}}, granular_table(m), s);
        FAIL() << "a step of t_c/5 was accepted";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("t_c = "), std::string::npos) << what;
        EXPECT_NE(what.find("impact speed 1 m/s"), std::string::npos) << what;
    }
}

// Homogeneous cooling of rough spheres, Luding, Huthmann, McNamara & Zippelius 1998: with
// constant normal and tangential restitutions e and β, and Maxwellian velocities and spins,
//   dΘ_tr/dt = −(4/3) ω_E (A Θ_tr − B Θ_rot),  dΘ_rot/dt = (4/3) ω_E (B Θ_tr − C Θ_rot),
//   A = (1−e²)/4 + η(1−η), B = η²/q, C = (η/q)(1 − η/q), η = q(1+β)/(2(1+q)), q = 2/5,
// ω_E = 24 φ g₀ √(Θ_tr/π)/d the Enskog collision frequency (Θ_rot = I⟨ω²⟩/(3m)).
// The Coulomb spring has a well-defined β where contacts stick throughout: μ = 10 (sliding only
// for impacts within 1.6° of grazing, |v_t|/|v_n| > 7μ/2), k_t = (2/7) k_n (the tangential
// oscillation then has the normal one's period, so ξ returns to zero as the contact ends) and no
// tangential dashpot. e and β compared with are those the engine returns in binary collisions
// (β measured at two impact angles, at the collision-weighted rms normal speed √(4Θ) of the
// run's middle; the discrete β is 1.010 at vanishing speed — the O((ω Δt)²) error of the spring —
// and grows by ~1.3 % per 0.1 m/s as the normal turns during the contact). The cooling starts from
// Θ_rot = 0 and runs through the exchange (Θ_rot rises to its ratio with Θ_tr) for ~8 collisions
// per particle. One sample of Θ of N = 1000 spheres scatters by ~√(2/(3N)) = 2.6 %, so the
// criterion is the mean relative deviation over the samples after the first collision per
// particle (its error ~1 %), within 5 % for both temperatures; the largest single-sample
// deviation is printed.
TEST(RoughCooling, TranslationalRotationalExchangeFollowsLuding1998) {
    GranularMaterial m;
    m.e_n = 0.9;
    m.friction = 10.0;
    m.eta_t_ratio = 0.0;
    const double e = binary_restitution(m, 0.15);
    const double beta = binary_tangential_restitution(m, 0.15, 0.075);
    const double beta2 = binary_tangential_restitution(m, 0.15, 0.3);
    std::printf("rough spheres: binary e = %.5f, beta = %.5f (v_t/v_n = 0.5), %.5f (v_t/v_n = 2)\n", e, beta, beta2);
    EXPECT_NEAR(beta, beta2, 0.01) << "sticking contacts: beta independent of the impact angle";
    const double phi = 0.05;
    CoolingSettings s;
    s.solid_fraction = phi;
    s.particles = 1000;
    s.duration = 0.25;
    s.samples = 25;
    s.rotation_warmup_collisions = 0;  // the exchange from spins at rest, as in Luding et al.
    const CoolingResult r = run_cooling(m, s);
    const double q = 0.4, eta = q * (1.0 + beta) / (2.0 * (1.0 + q));
    const double A = 0.25 * (1.0 - e * e) + eta * (1.0 - eta), B = eta * eta / q, C = eta / q * (1.0 - eta / q);
    const double g0 = ktgf::CarnahanStarling{}.g0(phi);
    auto rhs = [&](double tr, double rot, double& dtr, double& drot) {
        const double w = 24.0 * phi * g0 * std::sqrt(tr / kPi) / kD;
        dtr = -4.0 / 3.0 * w * (A * tr - B * rot);
        drot = 4.0 / 3.0 * w * (B * tr - C * rot);
    };
    double tr = r.theta.front(), rot = r.theta_rot.front(), t = 0.0;
    double worst_tr = 0.0, worst_rot = 0.0, mean_tr = 0.0, mean_rot = 0.0;
    int counted = 0;
    const double w0 = 24.0 * phi * g0 * std::sqrt(tr / kPi) / kD;
    for (std::size_t k = 1; k < r.t.size(); ++k) {
        const int sub = 200;
        const double h = (r.t[k] - t) / sub;
        for (int i = 0; i < sub; ++i) {  // classical Runge–Kutta
            double a1, b1, a2, b2, a3, b3, a4, b4;
            rhs(tr, rot, a1, b1);
            rhs(tr + 0.5 * h * a1, rot + 0.5 * h * b1, a2, b2);
            rhs(tr + 0.5 * h * a2, rot + 0.5 * h * b2, a3, b3);
            rhs(tr + h * a3, rot + h * b3, a4, b4);
            tr += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4), rot += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
        }
        t = r.t[k];
        if (w0 * t > 1.0) {  // Θ_rot established: one collision per particle
            const double dev_tr = r.theta[k] / tr - 1.0, dev_rot = r.theta_rot[k] / rot - 1.0;
            worst_tr = std::max(worst_tr, std::fabs(dev_tr)), worst_rot = std::max(worst_rot, std::fabs(dev_rot));
            mean_tr += dev_tr, mean_rot += dev_rot, ++counted;
        }
        if (k % 5 == 0)
            std::printf("  t omega_E0 = %5.2f: Theta_tr/Theta0 = %.4f (theory %.4f), Theta_rot/Theta0 = %.4f (theory %.4f)\n",
                        w0 * t, r.theta[k] / r.theta0, tr / r.theta0, r.theta_rot[k] / r.theta0, rot / r.theta0);
    }
    ASSERT_GT(counted, 10);
    mean_tr /= counted, mean_rot /= counted;
    std::printf("rough cooling phi = %.2f: mean Theta_tr/theory - 1 = %+.4f (max %.4f), mean Theta_rot/theory - 1 = %+.4f "
                "(max %.4f) over %d samples, %ld steps\n",
                phi, mean_tr, worst_tr, mean_rot, worst_rot, counted, r.steps);
    EXPECT_LT(std::fabs(mean_tr), 0.05);
    EXPECT_LT(std::fabs(mean_rot), 0.05);
    EXPECT_GT(r.theta_rot.back(), 0.2 * r.theta.back()) << "the exchange did not happen";
}
