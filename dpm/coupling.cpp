#include "dpm/coupling.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace mlf::dpm {

namespace {
const double kCubeFactor = std::cbrt(kPi / 6.0);  // edge of the equal-volume cube / d

// Two slab weights of the cube [x − s/2, x + s/2] over slabs of width h starting at `start`
// (slab m spans [start + m h, start + (m+1) h]), for `count` slabs.
void slab_weights(double x, double s, double start, double h, int count, std::int32_t& m0, double& w0, double& w1) {
    const double lo = x - 0.5 * s;
    int m = static_cast<int>(std::floor((lo - start) / h));
    if (m < 0) {
        m0 = 0, w0 = 1.0, w1 = 0.0;
        return;
    }
    if (m >= count - 1) {
        m0 = count - 1, w0 = 1.0, w1 = 0.0;
        return;
    }
    const double end = start + (m + 1) * h;
    w0 = std::clamp((end - lo) / s, 0.0, 1.0);
    w1 = 1.0 - w0;
    m0 = m;
}
}  // namespace

Coupling::Coupling(const grid::StaggeredGrid& grid, CouplingSettings settings, DragLaw law, double max_diameter)
    : grid_(grid), settings_(settings), law_(std::move(law)) {
    const double s = kCubeFactor * max_diameter;
    for (int a = 0; a < 3; ++a)
        if (grid_.h(a) < s)
            throw InputError(fmt::format("dpm: gas cell size {:.4g} m along axis {} is smaller than the particle's "
                                         "equal-volume cube ({:.4g} m); coarsen the gas grid", grid_.h(a), a, s));
    if (!(settings_.porosity_floor > 0.0) || settings_.porosity_floor >= 1.0)
        throw InputError("dpm: porosity_floor must lie in (0, 1)");
}

void Coupling::map_porosity(const Particles& p, GasPhase& gas) {
    const auto& g = grid_;
    const std::size_t n = p.size();
    cell_lo_.resize(3 * n), face_lo_.resize(3 * n);
    cell_w_.resize(6 * n), face_w_.resize(6 * n);
    grid::CellField solid(g, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double s = 2.0 * p.radius[i] * kCubeFactor;
        const double pos[3] = {p.x[i], p.y[i], p.z[i]};
        for (int a = 0; a < 3; ++a) {
            slab_weights(pos[a], s, g.origin(a), g.h(a), g.n(a), cell_lo_[3 * i + a], cell_w_[6 * i + 2 * a],
                         cell_w_[6 * i + 2 * a + 1]);
            // Face control volumes: slab m spans [x_m − h/2, x_m + h/2], m = 0..n.
            slab_weights(pos[a], s, g.origin(a) - 0.5 * g.h(a), g.h(a), g.n(a) + 1, face_lo_[3 * i + a],
                         face_w_[6 * i + 2 * a], face_w_[6 * i + 2 * a + 1]);
        }
        const double vp = 4.0 / 3.0 * kPi * p.radius[i] * p.radius[i] * p.radius[i];
        const std::int32_t* c = &cell_lo_[3 * i];
        const double* w = &cell_w_[6 * i];
        for (int mz = 0; mz < 2; ++mz)
            for (int my = 0; my < 2; ++my)
                for (int mx = 0; mx < 2; ++mx) {
                    const double ww = w[mx] * w[2 + my] * w[4 + mz];
                    if (ww == 0.0) continue;
                    solid[g.cell(c[0] + mx, c[1] + my, c[2] + mz)] += vp * ww;
                }
    }
    gas.eps_old = gas.eps;
    last_floor_hits_ = 0;
    const double vc = g.cell_volume();
    for (std::size_t c = 0; c < g.cell_count(); ++c) {
        double e = 1.0 - solid[c] / vc;
        if (e < settings_.porosity_floor) {
            e = settings_.porosity_floor;
            ++last_floor_hits_;
        }
        gas.eps[c] = e;
    }
    floor_hits_ += last_floor_hits_;
    if (last_floor_hits_ > 0)
        spdlog::debug("dpm: porosity floor {} applied in {} cells", settings_.porosity_floor, last_floor_hits_);
}

template <class F>
void Coupling::for_faces(std::size_t i, int a, const GasPhase& gas, F&& f) const {
    const auto& g = grid_;
    // Weights along each axis: face slabs along a, cell slabs along the others.
    const std::int32_t* cl = &cell_lo_[3 * i];
    const std::int32_t* fl = &face_lo_[3 * i];
    double wsum = 0.0;
    double w[8];
    std::size_t idx[8];
    int count = 0;
    for (int m2 = 0; m2 < 2; ++m2)
        for (int m1 = 0; m1 < 2; ++m1)
            for (int m0 = 0; m0 < 2; ++m0) {
                const int m[3] = {m0, m1, m2};
                double ww = 1.0;
                int q[3];
                for (int b = 0; b < 3; ++b) {
                    const double* wb = b == a ? &face_w_[6 * i + 2 * b] : &cell_w_[6 * i + 2 * b];
                    ww *= wb[m[b]];
                    q[b] = (b == a ? fl[b] : cl[b]) + m[b];
                }
                if (ww == 0.0) continue;
                // A boundary face with prescribed velocity hands its weight to the nearest solved
                // face, so every particle's drag is exchanged with the gas (exact conservation).
                if (!gas.solved(a, q[a])) q[a] = q[a] == 0 ? 1 : g.n(a) - 1;
                if (q[a] < 0 || q[a] > g.n(a) || !gas.solved(a, q[a])) continue;
                const std::size_t fi = g.face(a, q[0], q[1], q[2]);
                int slot = 0;
                while (slot < count && idx[slot] != fi) ++slot;
                if (slot == count) w[count] = 0.0, idx[count] = fi, ++count;
                w[slot] += ww;
                wsum += ww;
            }
    if (wsum <= 0.0) return;
    for (int k = 0; k < count; ++k) f(idx[k], w[k] / wsum);
}

