#include "dpm/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"

namespace mlf::dpm {

namespace {
long cell_of(const grid::StaggeredGrid& g, double x, double y, double z) {
    const double pos[3] = {x, y, z};
    int c[3];
    for (int a = 0; a < 3; ++a)
        c[a] = std::clamp(static_cast<int>(std::floor((pos[a] - g.origin(a)) / g.h(a))), 0, g.n(a) - 1);
    return static_cast<long>(g.cell(c[0], c[1], c[2]));
}
}  // namespace

GranularTemperature::GranularTemperature(const grid::StaggeredGrid& grid) : grid_(grid) {
    const std::size_t n = grid.cell_count();
    mass_.assign(n, 0.0), mv2_.assign(n, 0.0);
    for (auto& m : mom_) m.assign(n, 0.0);
    theta_e_sum_.assign(n, 0.0), theta_e_count_.assign(n, 0.0), bias_e_sum_.assign(n, 0.0);
}

double GranularTemperature::bias(const std::vector<double> (&mean)[3], std::size_t c) const {
    const auto& g = grid_;
    const int i = static_cast<int>(c % g.n(0)), j = static_cast<int>((c / g.n(0)) % g.n(1)),
              k = static_cast<int>(c / (static_cast<std::size_t>(g.n(0)) * g.n(1)));
    const int idx[3] = {i, j, k};
    double b = 0.0;
    for (int db = 0; db < 3; ++db) {
        if (g.n(db) < 2) continue;
        int lo[3] = {i, j, k}, hi[3] = {i, j, k};
        lo[db] = std::max(idx[db] - 1, 0);
        hi[db] = std::min(idx[db] + 1, g.n(db) - 1);
        const double span = (hi[db] - lo[db]);
        if (span <= 0) continue;
        const std::size_t cl = g.cell(lo[0], lo[1], lo[2]), ch = g.cell(hi[0], hi[1], hi[2]);
        for (int a = 0; a < 3; ++a) {
            const double grad_times_h = (mean[a][ch] - mean[a][cl]) / span;  // ∂ū_a/∂x_b · Δ_b
            b += grad_times_h * grad_times_h / 12.0;
        }
    }
    return b / 3.0;
}

void GranularTemperature::sample(const Particles& p) {
    const std::size_t n = grid_.cell_count();
    std::vector<double> m(n, 0.0), mom[3], mv2(n, 0.0);
    for (auto& v : mom) v.assign(n, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const long c = cell_of(grid_, p.x[i], p.y[i], p.z[i]);
        const double mi = 1.0 / p.inv_mass[i];
        m[c] += mi;
        mom[0][c] += mi * p.vx[i], mom[1][c] += mi * p.vy[i], mom[2][c] += mi * p.vz[i];
        mv2[c] += mi * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    }
    std::vector<double> mean[3];
    for (int a = 0; a < 3; ++a) {
        mean[a].assign(n, 0.0);
        for (std::size_t c = 0; c < n; ++c) mean[a][c] = m[c] > 0 ? mom[a][c] / m[c] : 0.0;
    }
    for (std::size_t c = 0; c < n; ++c) {
        mass_[c] += m[c], mv2_[c] += mv2[c];
        for (int a = 0; a < 3; ++a) mom_[a][c] += mom[a][c];
        if (m[c] <= 0) continue;
        const double u2 = mean[0][c] * mean[0][c] + mean[1][c] * mean[1][c] + mean[2][c] * mean[2][c];
        theta_e_sum_[c] += std::max(0.0, (mv2[c] / m[c] - u2) / 3.0);
        bias_e_sum_[c] += bias(mean, c);
        theta_e_count_[c] += 1.0;
    }
    ++samples_;
}

std::vector<double> GranularTemperature::mean_velocity(int a) const {
    std::vector<double> u(mass_.size(), 0.0);
    for (std::size_t c = 0; c < u.size(); ++c) u[c] = mass_[c] > 0 ? mom_[a][c] / mass_[c] : 0.0;
    return u;
}

std::vector<double> GranularTemperature::mean_flux(int a) const {
    std::vector<double> f(mass_.size(), 0.0);
    if (samples_ == 0) return f;
    const double inv = 1.0 / (static_cast<double>(samples_) * grid_.cell_volume());
    for (std::size_t c = 0; c < f.size(); ++c) f[c] = mom_[a][c] * inv;
    return f;
}

std::vector<double> GranularTemperature::ensemble(bool corrected) const {
    std::vector<double> t(mass_.size(), 0.0);
    for (std::size_t c = 0; c < t.size(); ++c) {
        if (theta_e_count_[c] <= 0) continue;
        t[c] = theta_e_sum_[c] / theta_e_count_[c];
        if (corrected) t[c] = std::max(0.0, t[c] - bias_e_sum_[c] / theta_e_count_[c]);
    }
    return t;
}

std::vector<double> GranularTemperature::single_particle(bool corrected) const {
    std::vector<double> mean[3] = {mean_velocity(0), mean_velocity(1), mean_velocity(2)};
    std::vector<double> t(mass_.size(), 0.0);
    for (std::size_t c = 0; c < t.size(); ++c) {
        if (mass_[c] <= 0) continue;
        const double u2 = mean[0][c] * mean[0][c] + mean[1][c] * mean[1][c] + mean[2][c] * mean[2][c];
        t[c] = std::max(0.0, (mv2_[c] / mass_[c] - u2) / 3.0);
        if (corrected) t[c] = std::max(0.0, t[c] - bias(mean, c));
    }
    return t;
}

}  // namespace mlf::dpm
