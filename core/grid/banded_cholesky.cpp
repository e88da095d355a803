#include "core/grid/banded_cholesky.hpp"

#include <algorithm>
#include <cmath>

namespace mlf::grid {

namespace {
// Σ a[k] c[k] in eight independent partial sums, which the compiler keeps in vector registers
// (a single running sum is a serial chain of dependent additions).
double dot(const double* a, const double* c, std::size_t len) {
    double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::size_t k = 0;
    for (; k + 8 <= len; k += 8)
        for (std::size_t l = 0; l < 8; ++l) acc[l] += a[k + l] * c[k + l];
    double s = ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7]));
    for (; k < len; ++k) s += a[k] * c[k];
    return s;
}
}  // namespace

void BandedCholesky::reset(std::size_t n, std::size_t bandwidth) {
    n_ = n;
    b_ = std::min(bandwidth, n > 0 ? n - 1 : 0);
    band_.assign(n_ * (b_ + 1), 0.0);
}

void BandedCholesky::add_link(std::size_t a, std::size_t b, double c) {
    at(a, a) += c;
    at(b, b) += c;
    at(std::max(a, b), std::min(a, b)) -= c;
}

void BandedCholesky::multiply(std::span<const double> x, std::span<double> y) const {
    const std::size_t w = b_ + 1;
    std::fill(y.begin(), y.end(), 0.0);
    for (std::size_t j = 0; j < n_; ++j) {
        const double* col = &band_[j * w];
        const std::size_t m = std::min(b_, n_ - 1 - j);
        double s = col[0] * x[j];
        for (std::size_t t = 1; t <= m; ++t) {
            y[j + t] += col[t] * x[j];
            s += col[t] * x[j + t];
        }
        y[j] += s;
    }
}

// Right-looking band Cholesky: column j is scaled by its pivot, then the trailing b × b block
// takes the rank-one update A(k, i) −= L(k, j) L(i, j) along columns i (contiguous: it vectorises).
bool BandedCholesky::factor() {
    const std::size_t w = b_ + 1;
    inverse_pivot_.resize(n_);
    for (std::size_t j = 0; j < n_; ++j) {
        double* __restrict col = &band_[j * w];
        const double d = col[0];
        if (!(d > 0.0) || !std::isfinite(d)) return false;
        col[0] = std::sqrt(d);
        const double inv = 1.0 / col[0];
        inverse_pivot_[j] = inv;
        const std::size_t m = std::min(b_, n_ - 1 - j);
        for (std::size_t t = 1; t <= m; ++t) col[t] *= inv;
        for (std::size_t t = 1; t <= m; ++t) {
            const double lij = col[t];
            double* __restrict ci = &band_[(j + t) * w] - t;  // ci[u] = A(j + u, j + t)
            for (std::size_t u = t; u <= m; ++u) ci[u] -= col[u] * lij;
        }
    }
    return true;
}

void BandedCholesky::solve(std::span<double> x) const {
    const std::size_t w = b_ + 1;
    for (std::size_t j = 0; j < n_; ++j) {  // L y = r, column by column
        const double* col = &band_[j * w];
        const std::size_t m = std::min(b_, n_ - 1 - j);
        const double yj = x[j] * inverse_pivot_[j];
        x[j] = yj;
        for (std::size_t t = 1; t <= m; ++t) x[j + t] -= col[t] * yj;
    }
    for (std::size_t j = n_; j-- > 0;) {  // Lᵀ x = y
        const double* col = &band_[j * w];
        const std::size_t m = std::min(b_, n_ - 1 - j);
        x[j] = (x[j] - dot(col + 1, &x[j + 1], m)) * inverse_pivot_[j];
    }
}

}  // namespace mlf::grid
