#include "dpm/dem_system.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include "core/errors.hpp"

namespace mlf::dpm {

DemSystem::DemSystem(std::vector<Species> species, ContactTable contacts, DemSettings settings)
    : species_(std::move(species)), contacts_(std::move(contacts)), settings_(settings) {
    for (int a = 0; a < 3; ++a)
        if (!(settings_.box_hi[a] > settings_.box_lo[a])) throw InputError("dpm: the box must have positive extent");
    const double t_c = contacts_.min_collision_time();
    const double limit = t_c / settings_.min_steps_per_collision;
    dt_ = settings_.dt > 0.0 ? settings_.dt : settings_.dt_fraction * t_c;
    if (!(dt_ > 0.0) || dt_ > limit * (1.0 + 1e-12))
        throw InputError(fmt::format(
            "dpm: time step {:.4g} s is too large for the collision time t_c = {:.4g} s: it must be at most "
            "t_c/{:g} = {:.4g} s (dt_fraction <= {:g}); lower dt or the stiffness' time scale",
            dt_, t_c, settings_.min_steps_per_collision, limit, 1.0 / settings_.min_steps_per_collision));
    if (!(settings_.max_overlap_fraction > 0.0)) throw InputError("dpm: max_overlap_fraction must be positive");
    threads_ = settings_.threads > 0 ? settings_.threads : omp_get_max_threads();
    spdlog::debug("dpm: t_c,min = {:.4g} s, dt = {:.4g} s (t_c/{:.1f}), {} threads", t_c, dt_, t_c / dt_, threads_);
}

void DemSystem::initialise() {
    double d_max = 0.0;
    for (const auto& s : species_) d_max = std::max(d_max, s.diameter);
    list_.configure(settings_.skin_fraction * d_max, d_max, settings_.box_lo.data(), settings_.box_hi.data(),
                    p_.size());
    wall_history_.resize(18 * p_.size(), 0.0);
    list_.rebuild(p_, wall_history_);
    ++counters_.rebuilds;
    predict_velocities(0.0);
    compute_forces();
}

void DemSystem::predict_velocities(double half_dt) {
    const std::size_t n = p_.size();
    for (auto& v : pred_) v.resize(n);
    Particles& p = p_;
    double* q[6] = {pred_[0].data(), pred_[1].data(), pred_[2].data(), pred_[3].data(), pred_[4].data(), pred_[5].data()};
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (std::size_t i = 0; i < n; ++i) {
        const double im = half_dt * p.inv_mass[i], ii = half_dt * p.inv_inertia[i];
        q[0][i] = p.vx[i] + im * p.fx[i];
        q[1][i] = p.vy[i] + im * p.fy[i];
        q[2][i] = p.vz[i] + im * p.fz[i];
        q[3][i] = p.wx[i] + ii * p.tx[i];
        q[4][i] = p.wy[i] + ii * p.ty[i];
        q[5][i] = p.wz[i] + ii * p.tz[i];
    }
}

void DemSystem::kick(double half_dt) {
    const std::size_t n = p_.size();
    Particles& p = p_;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (std::size_t i = 0; i < n; ++i) {
        const double im = half_dt * p.inv_mass[i], ii = half_dt * p.inv_inertia[i];
        p.vx[i] += im * p.fx[i];
        p.vy[i] += im * p.fy[i];
        p.vz[i] += im * p.fz[i];
        p.wx[i] += ii * p.tx[i];
        p.wy[i] += ii * p.ty[i];
        p.wz[i] += ii * p.tz[i];
    }
}

void DemSystem::step() {
    const std::size_t n = p_.size();
    kick(0.5 * dt_);
    Particles& p = p_;
    const double dt = dt_;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (std::size_t i = 0; i < n; ++i) {
        p.x[i] += dt * p.vx[i];
        p.y[i] += dt * p.vy[i];
        p.z[i] += dt * p.vz[i];
    }
    time_ += dt_;
    if (list_.needs_rebuild(p_, threads_)) {
        list_.rebuild(p_, wall_history_);
        ++counters_.rebuilds;
    }
    predict_velocities(0.5 * dt_);
    compute_forces();
    kick(0.5 * dt_);
    ++counters_.steps;
}

void DemSystem::run(long steps) {
    for (long s = 0; s < steps; ++s) step();
}

void DemSystem::compute_forces() {
    const std::size_t n = p_.size();
    Particles& p = p_;
    double max_overlap = 0.0;
    const bool clip = contacts_.contact_end() == ContactEnd::Force;
    if (threads_ <= 1) {
        p.clear_forces();
        if (clip)
            pair_forces<true>(p.fx.data(), p.fy.data(), p.fz.data(), p.tx.data(), p.ty.data(), p.tz.data(),
                              max_overlap, 0, n);
        else
            pair_forces<false>(p.fx.data(), p.fy.data(), p.fz.data(), p.tx.data(), p.ty.data(), p.tz.data(),
                               max_overlap, 0, n);
    } else {
        buffers_.resize(static_cast<std::size_t>(threads_) * 6 * n);
#pragma omp parallel num_threads(threads_) reduction(max : max_overlap)
        {
            const int t = omp_get_thread_num(), nt = omp_get_num_threads();
            double* b = buffers_.data() + static_cast<std::size_t>(t) * 6 * n;
            std::fill(b, b + 6 * n, 0.0);
            const std::size_t chunk = (n + nt - 1) / nt;
            const std::size_t begin = std::min(n, chunk * t), end = std::min(n, begin + chunk);
            if (clip)
                pair_forces<true>(b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n, max_overlap, begin, end);
            else
                pair_forces<false>(b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n, max_overlap, begin, end);
#pragma omp barrier
#pragma omp for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                double s[6] = {0, 0, 0, 0, 0, 0};
                for (int u = 0; u < nt; ++u) {
                    const double* bu = buffers_.data() + static_cast<std::size_t>(u) * 6 * n;
                    for (int c = 0; c < 6; ++c) s[c] += bu[c * n + i];
                }
                p.fx[i] = s[0], p.fy[i] = s[1], p.fz[i] = s[2];
                p.tx[i] = s[3], p.ty[i] = s[4], p.tz[i] = s[5];
            }
        }
    }
    if (clip)
        wall_forces<true>(max_overlap);
    else
        wall_forces<false>(max_overlap);
    const double gx = settings_.gravity[0], gy = settings_.gravity[1], gz = settings_.gravity[2];
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (std::size_t i = 0; i < n; ++i) {
        const double m = 1.0 / p.inv_mass[i];
        p.fx[i] += p.ex[i] + m * gx;
        p.fy[i] += p.ey[i] + m * gy;
        p.fz[i] += p.ez[i] + m * gz;
    }
    counters_.max_overlap_fraction = std::max(counters_.max_overlap_fraction, max_overlap);
    if (max_overlap > settings_.max_overlap_fraction)
        throw SolverError(fmt::format(
            "dpm: overlap reached {:.2f}% of the diameter at t = {:.6g} s (limit {:.2f}%): the contacts are too soft "
            "for the impact speeds or the step too long; raise k_n, lower dt_fraction, or raise max_overlap_fraction",
            100.0 * max_overlap, time_, 100.0 * settings_.max_overlap_fraction));
}

