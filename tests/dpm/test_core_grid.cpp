// core/grid: staggered indexing, jet inflow and the pressure solver against exact solutions.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/grid/banded_cholesky.hpp"
#include "core/grid/boundary.hpp"
#include "core/grid/pressure_solver.hpp"
#include "core/grid/staggered_grid.hpp"

using namespace mlf;
using namespace mlf::grid;

TEST(StaggeredGrid, CountsAndIndexing) {
    StaggeredGrid g({15, 1, 45}, {0.01, 0.015, 0.01});
    EXPECT_TRUE(g.is_2d());
    EXPECT_EQ(g.active_axes().size(), 2u);
    EXPECT_EQ(g.cell_count(), 675u);
    EXPECT_EQ(g.face_count(0), 16u * 45u);
    EXPECT_EQ(g.face_count(2), 15u * 46u);
    EXPECT_EQ(g.cell(3, 0, 2), 3u + 15u * 2u);
    EXPECT_DOUBLE_EQ(g.cell_centre(2, 0), 0.005);
    EXPECT_NEAR(g.face_area(2), 0.01 * 0.015, 1e-15);
    EXPECT_THROW(StaggeredGrid({0, 1, 1}, {1, 1, 1}), InputError);
}

TEST(Boundary, JetInflowIsAreaWeighted) {
    BoundaryConditions bc;
    auto& in = bc.face(2, 0);
    in.kind = BoundaryKind::Inlet;
    in.background_velocity = 1.0;
    in.jets.push_back(Jet{0.075, 0.0, 0.01, 0.0, 20.0, 0.0, 0.15});
    // A cell covering the jet fully, one covering half of it, one outside; before, during and after.
    EXPECT_DOUBLE_EQ(bc.inflow(2, 0, 0.07, 0.08, 0.0, 0.015, 0.1), 20.0);
    EXPECT_DOUBLE_EQ(bc.inflow(2, 0, 0.075, 0.085, 0.0, 0.015, 0.1), 0.5 * 20.0 + 0.5 * 1.0);
    EXPECT_DOUBLE_EQ(bc.inflow(2, 0, 0.0, 0.01, 0.0, 0.015, 0.1), 1.0);
    EXPECT_DOUBLE_EQ(bc.inflow(2, 0, 0.07, 0.08, 0.0, 0.015, 0.2), 1.0);
    EXPECT_DOUBLE_EQ(bc.inflow(2, 1, 0.07, 0.08, 0.0, 0.015, 0.1), 0.0);
    EXPECT_NO_THROW(bc.validate({0, 0, 0}, {0.15, 0.015, 0.45}));
    bc.face(2, 0).jets[0].centre_a = 0.149;
    EXPECT_THROW(bc.validate({0, 0, 0}, {0.15, 0.015, 0.45}), InputError);
}

// -d/dz (K dp/dz) = s with p(top face) = p_out and zero flux at the bottom: with uniform K and
// s the exact solution is a parabola. Interior differences of a parabola are exact; the half-cell
// difference to the Dirichlet face shifts the whole discrete solution by exactly s h²/(8K).
TEST(PressureSolver, OneDimensionalParabolaExact) {
    const int nz = 20;
    const double h = 0.05, K = 2.0, s = 3.0, p_out = 100.0;
    StaggeredGrid g({1, 1, nz}, {0.1, 0.1, h});
    BoundaryConditions bc;
    bc.face(2, 1).kind = BoundaryKind::PressureOutlet;
    bc.face(2, 1).pressure = p_out;
    FaceField Kf(g, K);
    CellField rhs(g, s * g.cell_volume());
    CellField p(g, 0.0);
    PressureSolver solver(g);
    const auto rep = solver.solve(Kf, rhs, bc, p);
    EXPECT_LT(rep.relative_residual, 1e-10);
    const double L = nz * h;
    for (int k = 0; k < nz; ++k) {
        const double z = g.cell_centre(2, k);
        const double exact = p_out + s / (2 * K) * (L * L - z * z) + s * h * h / (8 * K);
        EXPECT_NEAR(p[g.cell(0, 0, k)], exact, 1e-9 * exact);
    }
}

TEST(PressureSolver, BiCgStabAgreesAndNeumannProblemIsMeanFree) {
    StaggeredGrid g({8, 3, 6}, {0.1, 0.2, 0.1});
    BoundaryConditions closed;
    FaceField Kf(g, 1.0);
    CellField rhs(g, 0.0);
    rhs[g.cell(1, 1, 1)] = 1.0;
    rhs[g.cell(6, 2, 4)] = -1.0;
    CellField p1(g, 0.0), p2(g, 0.0);
    PressureSolver cg(g), bi(g, {LinearSolverKind::BiCgStab, 1e-10, 2000});
    cg.solve(Kf, rhs, closed, p1);
    bi.solve(Kf, rhs, closed, p2);
    double mean = 0;
    for (std::size_t c = 0; c < g.cell_count(); ++c) {
        EXPECT_NEAR(p1[c], p2[c], 1e-7);
        mean += p1[c];
    }
    EXPECT_NEAR(mean, 0.0, 1e-9);
    EXPECT_GT(p1[g.cell(1, 1, 1)], p1[g.cell(6, 2, 4)]);
}

