#include "tfm/tfm_solver.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "tfm/step_work.hpp"
#include "tfm/tfm_steps.hpp"

namespace mlf::tfm {

ThetaModel theta_model_from_string(const std::string& name) {
    if (name == "pde") return ThetaModel::Pde;
    if (name == "algebraic") return ThetaModel::Algebraic;
    throw InputError(fmt::format("unknown granular temperature model '{}'; known: pde, algebraic", name));
}

SolidsWall solids_wall_from_string(const std::string& name) {
    if (name == "no_slip") return SolidsWall::NoSlip;
    if (name == "free_slip") return SolidsWall::FreeSlip;
    if (name == "johnson_jackson") return SolidsWall::JohnsonJackson;
    throw InputError(fmt::format("unknown solids wall '{}'; known: no_slip, free_slip, johnson_jackson", name));
}

void validate(const TfmSettings& s) {
    using grid::BoundaryKind;
    if (!s.grid.is_2d()) throw InputError("tfm: the solver is pseudo-2D (x–z); set ny = 1");
    if (s.grid.n(0) < 2 || s.grid.n(2) < 3) throw InputError("tfm: the grid needs at least 2 × 3 cells");
    for (int side = 0; side < 2 && !s.bc.periodic(0); ++side) {
        const auto k = s.bc.face(0, side).kind;
        if (k != BoundaryKind::NoSlipWall && k != BoundaryKind::FreeSlipWall)
            throw InputError("tfm: the side (x) faces must be walls or periodic");
    }
    if (!s.bc.periodic(2)) {
        if (s.bc.face(2, 0).kind == BoundaryKind::PressureOutlet) throw InputError("tfm: the bottom face cannot be an outlet");
        if (s.bc.face(2, 1).kind == BoundaryKind::Inlet) throw InputError("tfm: the top face cannot be an inlet");
    }
    if (s.bc.periodic(2) && s.drag_enabled && s.phases.gravity != 0.0)
        throw InputError("tfm: a periodic z axis with gas and gravity needs a driving mean pressure gradient (not "
                         "supported); use a periodic z axis without gas coupling or without gravity");
    const auto& p = s.phases;
    if (!(p.rho_g > 0 && p.mu_g > 0 && p.rho_s > p.rho_g && p.d > 0))
        throw InputError("tfm: need rho_g > 0, mu_g > 0, rho_s > rho_g, d > 0");
    const auto& n = s.numerics;
    if (!(n.cfl > 0 && n.cfl <= 1)) throw InputError("tfm: cfl must lie in (0, 1]");
    if (!(n.dt_min > 0 && n.dt_initial >= n.dt_min && n.dt_max >= n.dt_initial))
        throw InputError("tfm: need 0 < dt_min <= dt_initial <= dt_max");
    ktgf::check_ktgf_coefficients(s.ktgf.coefficients, "tfm closures");
    s.bc.validate({s.grid.origin(0), s.grid.origin(1), s.grid.origin(2)},
                  {s.grid.length(0), s.grid.length(1), s.grid.length(2)});
}

TfmSolver::TfmSolver(TfmSettings settings)
    : settings_((validate(settings), std::move(settings))),
      drag_(make_drag_law(settings_.drag)),
      work_(std::make_unique<detail::StepWork>()),
      pressure_(settings_.grid, grid::PressureSolverSettings{grid::LinearSolverKind::ConjugateGradient,
                                                             settings_.numerics.linear_tolerance, 5000}),
      dt_(settings_.numerics.dt_initial) {
    work_->resize(settings_.grid);
    const auto& g = settings_.grid;
    state_ = TfmState{0.0, grid::CellField(g, 0.0), grid::CellField(g, settings_.numerics.theta_initial),
                      grid::CellField(g, 0.0), grid::FaceField(g, 0.0), grid::FaceField(g, 0.0)};
}

TfmSolver::~TfmSolver() = default;
TfmSolver::TfmSolver(TfmSolver&&) noexcept = default;

void TfmSolver::set_state(TfmState state) {
    const auto& g = settings_.grid;
    if (state.eps_s.data.size() != g.cell_count() || state.theta.data.size() != g.cell_count() ||
        state.p.data.size() != g.cell_count())
        throw InputError("tfm: state does not match the grid");
    state_ = std::move(state);
}

std::string TfmSolver::try_step(double dt, TfmState& next) {
    const TfmSettings& s = settings_;
    detail::StepWork& w = *work_;
    next = state_;
    next.time = state_.time + dt;
    try {
        detail::fill_padded(s, state_, next.time, w);
        detail::compute_strain_rate(w);
        detail::compute_closures(s, w);
        detail::compute_drag(s, drag_, w);
        detail::momentum_predictor(s, dt, w);
        // Face fractions upwinded by the predicted solids velocity (a_s − b_s ∂p^n/∂n), then by the
        // corrected one until the upwind directions settle; the last pressure solve always uses
        // the fractions the continuity step will use, so the mixture flux is divergence free.
        detail::pressure_correction(s, w, pressure_, next, false);
        for (int pass = 0; pass < 3; ++pass) {
            if (detail::update_face_fractions(s, next.u_s, w) == 0 && pass > 0) break;
            detail::pressure_correction(s, w, pressure_, next, true);
        }
        detail::solids_continuity(s, w, dt, state_, next);
        detail::granular_energy(s, w, dt, state_, next);
    } catch (const SolverError& err) {
        return err.what();
    }
    return check(next);
}

std::string TfmSolver::check(const TfmState& next) const {
    const double limit = settings_.numerics.eps_s_limit;
    const auto& g = settings_.grid;
    for (int k = 0; k < g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) {
            const std::size_t c = g.cell(i, 0, k);
            const double e = next.eps_s[c], th = next.theta[c], p = next.p[c];
            if (!std::isfinite(e) || !std::isfinite(th) || !std::isfinite(p))
                return fmt::format("non-finite value in cell ({}, {})", i, k);
            if (e > limit) return fmt::format("solids fraction {:.4f} above the packing limit {} in cell ({}, {})", e, limit, i, k);
            if (e < -1e-10) return fmt::format("negative solids fraction {:.3g} in cell ({}, {})", e, i, k);
            if (th < 0.0) return fmt::format("negative granular temperature {:.3g} in cell ({}, {})", th, i, k);
        }
    for (const auto* u : {&next.u_g, &next.u_s})
        for (int a : {0, 2})
            for (double v : (*u)[a])
                if (!std::isfinite(v)) return "non-finite velocity";
    return "";
}

double TfmSolver::stable_dt(const TfmState& st) const {
    const auto& g = settings_.grid;
    double rate = 0.0;  // max |u|/h
    for (const auto* u : {&st.u_g, &st.u_s})
        for (int a : {0, 2})
            for (double v : (*u)[a]) rate = std::max(rate, std::abs(v) / g.h(a));
    const auto& n = settings_.numerics;
    return rate > 0.0 ? n.cfl / rate : n.dt_max;
}

double TfmSolver::step() {
    const auto& n = settings_.numerics;
    TfmState next;
    double dt = std::min(dt_, stable_dt(state_));
    if (!n.adaptive) dt = dt_;
    for (;;) {
        const std::string why = try_step(dt, next);
        if (why.empty()) break;
        ++stats_.rejected;
        stats_.last_rejection = why;
        if (!n.adaptive)
            throw SolverError(fmt::format("tfm: step at t = {:.6g} s with fixed dt = {:.3g} s failed: {}; reduce dt "
                                          "or enable the adaptive time step (and use implicit drag)",
                                          state_.time, dt, why));
        dt *= 0.5;
        if (dt < n.dt_min)
            throw SolverError(fmt::format("tfm: no step above dt_min = {:.3g} s converges at t = {:.6g} s ({}); "
                                          "refine the grid, raise the frictional pressure or lower the jet velocity",
                                          n.dt_min, state_.time, why));
    }
    // Next step: grow by at most 20 %, within the CFL and Θ-change limits.
    double grow = 1.2;
    if (n.max_theta_change > 0.0) {
        double change = 0.0;
        for (std::size_t c = 0; c < next.theta.data.size(); ++c)
            if (next.eps_s[c] > 1e-3)
                change = std::max(change, std::abs(next.theta[c] - state_.theta[c]) / std::max(state_.theta[c], 1e-8));
        if (change > 0.0) grow = std::min(grow, n.max_theta_change / change);
    }
    stats_.last_dt = dt;
    ++stats_.steps;
    state_ = std::move(next);
    if (n.adaptive) dt_ = std::clamp(std::min(dt * grow, stable_dt(state_)), n.dt_min, n.dt_max);
    return dt;
}

void TfmSolver::advance_to(double t_end, const std::function<void(const TfmSolver&)>& after_step) {
    while (state_.time < t_end - 1e-12) {
        check_interrupt_with([&] { return fmt::format("tfm: t = {:.6g} s of {:.6g} s", state_.time, t_end); });
        const double remaining = t_end - state_.time;
        const double saved = dt_;
        if (dt_ > remaining) dt_ = remaining;
        step();
        if (dt_ < saved && remaining <= saved && settings_.numerics.adaptive) dt_ = std::max(dt_, saved * 0.5);
        if (!settings_.numerics.adaptive) dt_ = saved;
        if (after_step) after_step(*this);
    }
}

double TfmSolver::solids_mass() const {
    double m = 0.0;
    for (double e : state_.eps_s.data) m += e;
    return m * settings_.phases.rho_s * settings_.grid.cell_volume();
}

double TfmSolver::gas_mass() const {
    double m = 0.0;
    for (double e : state_.eps_s.data) m += 1.0 - e;
    return m * settings_.phases.rho_g * settings_.grid.cell_volume();
}

double TfmSolver::row_pressure(int k) const {
    const auto& g = settings_.grid;
    double p = 0.0;
    for (int i = 0; i < g.n(0); ++i) p += state_.p[g.cell(i, 0, k)];
    return p / g.n(0);
}

std::vector<double> TfmSolver::solids_pressure() const {
    detail::fill_padded(settings_, state_, state_.time, *work_);
    std::vector<double> P, dP;
    detail::solids_pressure(settings_, state_.eps_s.data, *work_, P, dP);
    return P;
}

TfmState initial_bed(const TfmSettings& s, double bed_height, double eps_bed, bool fluidised) {
    const auto& g = s.grid;
    TfmState st{0.0, grid::CellField(g, 0.0), grid::CellField(g, s.numerics.theta_initial), grid::CellField(g, 0.0),
                grid::FaceField(g, 0.0), grid::FaceField(g, 0.0)};
    const double rg = s.phases.rho_g, rs = s.phases.rho_s, grav = s.phases.gravity;
    const double p_top = s.bc.face(2, 1).kind == grid::BoundaryKind::PressureOutlet ? s.bc.face(2, 1).pressure : 0.0;
    for (int i = 0; i < g.n(0); ++i) {
        double p = p_top;
        for (int k = g.n(2) - 1; k >= 0; --k) {
            const double z = g.cell_centre(2, k);
            const double e = z < bed_height ? eps_bed : 0.0;
            st.eps_s[g.cell(i, 0, k)] = e;
            const double rho_mix = fluidised ? (1 - e) * rg + e * rs : rg;
            p += rho_mix * grav * g.h(2) * (k == g.n(2) - 1 ? 0.5 : 1.0);
            st.p[g.cell(i, 0, k)] = p;
        }
    }
    const double U = s.bc.face(2, 0).kind == grid::BoundaryKind::Inlet ? s.bc.face(2, 0).background_velocity : 0.0;
    for (int k = 0; k <= g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) {
            const double e = k < g.n(2) ? st.eps_s[g.cell(i, 0, k)] : 0.0;
            const double below = k > 0 ? st.eps_s[g.cell(i, 0, k - 1)] : 0.0;
            const bool outlet_ok = k < g.n(2) || s.bc.face(2, 1).kind == grid::BoundaryKind::PressureOutlet;
            st.u_g[2][g.face(2, i, 0, k)] = outlet_ok ? U / (1.0 - 0.5 * (e + below)) : 0.0;
        }
    return st;
}

}  // namespace mlf::tfm
