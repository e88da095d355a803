#include "dpm/periodic_dem.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::dpm {

PeriodicDem::PeriodicDem(Species species, ContactCoefficients contact, ContactEnd end, PeriodicDemSettings settings)
    : species_(std::move(species)), contact_(contact), end_(end), settings_(settings) {
    if (!(species_.diameter > 0.0) || !(species_.density > 0.0))
        throw InputError("periodic dem: the species needs a positive diameter and density");
    if (!(settings_.dt > 0.0)) throw InputError("periodic dem: the time step must be positive");
    if (settings_.dt > contact_.t_c / 10.0 * (1.0 + 1e-12))
        throw InputError(fmt::format("periodic dem: time step {:.4g} s exceeds t_c/10 = {:.4g} s (MFiX's limit); "
                                     "lower dt_fraction",
                                     settings_.dt, contact_.t_c / 10.0));
    skin_ = settings_.skin_fraction * species_.diameter;
    cell_ = species_.diameter + skin_;
    for (int a = 0; a < 3; ++a) {
        nc_[a] = static_cast<int>(std::floor(settings_.box[a] / cell_));
        if (nc_[a] < 3)
            throw InputError(fmt::format("periodic dem: box edge {} = {:.4g} m is shorter than 3 (d + skin) = {:.4g} m; "
                                         "use more particles or a larger box",
                                         "xyz"[a], settings_.box[a], 3.0 * cell_));
    }
}

std::size_t PeriodicDem::add(double x, double y, double z, double vx, double vy, double vz) {
    return p_.add(species_, 0, x, y, z, vx, vy, vz);
}

void PeriodicDem::set_time(double t) {
    time_ = t;
    offset_ = settings_.shear_rate * settings_.box[2] * t;
    offset_ -= settings_.box[0] * std::floor(offset_ / settings_.box[0]);
}

void PeriodicDem::initialise() {
    rebuild();
    pred_ = {p_.vx, p_.vy, p_.vz};
    compute_forces();
}

// Brings every particle back into the box; crossing z applies the Lees–Edwards shift in x and
// the jump ∓γ̇Lz in vx (the image velocity), which keeps the peculiar velocity unchanged.
void PeriodicDem::wrap() {
    const double Lx = settings_.box[0], Ly = settings_.box[1], Lz = settings_.box[2];
    const double jump = settings_.shear_rate * Lz;
    for (std::size_t i = 0; i < p_.size(); ++i) {
        while (p_.z[i] >= Lz) p_.z[i] -= Lz, p_.x[i] -= offset_, p_.vx[i] -= jump;
        while (p_.z[i] < 0.0) p_.z[i] += Lz, p_.x[i] += offset_, p_.vx[i] += jump;
        p_.x[i] -= Lx * std::floor(p_.x[i] / Lx);
        p_.y[i] -= Ly * std::floor(p_.y[i] / Ly);
        if (p_.x[i] >= Lx) p_.x[i] -= Lx;  // floor round-off at x = −0
        if (p_.y[i] >= Ly) p_.y[i] -= Ly;
    }
}

bool PeriodicDem::needs_rebuild() const {
    double m2 = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) {
        const double dx = p_.x[i] - x0_[i], dy = p_.y[i] - y0_[i], dz = p_.z[i] - z0_[i];
        m2 = std::max(m2, dx * dx + dy * dy + dz * dz);
    }
    return 2.0 * std::sqrt(m2) + std::fabs(offset_ - offset_at_build_) > skin_;
}