// One contact's force, shared by pairs and walls. n points from particle a to its partner; the
// relative contact-point velocities are those of a with respect to the partner: `vh` at the half
// step (it advances the spring, ξ(t+Δt) = ξ(t) + Δt v_t(t+Δt/2)) and `vp` predicted at t+Δt
// (it drives the dashpots, which keeps the scheme second order with velocity-dependent forces).
// Returns the force on a in (Fx, Fy, Fz); updates the spring ξ (h) in place.
template <bool Clip>
static inline void contact_force(const ContactCoefficients& c, double delta, double nx, double ny, double nz,
                                 const double* vh, const double* vp, double dt, double* h, double& Fx, double& Fy,
                                 double& Fz) {
    const double vn = vp[0] * nx + vp[1] * ny + vp[2] * nz;  // > 0 approaching
    double fn = c.k_n * delta + c.eta_n * vn;                // repulsive magnitude
    if constexpr (Clip) fn = fn > 0.0 ? fn : 0.0;
    const double vtx = vp[0] - vn * nx, vty = vp[1] - vn * ny, vtz = vp[2] - vn * nz;
    const double vhn = vh[0] * nx + vh[1] * ny + vh[2] * nz;
    const double shx = vh[0] - vhn * nx, shy = vh[1] - vhn * ny, shz = vh[2] - vhn * nz;
    // Rotate the spring into the current tangent plane, keeping its length.
    double hx = h[0], hy = h[1], hz = h[2];
    const double h2 = hx * hx + hy * hy + hz * hz;
    if (h2 > 0.0) {
        const double hn = hx * nx + hy * ny + hz * nz;
        hx -= hn * nx, hy -= hn * ny, hz -= hn * nz;
        const double p2 = hx * hx + hy * hy + hz * hz;
        if (p2 > 0.0) {
            const double s = std::sqrt(h2 / p2);
            hx *= s, hy *= s, hz *= s;
        }
    }
    hx += shx * dt, hy += shy * dt, hz += shz * dt;
    double ftx = -c.k_t * hx - c.eta_t * vtx, fty = -c.k_t * hy - c.eta_t * vty, ftz = -c.k_t * hz - c.eta_t * vtz;
    const double limit = c.mu * std::fabs(fn);
    const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
    if (ft2 > limit * limit) {
        if (limit > 0.0 && c.k_t > 0.0) {
            const double s = limit / std::sqrt(ft2);
            ftx *= s, fty *= s, ftz *= s;
            hx = -(ftx + c.eta_t * vtx) / c.k_t;
            hy = -(fty + c.eta_t * vty) / c.k_t;
            hz = -(ftz + c.eta_t * vtz) / c.k_t;
        } else {
            ftx = fty = ftz = 0.0;
            hx = hy = hz = 0.0;
        }
    }
    h[0] = hx, h[1] = hy, h[2] = hz;
    Fx = -fn * nx + ftx;
    Fy = -fn * ny + fty;
    Fz = -fn * nz + ftz;
}

