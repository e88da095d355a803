#include "dpm/gas_phase.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"

namespace mlf::dpm {

using grid::BoundaryKind;

GasPhase::GasPhase(grid::StaggeredGrid g, grid::BoundaryConditions bc, GasSettings settings)
    : grid_(g), bc_(std::move(bc)), settings_(settings), solver_(g, settings.solver) {
    if (!(settings_.density > 0.0) || !(settings_.viscosity > 0.0) || !(settings_.dt > 0.0))
        throw InputError("gas: density, viscosity and dt must be positive");
    std::array<double, 3> lengths{g.length(0), g.length(1), g.length(2)};
    std::array<double, 3> origin{g.origin(0), g.origin(1), g.origin(2)};
    bc_.validate(origin, lengths);
    eps = grid::CellField(g, 1.0);
    eps_old = eps;
    p = grid::CellField(g, 0.0);
    p_corr_ = p;
    u = grid::FaceField(g, 0.0);
    B = u;
    S = u;
    A_ = u;
}

bool GasPhase::solved(int axis, int index) const {
    if (index > 0 && index < grid_.n(axis)) return true;
    const int side = index == 0 ? 0 : 1;
    return bc_.face(axis, side).kind == BoundaryKind::PressureOutlet;
}

double GasPhase::face_volume(int axis, int index) const {
    const double v = grid_.cell_volume();
    return (index == 0 || index == grid_.n(axis)) ? 0.5 * v : v;
}

double GasPhase::face_eps(int axis, const std::array<int, 3>& f) const {
    return grid::face_average(grid_, eps, axis, f[0], f[1], f[2]);
}

void GasPhase::apply_boundary_velocities(double t) {
    const auto& g = grid_;
    for (int a : g.active_axes()) {
        const int ta = a == 0 ? 1 : 0, tb = a == 2 ? 1 : 2;
        const auto d = g.face_dims(a);
        for (int side = 0; side < 2; ++side) {
            const auto& fb = bc_.face(a, side);
            if (fb.kind == BoundaryKind::PressureOutlet) continue;
            const int idx = side == 0 ? 0 : g.n(a);
            for (int q = 0; q < d[tb]; ++q)
                for (int r = 0; r < d[ta]; ++r) {
                    std::array<int, 3> f{};
                    f[a] = idx, f[ta] = r, f[tb] = q;
                    double value = 0.0;
                    if (fb.kind == BoundaryKind::Inlet) {
                        const double a0 = g.face_position(ta, r), a1 = a0 + g.h(ta);
                        const double b0 = g.face_position(tb, q), b1 = b0 + g.h(tb);
                        const double U = bc_.inflow(a, side, a0, a1, b0, b1, t);
                        value = (side == 0 ? U : -U) / face_eps(a, f);
                    }
                    u[a][g.face(a, f[0], f[1], f[2])] = value;
                }
        }
    }
}

double GasPhase::ghost_tangential(int /*axis*/, int normal_axis, int side, double value) const {
    switch (bc_.face(normal_axis, side).kind) {
        case BoundaryKind::FreeSlipWall:
        case BoundaryKind::PressureOutlet:
            return value;  // zero normal gradient
        default:
            return -value;  // no-slip walls and inlets: zero tangential velocity on the face
    }
}

double GasPhase::explicit_terms(int a, const std::array<int, 3>& f) const {
    const auto& g = grid_;
    const double rho = settings_.density, mu = settings_.viscosity;
    auto U = [&](int axis, const std::array<int, 3>& q) { return u[axis][g.face(axis, q[0], q[1], q[2])]; };
    const double u0 = U(a, f);
    const double ef = face_eps(a, f);
    double lap = 0.0, adv = 0.0;
    // Along the component's own axis: the neighbours are faces 0..n (boundary faces hold their values).
    {
        std::array<int, 3> lo = f, hi = f;
        lo[a] -= 1;
        hi[a] += 1;
        const double ul = U(a, lo);
        const double uh = hi[a] <= g.n(a) ? U(a, hi) : u0;  // outlet face: zero gradient
        const double h = g.h(a);
        lap += (uh - 2.0 * u0 + ul) / (h * h);
        adv += u0 * (u0 > 0.0 ? (u0 - ul) : (uh - u0)) / h;
    }
    for (int b : g.active_axes()) {
        if (b == a) continue;
        const double h = g.h(b);
        std::array<int, 3> lo = f, hi = f;
        lo[b] -= 1;
        hi[b] += 1;
        const double ul = lo[b] >= 0 ? U(a, lo) : ghost_tangential(a, b, 0, u0);
        const double uh = hi[b] < g.n(b) ? U(a, hi) : ghost_tangential(a, b, 1, u0);
        lap += (uh - 2.0 * u0 + ul) / (h * h);
        if (settings_.convection) {
            // u_b at the a-face: mean of the four surrounding b-faces.
            double ub = 0.0;
            int count = 0;
            for (int ca : {f[a] - 1, f[a]}) {
                if (ca < 0 || ca >= g.n(a)) continue;
                for (int cb : {f[b], f[b] + 1}) {
                    std::array<int, 3> q = f;
                    q[a] = ca, q[b] = cb;
                    ub += U(b, q);
                    ++count;
                }
            }
            ub /= std::max(count, 1);
            adv += ub * (ub > 0.0 ? (u0 - ul) : (uh - u0)) / h;
        }
    }
    if (!settings_.convection) adv = 0.0;
    return -ef * rho * adv + ef * mu * lap + ef * rho * settings_.gravity[a];
}

double GasPhase::pressure_gradient(int a, int i, int j, int k) const {
    const auto& g = grid_;
    std::array<int, 3> f{i, j, k};
    const double h = g.h(a);
    if (f[a] > 0 && f[a] < g.n(a)) {
        std::array<int, 3> lo = f;
        lo[a] -= 1;
        return (p[g.cell(f[0], f[1], f[2])] - p[g.cell(lo[0], lo[1], lo[2])]) / h;
    }
    const int side = f[a] == 0 ? 0 : 1;
    const double p_out = bc_.face(a, side).pressure;
    std::array<int, 3> c = f;
    if (side == 1) c[a] -= 1;
    const double pc = p[g.cell(c[0], c[1], c[2])];
    return side == 1 ? (p_out - pc) / (0.5 * h) : (pc - p_out) / (0.5 * h);
}

int GasPhase::step(double t) {
    const auto& g = grid_;
    const double dt = settings_.dt, rho = settings_.density;
    const double cfl = courant();
    if (cfl > 1.0)
        throw SolverError(fmt::format("gas: Courant number {:.3g} > 1 at t = {:.6g} s; lower the gas dt (now {:.3g} s)",
                                      cfl, t, dt));
    apply_boundary_velocities(t + dt);
    grid::FaceField ustar = u;
    grid::FaceField K(g, 0.0);
    for (int a : g.active_axes()) {
        const auto d = g.face_dims(a);
        for (int k = 0; k < d[2]; ++k)
            for (int j = 0; j < d[1]; ++j)
                for (int i = 0; i < d[0]; ++i) {
                    const std::array<int, 3> f{i, j, k};
                    if (!solved(a, f[a])) continue;
                    const std::size_t fi = g.face(a, i, j, k);
                    const double ef = face_eps(a, f);
                    const double denom = ef * rho / dt + B[a][fi];
                    const double rhs = ef * rho * u[a][fi] / dt + explicit_terms(a, f) + S[a][fi] -
                                       ef * pressure_gradient(a, i, j, k);
                    ustar[a][fi] = rhs / denom;
                    A_[a][fi] = ef / denom;
                    K[a][fi] = ef * A_[a][fi];
                }
    }
    // Right-hand side: −(∇·(ε u*) + ∂ε/∂t) per cell volume.
    grid::CellField rhs(g, 0.0);
    for (int k = 0; k < g.n(2); ++k)
        for (int j = 0; j < g.n(1); ++j)
            for (int i = 0; i < g.n(0); ++i) {
                const std::size_t c = g.cell(i, j, k);
                double div = 0.0;
                for (int a : g.active_axes()) {
                    std::array<int, 3> lo{i, j, k}, hi{i, j, k};
                    hi[a] += 1;
                    div += g.face_area(a) * (face_eps(a, hi) * ustar[a][g.face(a, hi[0], hi[1], hi[2])] -
                                             face_eps(a, lo) * ustar[a][g.face(a, lo[0], lo[1], lo[2])]);
                }
                const double ddt = settings_.continuity_ddt ? g.cell_volume() * (eps[c] - eps_old[c]) / dt : 0.0;
                rhs[c] = -(div + ddt);
            }
    std::fill(p_corr_.data.begin(), p_corr_.data.end(), 0.0);
    // The correction has homogeneous outlet values: solve with p_out = 0 on a copy of the BCs.
    grid::BoundaryConditions homogeneous = bc_;
    for (int f = 0; f < 6; ++f) homogeneous.face(f / 2, f % 2).pressure = 0.0;
    const auto report = solver_.solve(K, rhs, homogeneous, p_corr_);
    for (int a : g.active_axes()) {
        const auto d = g.face_dims(a);
        for (int k = 0; k < d[2]; ++k)
            for (int j = 0; j < d[1]; ++j)
                for (int i = 0; i < d[0]; ++i) {
                    const std::array<int, 3> f{i, j, k};
                    const std::size_t fi = g.face(a, i, j, k);
                    if (!solved(a, f[a])) {
                        u[a][fi] = ustar[a][fi];
                        continue;
                    }
                    double grad;
                    const double h = g.h(a);
                    if (f[a] > 0 && f[a] < g.n(a)) {
                        std::array<int, 3> lo = f;
                        lo[a] -= 1;
                        grad = (p_corr_[g.cell(i, j, k)] - p_corr_[g.cell(lo[0], lo[1], lo[2])]) / h;
                    } else if (f[a] == 0) {
                        grad = p_corr_[g.cell(i, j, k)] / (0.5 * h);
                    } else {
                        std::array<int, 3> lo = f;
                        lo[a] -= 1;
                        grad = -p_corr_[g.cell(lo[0], lo[1], lo[2])] / (0.5 * h);
                    }
                    u[a][fi] = ustar[a][fi] - A_[a][fi] * grad;
                }
    }
    for (std::size_t c = 0; c < g.cell_count(); ++c) p[c] += p_corr_[c];
    return report.iterations;
}

double GasPhase::drag_momentum(int a) const {
    const auto& g = grid_;
    const auto d = g.face_dims(a);
    double sum = 0.0;
    for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j)
            for (int i = 0; i < d[0]; ++i) {
                const std::array<int, 3> f{i, j, k};
                if (!solved(a, f[a])) continue;
                const std::size_t fi = g.face(a, i, j, k);
                sum += face_volume(a, f[a]) * (S[a][fi] - B[a][fi] * u[a][fi]);
            }
    return sum;
}

double GasPhase::courant() const {
    double c = 0.0;
    for (int a : grid_.active_axes())
        for (double v : u[a]) c = std::max(c, std::fabs(v) * settings_.dt / grid_.h(a));
    return c;
}

}  // namespace mlf::dpm