double Coupling::interpolate_u(std::size_t i, int a, const GasPhase& gas) const {
    double v = 0.0;
    for_faces(i, a, gas, [&](std::size_t f, double w) { v += w * gas.u[a][f]; });
    return v;
}

void Coupling::assemble_drag(const Particles& p, GasPhase& gas) {
    const auto& g = grid_;
    const std::size_t n = p.size();
    gamma_.resize(n);
    phi_.resize(n);
    re_.resize(n);
    const double rho = gas.settings().density, mu = gas.settings().viscosity;
    for (int a = 0; a < 3; ++a) {
        std::fill(gas.B[a].begin(), gas.B[a].end(), 0.0);
        std::fill(gas.S[a].begin(), gas.S[a].end(), 0.0);
    }
    const bool active[3] = {true, !g.is_2d(), true};
    law_.visit([&](const auto& law) {
        for (std::size_t i = 0; i < n; ++i) {
            double phi = 0.0;
            const std::int32_t* c = &cell_lo_[3 * i];
            const double* w = &cell_w_[6 * i];
            for (int mz = 0; mz < 2; ++mz)
                for (int my = 0; my < 2; ++my)
                    for (int mx = 0; mx < 2; ++mx) {
                        const double ww = w[mx] * w[2 + my] * w[4 + mz];
                        if (ww != 0.0) phi += ww * (1.0 - gas.eps[g.cell(c[0] + mx, c[1] + my, c[2] + mz)]);
                    }
            const double v[3] = {p.vx[i], p.vy[i], p.vz[i]};
            double slip2 = 0.0;
            for (int a = 0; a < 3; ++a) {
                const double ua = active[a] ? interpolate_u(i, a, gas) : 0.0;
                slip2 += (ua - v[a]) * (ua - v[a]);
            }
            const double d = 2.0 * p.radius[i];
            const double re = rho * d * (1.0 - phi) * std::sqrt(slip2) / mu;
            const double gam = 3.0 * kPi * mu * d * (1.0 - phi) * law.F_d(phi, re);
            gamma_[i] = gam;
            phi_[i] = phi;
            re_[i] = re;
            for (int a = 0; a < 3; ++a) {
                if (!active[a]) continue;
                for_faces(i, a, gas, [&](std::size_t f, double wf) {
                    const int along = static_cast<int>(a == 0 ? f % g.face_dims(0)[0]
                                                              : (a == 1 ? (f / g.face_dims(1)[0]) % g.face_dims(1)[1]
                                                                        : f / (g.face_dims(2)[0] * g.face_dims(2)[1])));
                    const double inv_v = 1.0 / gas.face_volume(a, along);
                    gas.B[a][f] += wf * gam * inv_v;
                    gas.S[a][f] += wf * gam * v[a] * inv_v;
                });
            }
        }
    });
}

void Coupling::particle_forces(Particles& p, const GasPhase& gas) {
    const auto& g = grid_;
    const std::size_t n = p.size();
    const bool active[3] = {true, !g.is_2d(), true};
    drag_sum_[0] = drag_sum_[1] = drag_sum_[2] = 0.0;
    drag_mag_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double v[3] = {p.vx[i], p.vy[i], p.vz[i]};
        const double vp = 4.0 / 3.0 * kPi * p.radius[i] * p.radius[i] * p.radius[i];
        double F[3], drag2 = 0.0;
        for (int a = 0; a < 3; ++a) {
            double ua = 0.0, grad = 0.0;
            if (active[a]) {
                for_faces(i, a, gas, [&](std::size_t f, double w) {
                    ua += w * gas.u[a][f];
                    const auto d = g.face_dims(a);
                    const int fi = static_cast<int>(f % d[0]);
                    const int fj = static_cast<int>((f / d[0]) % d[1]);
                    const int fk = static_cast<int>(f / (static_cast<std::size_t>(d[0]) * d[1]));
                    grad += w * gas.pressure_gradient(a, fi, fj, fk);
                });
            }
            const double drag = gamma_[i] * (ua - v[a]);
            if (active[a]) drag_sum_[a] += drag;
            drag2 += drag * drag;
            F[a] = drag - vp * grad;
        }
        drag_mag_[i] = std::sqrt(drag2);
        p.ex[i] = F[0], p.ey[i] = F[1], p.ez[i] = F[2];
    }
}

}  // namespace mlf::dpm
