// Cohesion family "van_der_waals" (dpm/contact/cohesion_van_der_waals.hpp):
//  - the force against its formula A R*/(6 s²), the cap at s_min and the cut-off;
//  - the Derjaguin limit against −dU/ds of Hamaker's (1937) sphere–sphere energy, differentiated
//    numerically, at small gaps (and the size of the error where the limit stops holding);
//  - in the engine: two spheres a gap apart accelerate towards each other with f_c(s)/m each
//    (momentum conserved to round-off), a sphere near a wall is pulled to it with A r/(6 s²);
//  - pull-off: a touching pair held by a steady external pull stays bound below the pull-off force
//    A R*/(6 s_min²) and separates above it (5 % either side);
//  - bad input: a negative Hamaker constant, or a cut-off not beyond the cap, is an InputError.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dpm/contact/cohesion_van_der_waals.hpp"
#include "dpm/contact_model.hpp"
#include "dpm/dem_system.hpp"

using namespace mlf;
using namespace mlf::dpm;

namespace {

constexpr double kA = 1e-20;     // J, the review's cohesive case (Ye et al. 2004)
constexpr double kD = 100e-6;    // m, Geldart A
constexpr double kRho = 900.0;   // kg/m³
constexpr double kSmin = 4e-10;  // m
constexpr double kScut = 1e-6;   // m

// Hamaker's sphere–sphere interaction energy at surface gap s (radii r1, r2), J; written with
// z² − (r1 + r2)² = s (s + 2 (r1 + r2)) so that small gaps do not cancel digits.
double hamaker_energy(double A, double r1, double r2, double s) {
    const double z = r1 + r2 + s;
    const double a = s * (s + 2.0 * (r1 + r2)), b = z * z - (r1 - r2) * (r1 - r2);
    return -A / 6.0 * (2.0 * r1 * r2 / a + 2.0 * r1 * r2 / b + std::log(a / b));
}

ContactTable table(double hamaker, double hamaker_w, double s_min = kSmin, double s_cut = kScut) {
    MaterialPairParams pp;
    pp.k_n = 7.0;  // N/m, the review's Geldart A case
    pp.e_n = 0.9;
    pp.friction = 0.0;
    pp.hamaker = hamaker;
    MaterialPairParams pw = pp;
    pw.hamaker = hamaker_w;
    ContactModelChoice model;
    model.names.tangential = "none";
    model.names.cohesion = "van_der_waals";
    model.vdw_min_separation = s_min;
    model.vdw_cutoff = s_cut;
    return ContactTable({Species{"powder", kD, kRho, 0}}, {"powder"},
                        {{{"powder", "powder"}, pp}, {{"powder", "wall"}, pw}}, model);
}

DemSystem system(const ContactTable& t, bool external = false) {
    DemSettings s;
    s.box_hi = {20 * kD, 20 * kD, 20 * kD};
    s.gravity = {0, 0, 0};
    s.threads = 1;
    s.external_forces = external;
    return DemSystem({Species{"powder", kD, kRho, 0}}, t, s);
}

double mass() { return kRho * M_PI * kD * kD * kD / 6.0; }

}  // namespace

TEST(CohesionVanDerWaals, FormulaCapAndCutOff) {
    ContactCoefficients c;
    const double r_eff = 0.25 * kD;  // equal spheres: R* = r/2
    c.vdw_ar6 = kA * r_eff / 6.0, c.vdw_s_min = kSmin, c.vdw_s_cut = kScut;
    for (double s : {1e-9, 1e-8, 1e-7, 9e-7})
        EXPECT_NEAR(CohesionVanDerWaals::force(c, -s), kA * r_eff / (6 * s * s), 1e-12 * kA * r_eff / (6 * s * s));
    const double f0 = kA * r_eff / (6 * kSmin * kSmin);
    EXPECT_DOUBLE_EQ(CohesionVanDerWaals::force(c, -1e-10), f0);  // inside the cap
    EXPECT_DOUBLE_EQ(CohesionVanDerWaals::force(c, 0.0), f0);     // touching
    EXPECT_DOUBLE_EQ(CohesionVanDerWaals::force(c, 1e-6), f0);    // overlapping
    EXPECT_EQ(CohesionVanDerWaals::force(c, -kScut), 0.0);
    EXPECT_EQ(CohesionVanDerWaals::force(c, -2 * kScut), 0.0);
    // The review's Bond number for 100 µm, 900 kg/m³ and A = 1e-20 J at 0.4 nm is about 56.
    EXPECT_NEAR(f0 / (mass() * 9.81), 56.0, 1.0);
}

TEST(CohesionVanDerWaals, DerjaguinLimitOfHamakerSpheres) {
    // Unequal spheres, gaps from 1 nm to 1 µm: −dU/ds by central differences against A R*/(6 s²).
    const double r1 = 0.5 * kD, r2 = 0.3 * kD, r_eff = r1 * r2 / (r1 + r2);
    for (double s : {1e-9, 1e-8, 1e-7}) {
        const double h = 1e-3 * s;  // the attraction is dU/ds > 0 (U < 0 deepens as s closes)
        const double f_exact = (hamaker_energy(kA, r1, r2, s + h) - hamaker_energy(kA, r1, r2, s - h)) / (2 * h);
        const double f_limit = kA * r_eff / (6 * s * s);
        // The limit's relative error grows like s/R*: below 0.1 % while s/R* < 1e-3.
        EXPECT_NEAR(f_limit / f_exact, 1.0, 2.0 * s / r_eff + 1e-6) << "s = " << s;
    }
}

