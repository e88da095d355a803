#include "piv/correlation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <fftw3.h>

namespace mlf::piv {

namespace {
// Copies `in` (rows × rows) minus its mean into `out` (stride × stride, the rest zero) at
// (offset, offset); returns Σ (in − mean)².
double remove_mean(const std::vector<double>& in, int rows, double* out, int stride, int offset) {
    const std::size_t count = static_cast<std::size_t>(rows) * rows;
    double mean = 0.0;
    for (double v : in) mean += v;
    mean /= static_cast<double>(count);
    std::fill(out, out + static_cast<std::size_t>(stride) * stride, 0.0);
    double energy = 0.0;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < rows; ++i) {
            const double v = in[static_cast<std::size_t>(j) * rows + i] - mean;
            out[static_cast<std::size_t>(j + offset) * stride + i + offset] = v;
            energy += v * v;
        }
    return energy;
}
}  // namespace

double subpixel_offset(double minus, double centre, double plus) {
    if (minus > 0.0 && centre > 0.0 && plus > 0.0) {
        const double lm = std::log(minus), l0 = std::log(centre), lp = std::log(plus);
        const double den = 2.0 * (lm - 2.0 * l0 + lp);
        if (den < 0.0) return std::clamp((lm - lp) / den, -0.5, 0.5);
    }
    const double den = 2.0 * (minus - 2.0 * centre + plus);
    return den < 0.0 ? std::clamp((minus - plus) / den, -0.5, 0.5) : 0.0;
}

Correlator::Correlator(int n) : n_(n), big_(2 * n) {
    if (n < 4) throw std::invalid_argument("piv: an interrogation area needs at least 4 x 4 pixels");
    const std::size_t nn = static_cast<std::size_t>(big_) * big_, nc = static_cast<std::size_t>(big_) * (big_ / 2 + 1);
    corr_.resize(nn);
    real_ = fftw_alloc_real(nn);
    in_b_ = fftw_alloc_real(nn);
    spec_a_ = fftw_alloc_complex(nc);
    spec_b_ = fftw_alloc_complex(nc);
    forward_a_ = fftw_plan_dft_r2c_2d(big_, big_, real_, static_cast<fftw_complex*>(spec_a_), FFTW_ESTIMATE);
    forward_b_ = fftw_plan_dft_r2c_2d(big_, big_, in_b_, static_cast<fftw_complex*>(spec_b_), FFTW_ESTIMATE);
    backward_ = fftw_plan_dft_c2r_2d(big_, big_, static_cast<fftw_complex*>(spec_a_), real_, FFTW_ESTIMATE);
    // spectrum of the area's indicator (ones at (n/2 .. n/2 + n)²), for the local sums of b
    std::fill(real_, real_ + nn, 0.0);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) real_[static_cast<std::size_t>(j + n / 2) * big_ + i + n / 2] = 1.0;
    fftw_execute(static_cast<fftw_plan>(forward_a_));
    box_.assign(reinterpret_cast<std::complex<double>*>(spec_a_), reinterpret_cast<std::complex<double>*>(spec_a_) + nc);
    // phase tables of the fine grid: offsets (q − U)/U px
    const int m = 2 * kUpsample + 1, nh = big_ / 2 + 1;
    const double w = 2.0 * std::acos(-1.0) / big_;
    phase_x_.resize(static_cast<std::size_t>(m) * nh);
    phase_z_.resize(static_cast<std::size_t>(m) * big_);
    for (int q = 0; q < m; ++q) {
        const double o = static_cast<double>(q - kUpsample) / kUpsample;
        for (int k = 0; k < nh; ++k) phase_x_[static_cast<std::size_t>(q) * nh + k] = std::polar(1.0, w * k * o);
        for (int k = 0; k < big_; ++k) {
            const int f = k > big_ / 2 ? k - big_ : k;
            phase_z_[static_cast<std::size_t>(q) * big_ + k] = std::polar(1.0, w * f * o);
        }
    }
}

Correlator::~Correlator() {
    fftw_destroy_plan(static_cast<fftw_plan>(forward_a_));
    fftw_destroy_plan(static_cast<fftw_plan>(forward_b_));
    fftw_destroy_plan(static_cast<fftw_plan>(backward_));
    fftw_free(real_);
    fftw_free(in_b_);
    fftw_free(spec_a_);
    fftw_free(spec_b_);
}

void Correlator::fine_grid(const std::vector<std::complex<double>>& spec, int bi, int bj, std::vector<double>& out) {
    // R(s) = N⁻² Re Σ_k w_k C(k) e^{2πi k·s/N} at s = (bi, bj) + (q − U, r − U)/U
    const int N = big_, m = 2 * kUpsample + 1;
    const std::size_t nh = N / 2 + 1;
    const double w = 2.0 * std::acos(-1.0) / N, scale = 1.0 / (static_cast<double>(N) * N);
    shift_x_.resize(nh), shift_z_.resize(N);
    for (std::size_t k = 0; k < nh; ++k) shift_x_[k] = std::polar(1.0, w * static_cast<double>(k) * bi);
    for (int k = 0; k < N; ++k) shift_z_[k] = std::polar(1.0, w * (k > N / 2 ? k - N : k) * bj);
    t_.assign(static_cast<std::size_t>(N) * m, 0.0);
    for (int kz = 0; kz < N; ++kz)
        for (int q = 0; q < m; ++q) {
            std::complex<double> acc = 0.0;
            const std::complex<double>* ph = &phase_x_[static_cast<std::size_t>(q) * nh];
            const std::complex<double>* c = &spec[static_cast<std::size_t>(kz) * nh];
            for (std::size_t kx = 0; kx < nh; ++kx) {
                const double wk = (kx == 0 || 2 * kx == static_cast<std::size_t>(N)) ? 1.0 : 2.0;
                acc += wk * c[kx] * shift_x_[kx] * ph[kx];
            }
            t_[static_cast<std::size_t>(kz) * m + q] = acc * shift_z_[kz];
        }
    out.assign(static_cast<std::size_t>(m) * m, 0.0);
    for (int r = 0; r < m; ++r) {
        const std::complex<double>* ph = &phase_z_[static_cast<std::size_t>(r) * N];
        for (int q = 0; q < m; ++q) {
            std::complex<double> acc = 0.0;
            for (int kz = 0; kz < N; ++kz) acc += t_[static_cast<std::size_t>(kz) * m + q] * ph[kz];
            out[static_cast<std::size_t>(r) * m + q] = acc.real() * scale;
        }
    }
}