void PeriodicDem::rebuild() {
    const double L[3] = {settings_.box[0], settings_.box[1], settings_.box[2]};
    offset_ -= L[0] * std::floor(offset_ / L[0]);
    wrap();
    const std::size_t n = p_.size();
    const std::size_t ncell = static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2];
    auto cell_of = [&](double v, int a) { return std::min(nc_[a] - 1, static_cast<int>(v / L[a] * nc_[a])); };
    std::vector<std::uint32_t> cell(n);
    cell_start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        cell[i] = static_cast<std::uint32_t>(cell_of(p_.x[i], 0) +
                                             nc_[0] * (cell_of(p_.y[i], 1) + nc_[1] * cell_of(p_.z[i], 2)));
        ++cell_start_[cell[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(n);
    {
        std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) cell_items_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
    off_.assign(n + 1, 0);
    nb_.clear();
    shift_.clear();
    const double cut = 2.0 * species_.radius() + skin_;
    for (std::size_t a = 0; a < n; ++a) {
        const int cy = cell_of(p_.y[a], 1), cz = cell_of(p_.z[a], 2);
        for (int dz = -1; dz <= 1; ++dz) {
            int Z = cz + dz, sz = 0;
            if (Z < 0) Z += nc_[2], sz = -1;
            if (Z >= nc_[2]) Z -= nc_[2], sz = 1;
            // Images of the layer sz sit at x_b + sz Δ: search around x_a − sz Δ.
            double xs = p_.x[a] - sz * offset_;
            xs -= L[0] * std::floor(xs / L[0]);
            const int cx = cell_of(xs, 0);
            for (int dy = -1; dy <= 1; ++dy) {
                const int Y = (cy + dy + nc_[1]) % nc_[1];
                for (int dx = -1; dx <= 1; ++dx) {
                    const int X = (cx + dx + nc_[0]) % nc_[0];
                    const std::size_t c = X + nc_[0] * (Y + static_cast<std::size_t>(nc_[1]) * Z);
                    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
                        const std::uint32_t b = cell_items_[k];
                        if (b <= a) continue;
                        double rx = p_.x[b] + sz * offset_ - p_.x[a];
                        double ry = p_.y[b] - p_.y[a];
                        const double rz = p_.z[b] + sz * L[2] - p_.z[a];
                        const double nx = -std::round(rx / L[0]), ny = -std::round(ry / L[1]);
                        rx += nx * L[0], ry += ny * L[1];
                        if (rx * rx + ry * ry + rz * rz >= cut * cut) continue;
                        nb_.push_back(b);
                        shift_.push_back({static_cast<std::int8_t>(nx), static_cast<std::int8_t>(ny),
                                          static_cast<std::int8_t>(sz)});
                    }
                }
            }
        }
        off_[a + 1] = static_cast<std::uint32_t>(nb_.size());
    }
    x0_ = p_.x, y0_ = p_.y, z0_ = p_.z;
    offset_at_build_ = offset_;
    ++counters_.rebuilds;
}

void PeriodicDem::compute_forces() {
    if (end_ == ContactEnd::Force)
        forces<true>();
    else
        forces<false>();
    if (counters_.max_overlap_fraction > settings_.max_overlap_fraction)
        throw SolverError(fmt::format(
            "periodic dem: overlap reached {:.2f}% of the contact distance at t = {:.6g} s (limit {:.2f}%): the "
            "contacts are too soft for the granular temperature; raise k_n or lower the temperature",
            100.0 * counters_.max_overlap_fraction, time_, 100.0 * settings_.max_overlap_fraction));
}