TEST(CohesionVanDerWaals, TwoSpheresAttractAcrossAGap) {
    const ContactTable t = table(kA, 0.0);
    EXPECT_GE(t.cohesion_range(), kScut);
    DemSystem dem = system(t);
    const double s0 = 50e-9, c = 10 * kD;
    auto& p = dem.particles();
    p.add(dem.species()[0], 0, c, c, c);
    p.add(dem.species()[0], 0, c + kD + s0, c, c);
    p.id[0] = 0, p.id[1] = 1;
    dem.initialise();
    const double f = kA * (0.25 * kD) / (6 * s0 * s0);
    const std::size_t a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
    EXPECT_NEAR(p.fx[a], f, 1e-9 * f);   // towards +x, the partner
    EXPECT_NEAR(p.fx[b], -f, 1e-9 * f);
    EXPECT_EQ(p.fy[a], 0.0);
    dem.step();
    // Velocity Verlet: after one step each has gained (F(0) + F(dt))/2 dt / m; F grows as s shrinks.
    const double dv = f / mass() * dem.dt();
    EXPECT_GT(p.vx[a], 0.999 * dv);
    EXPECT_LT(p.vx[a], 1.01 * dv);
    EXPECT_NEAR(p.vx[a] + p.vx[b], 0.0, 1e-12 * dv);  // momentum
    // Beyond the cut-off nothing acts.
    DemSystem far = system(t);
    auto& q = far.particles();
    q.add(far.species()[0], 0, c, c, c);
    q.add(far.species()[0], 0, c + kD + 2 * kScut, c, c);
    far.initialise();
    EXPECT_EQ(q.fx[0], 0.0);
    EXPECT_EQ(q.fx[1], 0.0);
}

TEST(CohesionVanDerWaals, SphereIsPulledToAWall) {
    DemSystem dem = system(table(0.0, kA));  // only the wall is cohesive
    const double s0 = 20e-9;
    auto& p = dem.particles();
    p.add(dem.species()[0], 0, 10 * kD, 10 * kD, 0.5 * kD + s0);
    dem.initialise();
    const double f = kA * (0.5 * kD) / (6 * s0 * s0);  // sphere–plane: R* = r
    EXPECT_NEAR(p.fz[0], -f, 1e-9 * f);
    EXPECT_EQ(p.fx[0], 0.0);
}

// A touching pair pulled apart along x by equal and opposite forces, raised slowly (quasi-statically,
// over 300 collision times) to `pull` and then held for 300 more: returns the surface gap at the end,
// or as soon as it exceeds twice the cut-off (the pair is then torn apart).
double gap_after_pull(double pull) {
    DemSystem dem = system(table(kA, 0.0), true);
    auto& p = dem.particles();
    const double c = 10 * kD;
    const double f0 = kA * (0.25 * kD) / (6 * kSmin * kSmin);
    const double delta0 = f0 / 7.0;  // equilibrium overlap under the attraction alone
    p.add(dem.species()[0], 0, c, c, c);
    p.add(dem.species()[0], 0, c + kD - delta0, c, c);
    dem.initialise();
    const long ramp = static_cast<long>(300 * dem.contacts().min_collision_time() / dem.dt());
    double gap = 0.0;
    for (long k = 0; k < 2 * ramp; ++k) {
        const double f = pull * std::min(1.0, static_cast<double>(k) / ramp);
        const std::size_t a = p.x[0] < p.x[1] ? 0 : 1;  // the list sorts particles
        p.ex[a] = -f, p.ex[1 - a] = f;
        dem.step();
        gap = std::fabs(p.x[1] - p.x[0]) - kD;
        if (gap > 2 * kScut) break;
    }
    return gap;
}

TEST(CohesionVanDerWaals, PullOffAtTheCappedForce) {
    const double f_pull = kA * (0.25 * kD) / (6 * kSmin * kSmin);
    EXPECT_LT(gap_after_pull(0.95 * f_pull), kSmin);  // still in contact
    EXPECT_GT(gap_after_pull(1.05 * f_pull), kScut);  // torn apart, beyond the cut-off
}

TEST(CohesionVanDerWaals, BadInputIsInputError) {
    EXPECT_THROW(table(-1e-20, 0.0), InputError);
    EXPECT_THROW(table(1e-15, 0.0), InputError);
    EXPECT_THROW(table(kA, 0.0, 1e-9, 1e-9), InputError);
    EXPECT_THROW(table(kA, 0.0, 0.0, 1e-6), InputError);
    // A Hamaker constant of zero everywhere runs the model without cohesion.
    EXPECT_EQ(table(0.0, 0.0).families().cohesion, CohesionKind::None);
    EXPECT_EQ(table(0.0, 0.0).cohesion_range(), 0.0);
}
