#include "core/grid/pressure_solver.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

// GCC 12 with -march=native reports -Wmaybe-uninitialized inside its own AVX-512 intrinsics when
// Eigen's vectorised kernels are instantiated (a compiler false positive, not our code).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf::grid {

LinearSolverKind linear_solver_from_string(const std::string& name) {
    if (name == "cg") return LinearSolverKind::ConjugateGradient;
    if (name == "bicgstab") return LinearSolverKind::BiCgStab;
    if (name == "direct") return LinearSolverKind::Direct;
    const std::vector<std::string> known{"cg", "bicgstab", "direct"};
    throw InputError(fmt::format("unknown linear solver '{}'{}; known: cg, bicgstab, direct", name, did_you_mean(name, known)));
}

PressureSolver::PressureSolver(const StaggeredGrid& grid, PressureSolverSettings settings)
    : grid_(grid), settings_(settings) {
    if (!(settings_.tolerance > 0.0)) throw InputError("pressure solver: tolerance must be positive");
    if (settings_.max_iterations < 1) throw InputError("pressure solver: max_iterations must be >= 1");
}

namespace {
// Widest band the direct solve takes (a factor of n b² / 2 multiply-adds); wider systems (3D
// grids, a periodic axis that is not the fastest) go to conjugate gradients.
constexpr std::size_t kMaxDirectBandwidth = 256;

template <class Solver>
PressureSolveReport run_solver(Solver& solver, const Eigen::SparseMatrix<double>& A,
                               const Eigen::VectorXd& b, Eigen::VectorXd& x, const PressureSolverSettings& s) {
    solver.setTolerance(s.tolerance);
    solver.setMaxIterations(s.max_iterations);
    solver.compute(A);
    x = solver.solveWithGuess(b, x);
    PressureSolveReport r{static_cast<int>(solver.iterations()), solver.error()};
    if (solver.info() != Eigen::Success || !std::isfinite(r.relative_residual) || r.relative_residual > s.tolerance)
        throw SolverError(fmt::format(
            "pressure solve did not converge: relative residual {:.3g} after {} iterations (tolerance {:.3g}); "
            "reduce the gas time step, check the porosity field for NaN, or raise max_iterations",
            r.relative_residual, r.iterations, s.tolerance));
    return r;
}
}  // namespace