template <bool Clip>
void PeriodicDem::forces() {
    Particles& p = p_;
    const std::size_t n = p.size();
    const double L[3] = {settings_.box[0], settings_.box[1], settings_.box[2]};
    const double jump = settings_.shear_rate * L[2];
    const double dt = settings_.dt;
    const double k = contact_.k_n, eta = contact_.eta_n;
    const double* pvx = pred_[0].data();
    const double* pvy = pred_[1].data();
    const double* pvz = pred_[2].data();
    std::fill(p.fx.begin(), p.fx.end(), 0.0);
    std::fill(p.fy.begin(), p.fy.end(), 0.0);
    std::fill(p.fz.begin(), p.fz.end(), 0.0);
    double W[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double diss = 0.0, elastic = 0.0, mo = counters_.max_overlap_fraction;
    long begun = 0;
    for (std::size_t a = 0; a < n; ++a) {
        const double xa = p.x[a], ya = p.y[a], za = p.z[a], ra = p.radius[a];
        double fxa = 0, fya = 0, fza = 0;
        for (std::uint32_t e = off_[a]; e < off_[a + 1]; ++e) {
            const std::uint32_t b = nb_[e];
            const Shift s = shift_[e];
            const double rx = p.x[b] + s.x * L[0] + s.z * offset_ - xa;
            const double ry = p.y[b] + s.y * L[1] - ya;
            const double rz = p.z[b] + s.z * L[2] - za;
            const double sum = ra + p.radius[b];
            const double r2 = rx * rx + ry * ry + rz * rz;
            if (r2 >= sum * sum) continue;
            const double dvx = s.z * jump;  // the image of b moves with +s.z γ̇ Lz in x
            // Separation one step earlier, from the half-step velocities that made this drift.
            const double qx = rx - dt * (p.vx[b] + dvx - p.vx[a]), qy = ry - dt * (p.vy[b] - p.vy[a]),
                         qz = rz - dt * (p.vz[b] - p.vz[a]);
            if (qx * qx + qy * qy + qz * qz >= sum * sum) ++begun;
            const double dist = std::sqrt(r2), inv = 1.0 / dist;
            const double nx = rx * inv, ny = ry * inv, nz = rz * inv;
            const double delta = sum - dist;
            mo = std::max(mo, delta / sum);
            const double vn = (pvx[a] - pvx[b] - dvx) * nx + (pvy[a] - pvy[b]) * ny + (pvz[a] - pvz[b]) * nz;
            double fn = k * delta + eta * vn;  // repulsive magnitude; vn > 0 approaching
            if constexpr (Clip) fn = fn > 0.0 ? fn : 0.0;
            diss += (fn - k * delta) * vn * dt;
            elastic += 0.5 * k * delta * delta;
            const double Fx = fn * nx, Fy = fn * ny, Fz = fn * nz;  // on b from a
            fxa -= Fx, fya -= Fy, fza -= Fz;
            p.fx[b] += Fx, p.fy[b] += Fy, p.fz[b] += Fz;
            W[0] += rx * Fx, W[1] += rx * Fy, W[2] += rx * Fz;
            W[3] += ry * Fx, W[4] += ry * Fy, W[5] += ry * Fz;
            W[6] += rz * Fx, W[7] += rz * Fy, W[8] += rz * Fz;
        }
        p.fx[a] += fxa, p.fy[a] += fya, p.fz[a] += fza;
    }
    std::copy(W, W + 9, virial_.begin());
    counters_.dissipated += diss;
    counters_.collisions += begun;
    counters_.max_overlap_fraction = mo;
    elastic_ = elastic;
}

void PeriodicDem::step() {
    Particles& p = p_;
    const std::size_t n = p.size();
    const double dt = settings_.dt, h = 0.5 * dt;
    for (auto& v : pred_) v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double im = h * p.inv_mass[i];
        p.vx[i] += im * p.fx[i], p.vy[i] += im * p.fy[i], p.vz[i] += im * p.fz[i];
        p.x[i] += dt * p.vx[i], p.y[i] += dt * p.vy[i], p.z[i] += dt * p.vz[i];
        // Dashpot velocity at t+Δt predicted with F(t).
        pred_[0][i] = p.vx[i] + im * p.fx[i];
        pred_[1][i] = p.vy[i] + im * p.fy[i];
        pred_[2][i] = p.vz[i] + im * p.fz[i];
    }
    time_ += dt;
    offset_ += settings_.shear_rate * settings_.box[2] * dt;
    if (needs_rebuild()) {
        // wrap() changes vx of particles crossing z: keep the predictions consistent.
        std::vector<double> vx_before = p.vx;
        rebuild();
        for (std::size_t i = 0; i < n; ++i) pred_[0][i] += p.vx[i] - vx_before[i];
    }
    compute_forces();
    for (std::size_t i = 0; i < n; ++i) {
        const double im = h * p.inv_mass[i];
        p.vx[i] += im * p.fx[i], p.vy[i] += im * p.fy[i], p.vz[i] += im * p.fz[i];
    }
    ++counters_.steps;
}

void PeriodicDem::run(long steps) {
    for (long s = 0; s < steps; ++s) step();
}

}  // namespace mlf::dpm
