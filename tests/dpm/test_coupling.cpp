// Validation of the gas–particle coupling: momentum conservation of the drag exchange (to
// round-off, in 2D and 3D), and the terminal velocity of a single sphere in still gas against the
// root of its drag law's force balance.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "cfd_fixture.hpp"
#include "dpm/bed_builder.hpp"

using namespace mlf;
using namespace mlf::dpm;
using namespace mlf::dpm::test;

namespace {
void drag_exchange_balances(std::array<double, 3> box, std::array<int, 3> cells) {
    CfdChoice c;
    c.box = box;
    c.cells = cells;
    c.inlet_velocity = 1.5;
    c.contact.friction = 0.1;
    auto sim = make_cfd(c);
    auto& p = sim->dem().particles();
    LatticeFill fill;
    fill.lo = {0, 0, 0.005};
    fill.hi = {box[0], box[1], box[2] - 0.01};
    fill.count = 60;
    fill.spacing = 1.6;
    fill.seed = 3;
    fill_lattice(sim->dem(), fill);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] = u(rng), p.vy[i] = u(rng), p.vz[i] = u(rng);
    sim->initialise();
    for (int s = 0; s < 20; ++s) {
        sim->step();
        for (int a : sim->gas().grid().active_axes()) {
            const double particles = sim->coupling().particle_drag_momentum(a);
            const double gas = sim->gas().drag_momentum(a);
            EXPECT_NEAR(gas + particles, 0.0, 1e-12 * std::max(std::fabs(particles), 1e-9))
                << "axis " << a << " step " << s << ": particles " << particles << " gas " << gas;
        }
    }
}
}  // namespace

TEST(Coupling, DragExchangeConservesMomentumPseudo2D) { drag_exchange_balances({0.04, 0.01, 0.06}, {4, 1, 6}); }

TEST(Coupling, DragExchangeConservesMomentum3D) { drag_exchange_balances({0.04, 0.02, 0.06}, {4, 2, 6}); }

// A 100 µm glass sphere falls from rest in still air (closed bottom, outlet at the top) with the
// Schiller–Naumann law. Terminal slip v_t solves m g (1 − ρ_g/ρ_s) = 3π μ d (1−φ) v F_d(φ, Re(v)),
// with φ the particle's own solid fraction in its cell. After 0.35 s (≈6 relaxation times) the
// fall speed must agree with v_t within 1 %.
TEST(Coupling, SingleParticleReachesTerminalVelocity) {
    CfdChoice c;
    c.box = {0.02, 0.005, 0.3};
    c.cells = {4, 1, 60};
    c.inlet = false;
    c.drag = "schiller_naumann";
    c.diameter = 1e-4;
    c.contact.k_n = 0.1;
    c.contact.e_n = 0.9;
    auto sim = make_cfd(c);
    auto& p = sim->dem().particles();
    p.add(sim->dem().species()[0], 0, 0.0105, 0.0025, 0.28);
    sim->initialise();
    while (sim->time() < 0.35) sim->step();
    const double phi = sim->coupling().solid_fraction_at_particles()[0];
    const double d = c.diameter, rho_g = 1.2, mu = 1.8e-5;
    const double m = c.density * kPi * d * d * d / 6.0;
    const double weight = m * 9.81 * (1.0 - rho_g / c.density);
    const DragLaw law = make_drag_law("schiller_naumann");
    auto excess = [&](double v) {
        const double re = rho_g * d * (1.0 - phi) * v / mu;
        return 3.0 * kPi * mu * d * (1.0 - phi) * v * law.F_d(phi, re) - weight;
    };
    double lo = 0.0, hi = 10.0;
    for (int it = 0; it < 200; ++it) (excess(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
    const double v_t = 0.5 * (lo + hi);
    const double v = -p.vz[0];
    std::printf("terminal velocity: measured %.5f m/s, drag law %.5f m/s (%+.3f%%), phi %.3g\n", v, v_t,
                100 * (v / v_t - 1), phi);
    EXPECT_NEAR(v / v_t, 1.0, 0.01);
}