template <bool Clip>
void DemSystem::pair_forces(double* fx, double* fy, double* fz, double* tx, double* ty, double* tz,
                            double& max_overlap, std::size_t begin, std::size_t end) {
    const Particles& p = p_;
    const auto& off = list_.offsets();
    const auto& nb = list_.neighbors();
    double* hist = list_.history().data();
    const double dt = dt_;
    const int ns = contacts_.species_count();
    const ContactCoefficients* table = &contacts_.pair(0, 0);
    const double* pv[6] = {pred_[0].data(), pred_[1].data(), pred_[2].data(),
                           pred_[3].data(), pred_[4].data(), pred_[5].data()};
    double mo = max_overlap;
    for (std::size_t a = begin; a < end; ++a) {
        const double xa = p.x[a], ya = p.y[a], za = p.z[a], ra = p.radius[a];
        const double vxa = p.vx[a], vya = p.vy[a], vza = p.vz[a];
        const double wxa = p.wx[a], wya = p.wy[a], wza = p.wz[a];
        const double pvxa = pv[0][a], pvya = pv[1][a], pvza = pv[2][a];
        const double pwxa = pv[3][a], pwya = pv[4][a], pwza = pv[5][a];
        const ContactCoefficients* row = table + p.species[a] * ns;
        double fxa = 0, fya = 0, fza = 0, txa = 0, tya = 0, tza = 0;
        for (std::uint32_t e = off[a]; e < off[a + 1]; ++e) {
            const std::uint32_t b = nb[e];
            const double rx = p.x[b] - xa, ry = p.y[b] - ya, rz = p.z[b] - za;
            const double sum = ra + p.radius[b];
            const double r2 = rx * rx + ry * ry + rz * rz;
            double* h = hist + 3 * e;
            if (r2 >= sum * sum) {
                h[0] = h[1] = h[2] = 0.0;
                continue;
            }
            const double dist = std::sqrt(r2), inv = 1.0 / dist;
            const double nx = rx * inv, ny = ry * inv, nz = rz * inv;
            const double delta = sum - dist;
            mo = std::max(mo, delta / sum);
            const double rb = p.radius[b];
            // (r_a ω_a + r_b ω_b) × n
            const double ox = ra * wxa + rb * p.wx[b], oy = ra * wya + rb * p.wy[b], oz = ra * wza + rb * p.wz[b];
            const double vh[3] = {vxa - p.vx[b] + (oy * nz - oz * ny), vya - p.vy[b] + (oz * nx - ox * nz),
                                  vza - p.vz[b] + (ox * ny - oy * nx)};
            const double qx = ra * pwxa + rb * pv[3][b], qy = ra * pwya + rb * pv[4][b], qz = ra * pwza + rb * pv[5][b];
            const double vp[3] = {pvxa - pv[0][b] + (qy * nz - qz * ny), pvya - pv[1][b] + (qz * nx - qx * nz),
                                  pvza - pv[2][b] + (qx * ny - qy * nx)};
            double Fx, Fy, Fz;
            contact_force<Clip>(row[p.species[b]], delta, nx, ny, nz, vh, vp, dt, h, Fx, Fy, Fz);
            // Tangential part of F for the torques: n × F equals n × F_t.
            const double cx = ny * Fz - nz * Fy, cy = nz * Fx - nx * Fz, cz = nx * Fy - ny * Fx;
            fxa += Fx, fya += Fy, fza += Fz;
            txa += ra * cx, tya += ra * cy, tza += ra * cz;
            fx[b] -= Fx, fy[b] -= Fy, fz[b] -= Fz;
            tx[b] += rb * cx, ty[b] += rb * cy, tz[b] += rb * cz;
        }
        fx[a] += fxa, fy[a] += fya, fz[a] += fza;
        tx[a] += txa, ty[a] += tya, tz[a] += tza;
    }
    max_overlap = mo;
}