TEST(PressureSolver, NonConvergenceIsSolverError) {
    StaggeredGrid g({30, 1, 30}, {0.01, 0.01, 0.01});
    BoundaryConditions bc;
    bc.face(2, 1).kind = BoundaryKind::PressureOutlet;
    FaceField Kf(g, 1.0);
    CellField rhs(g, 1.0), p(g, 0.0);
    PressureSolver starved(g, {LinearSolverKind::ConjugateGradient, 1e-14, 2});
    EXPECT_THROW(starved.solve(Kf, rhs, bc, p), SolverError);
}

// A 5-point system on 7 × 9 cells with strongly varying link weights (1e-4 … 1e4, as the face
// coefficients of a packed zone next to a bubble) and a positive diagonal: the band Cholesky
// answer reproduces a manufactured solution to round-off, and an indefinite matrix is refused.
TEST(BandedCholesky, SolvesStiffFivePointSystemAndRefusesIndefinite) {
    const std::size_t nx = 7, nz = 9, n = nx * nz;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> expo(-4.0, 4.0);
    BandedCholesky A;
    A.reset(n, nx);
    for (std::size_t c = 0; c < n; ++c) A.at(c, c) = 1e-3;
    for (std::size_t k = 0; k < nz; ++k)
        for (std::size_t i = 0; i < nx; ++i) {
            const std::size_t c = i + nx * k;
            if (i > 0) A.add_link(c - 1, c, std::pow(10.0, expo(rng)));
            if (k > 0) A.add_link(c - nx, c, std::pow(10.0, expo(rng)));
        }
    std::vector<double> exact(n), b(n);
    for (std::size_t c = 0; c < n; ++c) exact[c] = std::sin(0.3 * static_cast<double>(c)) + 2.0;
    A.multiply(exact, b);
    BandedCholesky L = A;
    ASSERT_TRUE(L.factor());
    std::vector<double> x = b;
    L.solve(x);
    for (std::size_t c = 0; c < n; ++c) EXPECT_NEAR(x[c], exact[c], 1e-7 * std::abs(exact[c]));
    BandedCholesky bad = A;
    bad.at(5, 5) = -1.0;
    EXPECT_FALSE(bad.factor());
}

// The direct pressure solve gives the conjugate-gradient answer on a definite problem (outlet on
// top, variable K) and falls back to conjugate gradients on the singular closed box.
TEST(PressureSolver, DirectAgreesWithConjugateGradients) {
    StaggeredGrid g({12, 1, 20}, {0.01, 0.02, 0.01});
    BoundaryConditions bc;
    bc.face(2, 0).kind = BoundaryKind::Inlet;
    bc.face(2, 1).kind = BoundaryKind::PressureOutlet;
    bc.face(2, 1).pressure = 50.0;
    FaceField Kf(g, 1.0);
    for (int a : {0, 2})
        for (std::size_t f = 0; f < Kf[a].size(); ++f) Kf[a][f] = std::pow(10.0, static_cast<double>(f % 7) - 3.0);
    CellField rhs(g, 0.0);
    for (std::size_t c = 0; c < g.cell_count(); ++c) rhs[c] = std::cos(0.1 * static_cast<double>(c)) * 1e-4;
    CellField p_cg(g, 0.0), p_direct(g, 0.0);
    PressureSolver cg(g, {LinearSolverKind::ConjugateGradient, 1e-13, 20000});
    PressureSolver direct(g, {LinearSolverKind::Direct, 1e-12, 20000});
    cg.solve(Kf, rhs, bc, p_cg);
    const auto rep = direct.solve(Kf, rhs, bc, p_direct);
    EXPECT_LT(rep.relative_residual, 1e-12);
    for (std::size_t c = 0; c < g.cell_count(); ++c) EXPECT_NEAR(p_direct[c], p_cg[c], 1e-8 * std::abs(p_cg[c]) + 1e-9);
    BoundaryConditions closed;
    CellField src(g, 0.0), q(g, 0.0);
    src[g.cell(1, 0, 1)] = 1.0;
    src[g.cell(10, 0, 18)] = -1.0;
    EXPECT_NO_THROW(direct.solve(FaceField(g, 1.0), src, closed, q));
    double mean = 0.0;
    for (double v : q.data) mean += v;
    EXPECT_NEAR(mean, 0.0, 1e-9);
    EXPECT_GT(q[g.cell(1, 0, 1)], q[g.cell(10, 0, 18)]);
}
