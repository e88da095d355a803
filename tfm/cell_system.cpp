#include "tfm/cell_system.hpp"

#include <cmath>

// GCC 12 with -march=native warns inside Eigen's AVX-512 kernels (false positive; see core/grid).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/grid/banded_cholesky.hpp"

namespace mlf::tfm {

namespace {
// Widest band solved directly (see core/grid/banded_cholesky.hpp); a periodic z axis (band
// nx (nz − 1)) goes to conjugate gradients.
constexpr std::size_t kMaxDirectBandwidth = 256;

// y = A x for the system's matrix (diagonal plus links), from its stencil.
void multiply(const grid::StaggeredGrid& g, const CellSystem& sys, const std::vector<double>& x, std::vector<double>& y) {
    const int nx = g.n(0), nz = g.n(2);
    for (std::size_t c = 0; c < x.size(); ++c) y[c] = sys.diag[c] * x[c];
    auto link = [&](std::size_t a, std::size_t b, double c) {
        const double q = c * (x[a] - x[b]);
        y[a] += q;
        y[b] -= q;
    };
    for (int k = 0; k < nz; ++k)
        for (int i = sys.px ? 0 : 1; i < nx; ++i) link(g.cell((i - 1 + nx) % nx, 0, k), g.cell(i, 0, k), sys.cx[g.face(0, i, 0, k)]);
    for (int k = 1; k < nz; ++k)
        for (int i = 0; i < nx; ++i) link(g.cell(i, 0, k - 1), g.cell(i, 0, k), sys.cz[g.face(2, i, 0, k)]);
}

// The band Cholesky solve of the system; false when it is not positive definite or misses the
// tolerance after one refinement step (the caller then iterates from the guess in x).
bool solve_direct(const grid::StaggeredGrid& g, CellSystem& sys, std::vector<double>& x, double tolerance) {
    const int nx = g.n(0), nz = g.n(2);
    const std::size_t n = g.cell_count();
    grid::BandedCholesky& L = sys.band;
    L.reset(n, static_cast<std::size_t>(nx));
    for (std::size_t c = 0; c < n; ++c) L.at(c, c) = sys.diag[c];
    for (int k = 0; k < nz; ++k)
        for (int i = sys.px ? 0 : 1; i < nx; ++i)
            L.add_link(g.cell((i - 1 + nx) % nx, 0, k), g.cell(i, 0, k), sys.cx[g.face(0, i, 0, k)]);
    for (int k = 1; k < nz; ++k)
        for (int i = 0; i < nx; ++i) L.add_link(g.cell(i, 0, k - 1), g.cell(i, 0, k), sys.cz[g.face(2, i, 0, k)]);
    if (!L.factor()) return false;
    double b_norm = 0.0;
    for (double v : sys.rhs) b_norm += v * v;
    b_norm = std::sqrt(b_norm);
    std::vector<double> guess = x;
    x = sys.rhs;
    L.solve(x);
    std::vector<double>& r = sys.residual;
    r.resize(n);
    for (int pass = 0; pass < 2; ++pass) {
        multiply(g, sys, x, r);
        double rr = 0.0;
        for (std::size_t c = 0; c < n; ++c) {
            r[c] = sys.rhs[c] - r[c];
            rr += r[c] * r[c];
        }
        if (std::sqrt(rr) <= tolerance * b_norm) return true;
        if (pass == 1) break;
        L.solve(r);
        for (std::size_t c = 0; c < n; ++c) x[c] += r[c];
    }
    x = std::move(guess);
    return false;
}
}  // namespace

void solve_cell_system(const grid::StaggeredGrid& g, CellSystem& sys, std::vector<double>& x, double tolerance,
                       const char* what) {
    const int nx = g.n(0), nz = g.n(2);
    if (!sys.pz && static_cast<std::size_t>(nx) <= kMaxDirectBandwidth && solve_direct(g, sys, x, tolerance)) return;
    const auto n = static_cast<Eigen::Index>(g.cell_count());
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(n) * 5);
    std::vector<double> diag(sys.diag);
    auto link = [&](std::size_t a, std::size_t b, double c) {
        if (c == 0.0) return;
        diag[a] += c;
        diag[b] += c;
        t.emplace_back(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b), -c);
        t.emplace_back(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(a), -c);
    };
    for (int k = 0; k < nz; ++k)
        for (int i = sys.px ? 0 : 1; i < nx; ++i)
            link(g.cell((i - 1 + nx) % nx, 0, k), g.cell(i, 0, k), sys.cx[g.face(0, i, 0, k)]);
    for (int k = sys.pz ? 0 : 1; k < nz; ++k)
        for (int i = 0; i < nx; ++i) link(g.cell(i, 0, (k - 1 + nz) % nz), g.cell(i, 0, k), sys.cz[g.face(2, i, 0, k)]);
    for (Eigen::Index c = 0; c < n; ++c) t.emplace_back(c, c, diag[static_cast<std::size_t>(c)]);
    Eigen::SparseMatrix<double, Eigen::RowMajor> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::Map<const Eigen::VectorXd> b(sys.rhs.data(), n);
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    if (b.norm() == 0.0) {
        xv.setZero();
        return;
    }
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double, Eigen::RowMajor>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(tolerance);
    cg.setMaxIterations(std::max<int>(2000, static_cast<int>(n)));
    cg.compute(A);
    Eigen::VectorXd guess = xv;
    xv = cg.solveWithGuess(b, guess);
    if (cg.info() != Eigen::Success || !std::isfinite(cg.error()) || cg.error() > tolerance)
        throw SolverError(fmt::format("{} solve did not converge (relative residual {:.3g} after {} iterations); "
                                      "reduce the time step",
                                      what, cg.error(), cg.iterations()));
}

}  // namespace mlf::tfm