template <bool Clip>
void DemSystem::wall_forces(double& max_overlap) {
    Particles& p = p_;
    const std::size_t n = p.size();
    const double dt = dt_;
    const auto lo = settings_.box_lo, hi = settings_.box_hi;
    double mo = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(max : mo) if (threads_ > 1)
    for (std::size_t i = 0; i < n; ++i) {
        const double pos[3] = {p.x[i], p.y[i], p.z[i]};
        const double r = p.radius[i];
        const ContactCoefficients& c = contacts_.wall(p.species[i]);
        for (int w = 0; w < 6; ++w) {
            const int axis = w / 2;
            const double gap = (w % 2 == 0) ? pos[axis] - lo[axis] : hi[axis] - pos[axis];
            double* h = &wall_history_[18 * i + 3 * w];
            if (gap >= r) {
                h[0] = h[1] = h[2] = 0.0;
                continue;
            }
            double nv[3] = {0, 0, 0};
            nv[axis] = (w % 2 == 0) ? -1.0 : 1.0;  // from the particle towards the wall
            const double delta = r - gap;
            mo = std::max(mo, 0.5 * delta / r);  // wall overlap over the diameter
            const double ox = r * p.wx[i], oy = r * p.wy[i], oz = r * p.wz[i];
            const double vh[3] = {p.vx[i] + (oy * nv[2] - oz * nv[1]), p.vy[i] + (oz * nv[0] - ox * nv[2]),
                                  p.vz[i] + (ox * nv[1] - oy * nv[0])};
            const double qx = r * pred_[3][i], qy = r * pred_[4][i], qz = r * pred_[5][i];
            const double vp[3] = {pred_[0][i] + (qy * nv[2] - qz * nv[1]), pred_[1][i] + (qz * nv[0] - qx * nv[2]),
                                  pred_[2][i] + (qx * nv[1] - qy * nv[0])};
            double Fx, Fy, Fz;
            contact_force<Clip>(c, delta, nv[0], nv[1], nv[2], vh, vp, dt, h, Fx, Fy, Fz);
            p.fx[i] += Fx, p.fy[i] += Fy, p.fz[i] += Fz;
            p.tx[i] += r * (nv[1] * Fz - nv[2] * Fy);
            p.ty[i] += r * (nv[2] * Fx - nv[0] * Fz);
            p.tz[i] += r * (nv[0] * Fy - nv[1] * Fx);
        }
    }
    max_overlap = std::max(max_overlap, mo);
}

double DemSystem::elastic_energy() const {
    const Particles& p = p_;
    const auto& off = list_.offsets();
    const auto& nb = list_.neighbors();
    const auto& hist = const_cast<NeighborList&>(list_).history();
    double e = 0.0;
    for (std::size_t a = 0; a + 1 < off.size(); ++a)
        for (std::uint32_t k = off[a]; k < off[a + 1]; ++k) {
            const std::uint32_t b = nb[k];
            const double rx = p.x[b] - p.x[a], ry = p.y[b] - p.y[a], rz = p.z[b] - p.z[a];
            const double sum = p.radius[a] + p.radius[b];
            const double dist = std::sqrt(rx * rx + ry * ry + rz * rz);
            if (dist >= sum) continue;
            const auto& c = contacts_.pair(p.species[a], p.species[b]);
            const double* h = &hist[3 * k];
            e += 0.5 * c.k_n * (sum - dist) * (sum - dist) + 0.5 * c.k_t * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        }
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double pos[3] = {p.x[i], p.y[i], p.z[i]};
        const auto& c = contacts_.wall(p.species[i]);
        for (int w = 0; w < 6; ++w) {
            const int axis = w / 2;
            const double gap = (w % 2 == 0) ? pos[axis] - settings_.box_lo[axis] : settings_.box_hi[axis] - pos[axis];
            if (gap < p.radius[i]) e += 0.5 * c.k_n * (p.radius[i] - gap) * (p.radius[i] - gap);
        }
    }
    return e;
}

}  // namespace mlf::dpm
