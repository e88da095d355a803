// Two-fluid model against exact results (docs/physics/tfm.md §5): conservation, hydrostatics, bed weight,
// minimum fluidisation from the drag law's own formula, Haff cooling, failure detection on both
// sides of the explicit-drag limit, and closure-file coefficients changing a run as the theory says.
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <numeric>

#include <gtest/gtest.h>

#include "closures/drag_law.hpp"
#include "closures/ktgf/closure_file.hpp"
#include "core/errors.hpp"
#include "tests/tfm/tfm_test_setup.hpp"

namespace mlf::tfm {
namespace {

using testing::box;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// A bed of 500 µm glass (ρ_s = 2500) in air, settled from ε_s = 0.59 in a 4 × 40 column of 4 × 40 cm.
TfmSettings column(double U, const std::string& drag = "wen_yu", int nz = 40) {
    TfmSettings s = box(4, nz, 0.04, 0.01 * nz, U, true);
    s.drag = drag;
    return s;
}

TfmSolver settled_bed(TfmSettings s, double settle_time = 0.4) {
    const double U = s.bc.face(2, 0).background_velocity;
    s.bc.face(2, 0).background_velocity = 0.0;
    TfmSolver solver(s);
    solver.set_state(initial_bed(s, 0.2, 0.59, false));
    solver.advance_to(settle_time);
    TfmState st = solver.state();
    s.bc.face(2, 0).background_velocity = U;
    TfmSolver out(s);
    out.set_state(st);
    return out;
}

// Frictional pressure drop over the column: inlet-face pressure (extrapolated) minus outlet, minus
// the gas head.
double bed_pressure_drop(const TfmSolver& solver) {
    const auto& s = solver.settings();
    const double p_inlet = 1.5 * solver.row_pressure(0) - 0.5 * solver.row_pressure(1);
    return p_inlet - s.bc.face(2, 1).pressure - s.phases.rho_g * s.phases.gravity * s.grid.length(2);
}

double bed_weight_per_area(const TfmSolver& solver) {
    const auto& s = solver.settings();
    return solver.solids_mass() * (1.0 - s.phases.rho_g / s.phases.rho_s) * s.phases.gravity /
           (s.grid.length(0) * s.grid.length(1));
}

TEST(TfmValidation, EachPhaseMassConservedPerStepInClosedBox) {
    // Closed box (all walls), a bed with a void in it: violent motion, no inflow or outflow.
    TfmSettings s = box(8, 24, 0.08, 0.24, -1.0, false);
    TfmSolver solver(s);
    TfmState st = initial_bed(s, 0.16, 0.55, false);
    for (int k = 3; k < 8; ++k)
        for (int i = 3; i < 5; ++i) st.eps_s[s.grid.cell(i, 0, k)] = 0.0;
    solver.set_state(st);
    double ms = solver.solids_mass(), mg = solver.gas_mass(), worst = 0.0;
    for (int n = 0; n < 300; ++n) {
        solver.step();
        const double ms1 = solver.solids_mass(), mg1 = solver.gas_mass();
        worst = std::max({worst, rel(ms1, ms), rel(mg1, mg)});
        ms = ms1;
        mg = mg1;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", worst);
    RecordProperty("max_relative_mass_change_per_step", text);
    EXPECT_LT(worst, 1e-10);
    EXPECT_GT(solver.state().time, 0.01);
}

TEST(TfmValidation, EachPhaseMassConservedPerStepInLaterallyPeriodicBox) {
    // Periodic in x, walls at bottom and top, a bed with an off-centre void: the void and the
    // solids cross the periodic faces.
    TfmSettings s = box(8, 24, 0.08, 0.24, -1.0, false);
    s.bc.set_periodic(0);
    TfmSolver solver(s);
    TfmState st = initial_bed(s, 0.16, 0.55, false);
    for (int k = 3; k < 8; ++k)
        for (int i : {0, 7}) st.eps_s[s.grid.cell(i, 0, k)] = 0.0;
    for (double& v : st.u_s[0]) v = 0.2;
    solver.set_state(st);
    double ms = solver.solids_mass(), mg = solver.gas_mass(), worst = 0.0;
    for (int n = 0; n < 300; ++n) {
        solver.step();
        const double ms1 = solver.solids_mass(), mg1 = solver.gas_mass();
        worst = std::max({worst, rel(ms1, ms), rel(mg1, mg)});
        ms = ms1;
        mg = mg1;
    }
    // The face pair x = 0 ≡ x = L carries one value.
    const auto& g = s.grid;
    for (int k = 0; k < g.n(2); ++k)
        EXPECT_EQ(solver.state().u_s[0][g.face(0, 0, 0, k)], solver.state().u_s[0][g.face(0, g.n(0), 0, k)]);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", worst);
    RecordProperty("max_relative_mass_change_per_step", text);
    EXPECT_LT(worst, 1e-10);
    EXPECT_GT(solver.state().time, 0.01);
}

TEST(TfmValidation, SettledBedIsHydrostatic) {
    // At rest the gas carries only its own weight, ∂p/∂z = −ρ_g g, and the solids pressure carries
    // the bed: ∂P/∂z = −ε_s(ρ_s − ρ_g)g (solids momentum with u = 0, Model A).
    // The step is held at 1e-4 s: with the frictional viscosity of the packed bed (Schaeffer's
    // μ_f at its 100 Pa s cap) far beyond its explicit limit, the split of the viscous force (from
    // u^n) and the implicit solids-pressure correction leaves a residual creep that grows with the
    // step: a fraction of a µm/s in the bed interior at 1e-3 s (gas gradient 1.8e-3 off ρ_g g), none
    // at 1e-4 s (2e-8)
    // (docs/validation/tfm.md, "what misses").
    TfmSettings s = column(0.0);
    s.numerics.dt_max = 1e-4;
    TfmSolver solver = settled_bed(s, 1.0);
    const auto& g = s.grid;
    const auto& st = solver.state();
    const std::vector<double> P = solver.solids_pressure();
    const double rg = s.phases.rho_g, rs = s.phases.rho_s, grav = s.phases.gravity, dz = g.h(2);
    double worst_gas = 0.0, worst_solids = 0.0;
    // Bed interior (k < 17) and freeboard (k > 21); the two cells of the bed surface still creep
    // (about 0.5 mm/s at 1 s) and are left out.
    for (int k = 0; k + 1 < g.n(2); ++k) {
        if (k >= 17 && k <= 21) continue;
        const double dpdz = (solver.row_pressure(k + 1) - solver.row_pressure(k)) / dz;
        worst_gas = std::max(worst_gas, rel(-dpdz, rg * grav));
    }
    for (int k = 0; k + 1 < 17; ++k) {  // inside the bed (surface near z = 0.19 m)
        const std::size_t a = g.cell(1, 0, k), b = g.cell(1, 0, k + 1);
        const double eps_f = 0.5 * (st.eps_s[a] + st.eps_s[b]);
        worst_solids = std::max(worst_solids, rel(-(P[b] - P[a]) / dz, eps_f * (rs - rg) * grav));
    }
    RecordProperty("gas_gradient_error", std::to_string(worst_gas));
    RecordProperty("solids_gradient_error", std::to_string(worst_solids));
    EXPECT_LT(worst_gas, 1e-3);
    EXPECT_LT(worst_solids, 0.02);
}

// Time-mean ΔP/W over 3 s of a slugging 4 × 80 column (Wen–Yu, U = 0.35 m/s ≈ 2 U_mf), with the
// default van Leer and with first-order upwind convection. Measured (this build): van Leer 1.0004,
// upwind 1.0004 (blocks of 0.5 s scatter by about ±0.01), at the flow's own step (mean 7.7e-4 s).
// With the excess of the frictional viscosity point-implicit instead of integrated by RKL1
// (tfm_momentum.cpp) the ratio grew with the step: 1.048 at 5e-4 s, 1.087 at 1e-3 s; the earlier
// 1.0084 was measured under the former Θ-change limit, which held the step smaller.
class PressureDrop : public ::testing::TestWithParam<grid::Limiter> {};

TEST_P(PressureDrop, EqualsBedWeightAboveMinimumFluidisation) {
    // A 0.8 m column, so that the slugs of this narrow bed never reach the top (where the solids
    // would push on the outlet's solids wall and the gas would carry more than the bed).
    TfmSettings s = column(0.35, "wen_yu", 80);  // about twice Wen–Yu's U_mf (0.18 m/s at ρ_s = 2500, docs/physics/tfm.md §5)
    s.numerics.convection = GetParam();
    TfmSolver solver = settled_bed(s);
    solver.advance_to(0.7);
    double sum_dp = 0.0, sum_w = 0.0;
    const double t_start = solver.state().time;
    int n = 0;
    for (int j = 1; j <= 300; ++j, ++n) {  // 3 s of samples every 10 ms
        solver.advance_to(t_start + 0.01 * j);
        sum_dp += bed_pressure_drop(solver);
        sum_w += bed_weight_per_area(solver);
    }
    const double ratio = sum_dp / sum_w;
    RecordProperty("dp_over_weight", std::to_string(ratio));
    EXPECT_NEAR(ratio, 1.0, 0.02) << "mean dp " << sum_dp / n << " Pa, weight " << sum_w / n << " Pa";
}

INSTANTIATE_TEST_SUITE_P(TfmValidation, PressureDrop, ::testing::Values(grid::Limiter::VanLeer, grid::Limiter::Upwind),
                         [](const auto& info) { return grid::to_string(info.param); });

// The homogeneous-bed exact result U = (ρ_s−ρ_g)g d²(1−φ)/(18μ F_d(φ, Re)), solved for U (Re depends on it).
double analytic_umf(const std::string& drag, double phi, const PhaseProperties& p) {
    const DragLaw law = make_drag_law(drag);
    double U = 0.1;
    for (int it = 0; it < 200; ++it) {
        const double re = p.rho_g * p.d * U / p.mu_g;
        U = (p.rho_s - p.rho_g) * p.gravity * p.d * p.d * (1.0 - phi) / (18.0 * p.mu_g * law.F_d(phi, re));
    }
    return U;
}

// Intersection of ΔP(U) = aU + bU² (least squares through the origin, Ergun-like) with W.
double intersect_with_weight(const std::vector<double>& U, const std::vector<double>& dp, double W) {
    double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
    for (std::size_t j = 0; j < U.size(); ++j) {
        const double x1 = U[j], x2 = U[j] * U[j];
        s11 += x1 * x1, s12 += x1 * x2, s22 += x2 * x2, r1 += x1 * dp[j], r2 += x2 * dp[j];
    }
    const double det = s11 * s22 - s12 * s12, a = (r1 * s22 - r2 * s12) / det, b = (s11 * r2 - s12 * r1) / det;
    return b != 0.0 ? (-a + std::sqrt(a * a + 4 * b * W)) / (2 * b) : W / a;
}

// The sweep over the fixed-bed branch, measured two ways: the pressure gradient in the bed
// interior (rows 2–14, the homogeneous bed the analytical U_mf describes) against the weight of
// that bed per unit height, which the test checks; and the whole-column drop against the whole
// bed weight, recorded only: its partly filled surface cells add weight with little drag, which
// put it 4.6 % above the analytical value.
TEST(TfmValidation, MinimumFluidisationFromVelocitySweepMatchesDragLaw) {
    TfmSettings s = column(0.0);
    TfmSolver base = settled_bed(s);
    const int k_lo = 2, k_hi = 14;
    double phi = 0.0;
    int cells = 0;
    for (int k = k_lo; k <= k_hi; ++k)
        for (int i = 0; i < 4; ++i, ++cells) phi += base.state().eps_s[s.grid.cell(i, 0, k)];
    phi /= cells;
    const double u_a = analytic_umf(s.drag, phi, s.phases);
    const auto& ph = s.phases;
    std::vector<double> U{0.5 * u_a, 0.7 * u_a, 0.9 * u_a}, grad, dp;
    for (double u : U) {
        TfmSettings su = s;
        su.bc.face(2, 0).background_velocity = u;
        TfmSolver run(su);
        TfmState st = base.state();
        st.time = 0.0;
        run.set_state(st);
        run.advance_to(0.15);
        grad.push_back((run.row_pressure(k_lo) - run.row_pressure(k_hi)) / ((k_hi - k_lo) * s.grid.h(2)) -
                       ph.rho_g * ph.gravity);
        dp.push_back(bed_pressure_drop(run));
    }
    const double u_mf = intersect_with_weight(U, grad, phi * (ph.rho_s - ph.rho_g) * ph.gravity);
    const double u_column = intersect_with_weight(U, dp, bed_weight_per_area(base));
    RecordProperty("u_mf_sweep_interior", std::to_string(u_mf));
    RecordProperty("u_mf_sweep_column", std::to_string(u_column));
    RecordProperty("u_mf_analytic", std::to_string(u_a));
    EXPECT_LT(rel(u_mf, u_a), 0.05) << "phi " << phi << " sweep " << u_mf << " analytic " << u_a;
}

// Homogeneous cooling without gas coupling and gravity: Θ = Θ₀/(1+t/t₀)², 1/t₀ = 4(1−e²)ε_s g₀√Θ₀/(d√π).
// The solids translate uniformly at (ux, uz) through the periodic faces: the cooling state is
// Galilean invariant, so the translation must neither heat the solids nor lose momentum.
struct Cooling {
    double theta_t0, theta_3t0, t0;
    double max_velocity_error;  // max |u_s − u_0| over all faces at 3t₀ [m/s]
};

Cooling homogeneous_cooling(const TfmSettings& base, double ux, double uz) {
    TfmSettings s = base;
    s.numerics.max_theta_change = 0.005;
    s.numerics.dt_max = 1e-3;
    TfmSolver solver(s);
    TfmState st = initial_bed(s, 1.0, 0.3, false);
    std::fill(st.theta.data.begin(), st.theta.data.end(), 0.01);
    std::fill(st.u_s[0].begin(), st.u_s[0].end(), ux);
    std::fill(st.u_s[2].begin(), st.u_s[2].end(), uz);
    solver.set_state(st);
    const double e = s.ktgf.coefficients.e, eps = 0.3, g0 = (1 - 0.15) / (0.7 * 0.7 * 0.7);
    const double t0 = s.phases.d * std::sqrt(M_PI) / (4 * (1 - e * e) * eps * g0 * 0.1);
    Cooling c{0, 0, t0, 0};
    solver.advance_to(t0);
    c.theta_t0 = solver.state().theta[0];
    solver.advance_to(3 * t0);
    c.theta_3t0 = solver.state().theta[0];
    for (double v : solver.state().u_s[0]) c.max_velocity_error = std::max(c.max_velocity_error, std::abs(v - ux));
    for (double v : solver.state().u_s[2]) c.max_velocity_error = std::max(c.max_velocity_error, std::abs(v - uz));
    return c;
}

TEST(TfmValidation, PeriodicBoxWithoutGasCoolsByHaffsLaw) {
    // 8 × 8 cells of 5 mm, periodic in x and z, solids translating at (0.5, −0.3) m/s.
    const Cooling c = homogeneous_cooling(testing::periodic_box(8, 0.04), 0.5, -0.3);
    EXPECT_NEAR(c.t0, 0.0157, 5e-5);  // docs/physics/tfm.md §5: 15.7 ms
    RecordProperty("theta_t0_over_haff", std::to_string(c.theta_t0 / (0.01 / 4)));
    RecordProperty("theta_3t0_over_haff", std::to_string(c.theta_3t0 / (0.01 / 16)));
    EXPECT_LT(rel(c.theta_t0, 0.01 / 4), 0.02);
    EXPECT_LT(rel(c.theta_3t0, 0.01 / 16), 0.02);
    EXPECT_LT(c.max_velocity_error, 1e-9);
}

TEST(TfmValidation, ClosureFileRestitutionChangesCoolingAsTheTheorySays) {
    ktgf::KtgfClosureFile f;
    f.coefficients.e = 0.8;
    const auto path = std::filesystem::temp_directory_path() / "mlf_tfm_e08.toml";
    ktgf::write_ktgf_closure_file(path, f);
    TfmSettings s = testing::periodic_box(4, 0.04);
    s.ktgf = ktgf::make_ktgf_set(ktgf::read_ktgf_closure_file(path));
    std::filesystem::remove(path);
    const Cooling c = homogeneous_cooling(s, 0.0, 0.0);
    // e = 0.8: t₀ = 15.685 ms · (1 − 0.81)/(1 − 0.64) = 8.278 ms, and Θ(t₀) = Θ₀/4 again.
    EXPECT_NEAR(c.t0, 0.015685 * 0.19 / 0.36, 2e-5);
    EXPECT_LT(rel(c.theta_t0, 0.01 / 4), 0.02);
}

// Decay of a solids vortex cell ψ = A (L/π) sin(πx/L) sin(πz/L) in a gas-free, gravity-free closed
// box with free-slip walls: u_s = ∂ψ/∂z, w_s = −∂ψ/∂x is divergence free and an eigenmode of the
// viscous operator, decaying as exp(−2νk²t), ν = μ_s/(ε_sρ_s), k = π/L (e = 1: no dissipation;
// A small: negligible heating and convection). Initialised from ψ at the cell corners, so the
// discrete divergence is zero too.
double vortex_decay_rate(const ktgf::KtgfSet& set) {
    const double L = 0.02, A = 1e-3;
    TfmSettings s = box(16, 16, L, L, -1.0, false);
    s.drag_enabled = false;
    s.phases.gravity = 0.0;
    s.ktgf = set;
    s.ktgf.names.friction = "none";
    s.ktgf.friction = ktgf::FrictionNone{};
    // The viscous update is point-implicit (stable at any Δt) but slows smooth modes by the factor
    // 1/(1 + D Δt/M), D the operator diagonal; Δt ≤ 2e-5 s keeps that below 1 % here.
    s.numerics.dt_max = s.numerics.dt_initial = 2e-5;
    TfmSolver solver(s);
    TfmState st = initial_bed(s, 1.0, 0.3, false);
    std::fill(st.theta.data.begin(), st.theta.data.end(), 0.01);
    const auto& g = s.grid;
    const double h = g.h(0);
    auto psi = [&](int i, int k) { return A * L / M_PI * std::sin(M_PI * i * h / L) * std::sin(M_PI * k * h / L); };
    for (int k = 0; k < g.n(2); ++k)
        for (int i = 0; i <= g.n(0); ++i) st.u_s[0][g.face(0, i, 0, k)] = (psi(i, k + 1) - psi(i, k)) / h;
    for (int k = 0; k <= g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) st.u_s[2][g.face(2, i, 0, k)] = -(psi(i + 1, k) - psi(i, k)) / h;
    auto energy = [&](const TfmState& x) {
        double e = 0;
        for (int a : {0, 2})
            for (double v : x.u_s[a]) e += v * v;
        return e;
    };
    const double e0 = energy(st);
    solver.set_state(st);
    const double t = 0.05;
    solver.advance_to(t);
    return -0.5 * std::log(energy(solver.state()) / e0) / t;  // amplitude decay rate
}

TEST(TfmValidation, ClosureFileViscosityPrefactorChangesShearDecay) {
    ktgf::KtgfClosureFile f;
    f.coefficients.e = 1.0;
    const double rate1 = vortex_decay_rate(ktgf::make_ktgf_set(f));
    f.coefficients.c_mu = 2.0;
    const auto path = std::filesystem::temp_directory_path() / "mlf_tfm_cmu2.toml";
    ktgf::write_ktgf_closure_file(path, f);
    const double rate2 = vortex_decay_rate(ktgf::make_ktgf_set(ktgf::read_ktgf_closure_file(path)));
    std::filesystem::remove(path);
    // 2νk² with μ_s(ε = 0.3, Θ = 0.01, e = 1, Gidaspow) from closures/ktgf.
    const double g0 = 0.85 / 0.343;
    const double mu = ktgf::ShearViscosityGidaspow{}.mu_s(0.3, g0, 0.01, 2500.0, 5e-4, 1.0);
    const double expected = 2.0 * mu / (0.3 * 2500.0) * (M_PI / 0.02) * (M_PI / 0.02);
    RecordProperty("decay_rate_c1", std::to_string(rate1));
    RecordProperty("decay_rate_c2", std::to_string(rate2));
    EXPECT_LT(rel(rate1, expected), 0.03) << rate1 << " vs " << expected;
    EXPECT_LT(rel(rate2, 2.0 * expected), 0.03) << rate2 << " vs " << 2 * expected;
}

TEST(TfmValidation, ExplicitDragFailsWhereImplicitDragRuns) {
    // Gas drag relaxation time ε_gρ_g/β ≈ 0.4·1.2/2.9e4 ≈ 2e-5 s in the packed bed: explicit drag is
    // unstable at Δt = 1e-4 s and stable at 2e-6 s; the implicit coupled solve runs at 1e-4 s.
    auto run = [](bool implicit, double dt) {
        TfmSettings s = column(0.1);
        s.numerics.adaptive = false;
        s.numerics.implicit_drag = implicit;
        s.numerics.dt_initial = s.numerics.dt_max = dt;
        s.numerics.dt_min = std::min(s.numerics.dt_min, dt);
        TfmSolver solver(s);
        solver.set_state(initial_bed(s, 0.2, 0.59, false));
        solver.advance_to(400 * dt);
        return solver.solids_mass();
    };
    EXPECT_NO_THROW(run(true, 1e-4));
    EXPECT_NO_THROW(run(false, 2e-6));
    try {
        run(false, 1e-4);
        FAIL() << "explicit drag at dt = 1e-4 s should fail";
    } catch (const SolverError& err) {
        EXPECT_NE(std::string(err.what()).find("reduce dt"), std::string::npos) << err.what();
    }
}

TEST(TfmValidation, OverpackingWithoutFrictionIsDetected) {
    // Without frictional pressure nothing stops a settling bed at packing: the solver must stop
    // with SolverError (exit 3) instead of returning ε_s > packing.
    TfmSettings s = column(0.0);
    s.ktgf.names.friction = "none";
    s.ktgf.friction = ktgf::FrictionNone{};
    TfmSolver solver(s);
    solver.set_state(initial_bed(s, 0.2, 0.59, false));
    EXPECT_THROW(solver.advance_to(1.0), SolverError);
}

}  // namespace
}  // namespace mlf::tfm