Peak Correlator::correlate(const std::vector<double>& a, const std::vector<double>& b) {
    const int N = big_;
    const std::size_t nn = static_cast<std::size_t>(N) * N, nh = N / 2 + 1, nc = static_cast<std::size_t>(N) * nh;
    if (a.size() != static_cast<std::size_t>(n_) * n_ || b.size() != nn)
        throw std::invalid_argument("piv: interrogation area or search window of the wrong size");
    Peak p;
    const double ea = remove_mean(a, n_, real_, N, n_ / 2);
    remove_mean(b, N, in_b_, N, 0);
    fftw_execute(static_cast<fftw_plan>(forward_a_));
    auto* A = static_cast<fftw_complex*>(spec_a_);
    auto* B = static_cast<fftw_complex*>(spec_b_);
    auto spectrum = [&](const fftw_complex* X, std::vector<std::complex<double>>& out) {  // conj(X)·B
        out.resize(nc);
        for (std::size_t k = 0; k < nc; ++k)
            out[k] = std::complex<double>(X[k][0] * B[k][0] + X[k][1] * B[k][1], X[k][0] * B[k][1] - X[k][1] * B[k][0]);
    };
    auto inverse = [&](const std::vector<std::complex<double>>& spec, std::vector<double>& out) {
        for (std::size_t k = 0; k < nc; ++k) A[k][0] = spec[k].real(), A[k][1] = spec[k].imag();
        fftw_execute(static_cast<fftw_plan>(backward_));  // unnormalised (× N²); destroys A
        out.resize(nn);
        for (std::size_t k = 0; k < nn; ++k) out[k] = real_[k] / static_cast<double>(nn);
    };
    spec_a_copy_.assign(reinterpret_cast<std::complex<double>*>(A), reinterpret_cast<std::complex<double>*>(A) + nc);
    // b and b² against a (the numerator) and against the area's indicator (local sums S1, S2)
    fftw_execute(static_cast<fftw_plan>(forward_b_));
    spectrum(reinterpret_cast<const fftw_complex*>(spec_a_copy_.data()), cross_);
    spectrum(reinterpret_cast<const fftw_complex*>(box_.data()), cross_s1_);
    for (std::size_t k = 0; k < nn; ++k) in_b_[k] *= in_b_[k];
    fftw_execute(static_cast<fftw_plan>(forward_b_));
    spectrum(reinterpret_cast<const fftw_complex*>(box_.data()), cross_s2_);
    if (!(ea > 1e-12 * n_ * n_)) return p;
    inverse(cross_, corr_);
    inverse(cross_s1_, s1_);
    inverse(cross_s2_, s2_);
    const double area = static_cast<double>(n_) * n_;
    auto normalised = [&](double r, double s1, double s2) {
        const double var = s2 - s1 * s1 / area;  // Σ (b − local mean)² under the area
        return var > 1e-12 * area ? r / std::sqrt(ea * var) : 0.0;
    };
    // search the displacements |s| ≤ n/2 (the area stays inside the search window)
    int bi = 0, bj = 0;
    double c0 = -1e300;
    const int reach = n_ / 2;
    for (int sj = -reach; sj <= reach; ++sj)
        for (int si = -reach; si <= reach; ++si) {
            const std::size_t k = static_cast<std::size_t>((sj + N) % N) * N + (si + N) % N;
            const double v = normalised(corr_[k], s1_[k], s2_[k]);
            if (v > c0) c0 = v, bi = si, bj = sj;
        }
    if (!(c0 > 0.0)) return p;
    // the normalised correlation on the fine grid around (bi, bj)
    const int m = 2 * kUpsample + 1;
    fine_grid(cross_, bi, bj, fine_);
    fine_grid(cross_s1_, bi, bj, fine_s1_);
    fine_grid(cross_s2_, bi, bj, fine_s2_);
    std::size_t fbest = 0;
    for (std::size_t f = 0; f < fine_.size(); ++f) {
        fine_[f] = normalised(fine_[f], fine_s1_[f], fine_s2_[f]);
        if (fine_[f] > fine_[fbest]) fbest = f;
    }
    const int fr = static_cast<int>(fbest / m), fq = static_cast<int>(fbest % m);
    auto fat = [&](int q, int r) {
        return fine_[static_cast<std::size_t>(std::clamp(r, 0, m - 1)) * m + std::clamp(q, 0, m - 1)];
    };
    const double ox = (fq - kUpsample + subpixel_offset(fat(fq - 1, fr), fat(fq, fr), fat(fq + 1, fr))) / kUpsample;
    const double oz = (fr - kUpsample + subpixel_offset(fat(fq, fr - 1), fat(fq, fr), fat(fq, fr + 1))) / kUpsample;
    p.dx = bi + ox, p.dz = bj + oz;
    p.height = std::max(c0, fine_[fbest]);
    p.valid = true;
    return p;
}

}  // namespace mlf::piv
