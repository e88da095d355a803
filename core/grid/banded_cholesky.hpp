#pragma once
// Direct solve of a symmetric positive definite band matrix, A = L Lᵀ (Cholesky), L lower
// triangular with the lower bandwidth b of A (no fill outside the band). The cell-centred systems
// of a staggered grid are such matrices in the grid's natural order (x fastest): a 5-point stencil
// on nx × nz cells has b = nx, and the factorisation costs about n b²/2 multiply-adds, the solve
// 2 n b: on the 30 × 200 grids of the pseudo-2D two-fluid scenes that is a few hundred
// microseconds, less than the iterations a diagonally preconditioned conjugate gradient needs for
// a relative residual of 1e-10 on these stiff, strongly varying coefficients. A matrix that is not
// positive definite (a pivot ≤ 0) is reported by factor() returning false.
// Stored by columns of the lower band, factored right-looking (each column updates the trailing
// block along contiguous columns).
// Reference: Golub & Van Loan, Matrix Computations, 4th ed. (2013), §4.3.5 (band Cholesky).
#include <cstddef>
#include <span>
#include <vector>

namespace mlf::grid {

class BandedCholesky {
public:
    // A zero n × n matrix of lower bandwidth b (entries (i, j) with 0 <= i - j <= b).
    void reset(std::size_t n, std::size_t bandwidth);
    std::size_t size() const { return n_; }
    std::size_t bandwidth() const { return b_; }
    // Entry (i, j) of the lower triangle, i >= j, i - j <= bandwidth (before factor()).
    double& at(std::size_t i, std::size_t j) { return band_[j * (b_ + 1) + (i - j)]; }
    // Adds c to A(a, a), A(b, b) and −c to A(a, b), A(b, a): a link of weight c between two unknowns.
    void add_link(std::size_t a, std::size_t b, double c);
    // y = A x with the matrix as assembled (call before factor()).
    void multiply(std::span<const double> x, std::span<double> y) const;
    // Factors in place; false when a pivot is not positive (A not positive definite).
    bool factor();
    // Solves A x = r in place (x holds r on entry), after a successful factor().
    void solve(std::span<double> x) const;

private:
    std::size_t n_ = 0, b_ = 0;
    std::vector<double> band_;  // column j: entries i = j … j + b (right-looking updates run along columns)
    std::vector<double> inverse_pivot_;  // 1 / L(i, i)
};

}  // namespace mlf::grid