PressureSolveReport PressureSolver::solve(const FaceField& K, const CellField& rhs, const BoundaryConditions& bc,
                                          CellField& p) {
    const StaggeredGrid& g = grid_;
    const auto n = static_cast<Eigen::Index>(g.cell_count());
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(static_cast<std::size_t>(n) * 7);
    Eigen::VectorXd b(n), x(n);
    const bool has_dirichlet = bc.any_pressure_outlet();
    // Bandwidth of the matrix in the natural cell order: a link along an axis spans its stride, a
    // periodic wrap (n − 1) strides.
    std::size_t bandwidth = 0, stride = 1;
    for (int axis = 0; axis < 3; ++axis) {
        if (g.n(axis) > 1) {
            const bool wrap = bc.periodic(axis) && g.n(axis) > 2;
            bandwidth = std::max(bandwidth, stride * (wrap ? static_cast<std::size_t>(g.n(axis) - 1) : 1));
        }
        stride *= static_cast<std::size_t>(g.n(axis));
    }
    const bool direct =
        settings_.kind == LinearSolverKind::Direct && has_dirichlet && bandwidth <= kMaxDirectBandwidth;
    if (direct) matrix_.reset(static_cast<std::size_t>(n), bandwidth);
    for (int k = 0; k < g.n(2); ++k)
        for (int j = 0; j < g.n(1); ++j)
            for (int i = 0; i < g.n(0); ++i) {
                const auto c = static_cast<Eigen::Index>(g.cell(i, j, k));
                double diag = 0.0;
                double bc_rhs = rhs[c];
                const std::array<int, 3> idx{i, j, k};
                for (int axis : g.active_axes()) {
                    const double area = g.face_area(axis), h = g.h(axis);
                    for (int side = 0; side < 2; ++side) {
                        std::array<int, 3> f = idx;
                        f[axis] += side;  // face index: low face = cell index, high face = +1
                        const double Kf = K[axis][g.face(axis, f[0], f[1], f[2])];
                        const bool boundary = (side == 0 && idx[axis] == 0) || (side == 1 && idx[axis] == g.n(axis) - 1);
                        const bool wrap = boundary && bc.periodic(axis) && g.n(axis) > 1;
                        if (!boundary || wrap) {
                            std::array<int, 3> nb = idx;
                            nb[axis] = (nb[axis] + (side == 0 ? -1 : 1) + g.n(axis)) % g.n(axis);
                            const double coef = area * Kf / h;
                            diag += coef;
                            const auto m = static_cast<Eigen::Index>(g.cell(nb[0], nb[1], nb[2]));
                            if (!direct) triplets.emplace_back(c, m, -coef);
                            else if (m < c) matrix_.at(static_cast<std::size_t>(c), static_cast<std::size_t>(m)) -= coef;
                        } else if (bc.face(axis, side).kind == BoundaryKind::PressureOutlet) {
                            const double coef = area * Kf / (0.5 * h);
                            diag += coef;
                            bc_rhs += coef * bc.face(axis, side).pressure;
                        }
                    }
                }
                if (direct) matrix_.at(static_cast<std::size_t>(c), static_cast<std::size_t>(c)) = diag;
                else triplets.emplace_back(c, c, diag);
                b[c] = bc_rhs;
                x[c] = p[c];
            }
    if (direct) {
        const PressureSolveReport report =
            solve_direct({b.data(), static_cast<std::size_t>(n)}, {x.data(), static_cast<std::size_t>(n)});
        for (Eigen::Index c = 0; c < n; ++c) p[c] = x[c];
        return report;
    }
    if (!has_dirichlet) b.array() -= b.mean();
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(triplets.begin(), triplets.end());
    PressureSolveReport report;
    if (settings_.kind == LinearSolverKind::ConjugateGradient) {
        Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver;
        report = run_solver(solver, A, b, x, settings_);
    } else {
        Eigen::BiCGSTAB<Eigen::SparseMatrix<double>> solver;
        report = run_solver(solver, A, b, x, settings_);
    }
    if (!has_dirichlet) x.array() -= x.mean();
    for (Eigen::Index c = 0; c < n; ++c) p[c] = x[c];
    return report;
}

PressureSolveReport PressureSolver::solve_direct(std::span<const double> b, std::span<double> xs) {
    const std::size_t n = matrix_.size();
    factor_ = matrix_;
    if (!factor_.factor())
        throw SolverError("pressure solve: the matrix is not positive definite (a face coefficient is negative or "
                          "not finite); reduce the gas time step or check the porosity field for NaN");
    work_.resize(n);
    double b_norm = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
        xs[c] = b[c];
        b_norm += b[c] * b[c];
    }
    b_norm = std::sqrt(b_norm);
    factor_.solve(xs);
    // Relative residual of the answer, with one step of iterative refinement when round-off in a
    // badly conditioned system leaves it above the tolerance.
    PressureSolveReport r{1, 0.0};
    for (int pass = 0; pass < 2; ++pass) {
        matrix_.multiply(xs, work_);
        double rr = 0.0;
        for (std::size_t c = 0; c < n; ++c) {
            work_[c] = b[c] - work_[c];
            rr += work_[c] * work_[c];
        }
        r.relative_residual = b_norm > 0.0 ? std::sqrt(rr) / b_norm : std::sqrt(rr);
        if (r.relative_residual <= settings_.tolerance || pass == 1) break;
        factor_.solve(work_);
        for (std::size_t c = 0; c < n; ++c) xs[c] += work_[c];
        ++r.iterations;
    }
    if (!std::isfinite(r.relative_residual) || r.relative_residual > settings_.tolerance)
        throw SolverError(fmt::format("pressure solve (direct): relative residual {:.3g} above the tolerance {:.3g}; "
                                      "reduce the gas time step or check the porosity field for NaN",
                                      r.relative_residual, settings_.tolerance));
    return r;
}

}  // namespace mlf::grid
