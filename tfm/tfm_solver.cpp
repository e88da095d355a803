#include "tfm/tfm_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "tfm/step_work.hpp"
#include "tfm/tfm_steps.hpp"

namespace mlf::tfm {

namespace {
// Θ below this share of the bed's largest Θ counts as absolute, not relative, change (theta_change_dt).
constexpr double kThetaAbsoluteShare = 0.01;
}  // namespace

const char* to_string(DtLimit limit) {
    static constexpr const char* names[kDtLimitCount] = {"max_step",  "growth",  "courant_gas", "courant_solids",
                                                         "theta_change", "landing", "rejection",   "fixed"};
    return names[static_cast<std::size_t>(limit)];
}

const EnumNames<ThetaModel>& theta_model_names() {
    static const EnumNames<ThetaModel> names{{"pde", ThetaModel::Pde}, {"algebraic", ThetaModel::Algebraic}};
    return names;
}

const EnumNames<SolidsWall>& solids_wall_names() {
    static const EnumNames<SolidsWall> names{
        {"no_slip", SolidsWall::NoSlip}, {"free_slip", SolidsWall::FreeSlip}, {"johnson_jackson", SolidsWall::JohnsonJackson}};
    return names;
}

ThetaModel theta_model_from_string(const std::string& name) {
    return value_of(theta_model_names(), name, "granular temperature model");
}

SolidsWall solids_wall_from_string(const std::string& name) { return value_of(solids_wall_names(), name, "solids wall"); }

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
      pressure_(settings_.grid, grid::PressureSolverSettings{grid::LinearSolverKind::Direct,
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

StepFailure TfmSolver::try_step(double dt, TfmState& next) {
    const TfmSettings& s = settings_;
    detail::StepWork& w = *work_;
    next = state_;
    next.time = state_.time + dt;
    try {
        // The inlet flux of the step is the inflow at its mid-time: the exact volume through the
        // inlet, since advance_to never steps across a jet's switching time (inflow_events()).
        detail::fill_padded(s, state_, state_.time + 0.5 * dt, w);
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
        return {err.what(), "the linear solves fail at every step size: check the inflow and the closures of the scene, "
                            "or refine the grid"};
    }
    return check(next);
}

StepFailure TfmSolver::check(const TfmState& next) const {
    const double limit = settings_.numerics.eps_s_limit;
    const auto& g = settings_.grid;
    const bool frictionless = std::holds_alternative<ktgf::FrictionNone>(settings_.ktgf.friction);
    for (int k = 0; k < g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) {
            const std::size_t c = g.cell(i, 0, k);
            const double e = next.eps_s[c], th = next.theta[c], p = next.p[c];
            if (!std::isfinite(e) || !std::isfinite(th) || !std::isfinite(p))
                return {fmt::format("non-finite value in cell ({}, {})", i, k),
                        "lower the jet or inflow velocity, or refine the grid"};
            if (e > limit)
                return {fmt::format("solids fraction {:.4f} above the packing limit {} in cell ({}, {})", e, limit, i, k),
                        frictionless ? "nothing holds the packed solids: choose a frictional stress model ([tfm.ktgf] "
                                       "friction = \"schaeffer\" or \"johnson_jackson\")"
                                     : "the frictional pressure does not hold the packing: lower the inflow or jet "
                                       "velocity, or refine the grid"};
            if (e < -1e-10)
                return {fmt::format("negative solids fraction {:.3g} in cell ({}, {})", e, i, k),
                        "use a bounded scheme (convection = \"van_leer\", \"minmod\" or \"upwind\") or lower the cfl"};
            if (th < 0.0)
                return {fmt::format("negative granular temperature {:.3g} in cell ({}, {})", th, i, k),
                        "use theta = \"algebraic\" or refine the grid"};
        }
    for (const auto* u : {&next.u_g, &next.u_s})
        for (int a : {0, 2})
            for (double v : (*u)[a])
                if (!std::isfinite(v)) return {"non-finite velocity", "lower the jet or inflow velocity, or refine the grid"};
    return {};
}

TfmSolver::StableStep TfmSolver::stable_dt(const TfmState& st) const {
    const auto& g = settings_.grid;
    StableStep best{settings_.numerics.dt_max, DtLimit::MaxStep};
    for (const auto* u : {&st.u_g, &st.u_s})
        for (int a : {0, 2})
            for (double v : (*u)[a]) {
                const double dt = settings_.numerics.cfl * g.h(a) / std::max(std::abs(v), 1e-300);
                if (dt < best.dt) best = {dt, u == &st.u_g ? DtLimit::CourantGas : DtLimit::CourantSolids};
            }
    return best;
}

// The Θ-change limit of the next step. The momentum predictor uses the solids pressure at Θ^n, so
// the step should not let Θ move much of the solids stress the flow feels; a cell's change counts
//   share · ε_s|ΔΘ| / (ε_s max(Θ^n, Θ^{n+1}) + a · max_cells ε_sΘ),
// the mixed relative/absolute tolerance of ODE step control (Hairer, Nørsett & Wanner, Solving
// ODEs I, §II.4) on the granular energy density ε_sΘ (a = kThetaAbsoluteShare), weighted by the
// share p_kin/(p_kin + p_f) of the solids pressure that Θ carries. So neither a nearly empty cell
// at the bed surface (splashing particles, ε_s ~ 10⁻³, whose Θ doubles in a step) nor a packed cell
// where friction carries the stress (cooling by collisions at ε_s ≥ 0.6) sets the step by its
// relative Θ change, while a uniform granular gas (Haff cooling) is controlled exactly as by the
// relative change. Measured on the OpenFOAM fluidisedBed twin to 2 s (docs/validation/tfm.md):
// with the plain relative change nearly every step was set by such cells (18 497 steps, mean
// 1.1e-4 s); with this measure 7 863 steps (mean 2.5e-4 s), the rest of the limited steps coming
// from kinetically active cells in bubble wakes. Without any Θ limit (4 149 steps) the time-mean
// ΔP/W drifts from 1.009 to 1.074, so the limit stays on by default ([tfm] theta_change).
double TfmSolver::theta_change_dt(const TfmState& next, double dt) const {
    const auto& n = settings_.numerics;
    if (!(n.max_theta_change > 0.0)) return std::numeric_limits<double>::infinity();
    const auto& g = settings_.grid;
    const detail::StepWork& w = *work_;
    constexpr double kDilute = 1e-3;
    double energy_max = 0.0;
    for (std::size_t c = 0; c < next.theta.data.size(); ++c)
        if (next.eps_s[c] > kDilute)
            energy_max = std::max(energy_max, next.eps_s[c] * std::max(state_.theta[c], next.theta[c]));
    const double floor = kThetaAbsoluteShare * energy_max;
    double change = 0.0;
    for (int k = 0; k < g.n(2); ++k)
        for (int i = 0; i < g.n(0); ++i) {
            const std::size_t c = g.cell(i, 0, k);
            const double e = next.eps_s[c];
            if (e <= kDilute) continue;
            const double P = w.P(i, k), pk = w.p_kin(i, k);
            const double share = P > 0.0 ? std::clamp(pk / P, 0.0, 1.0) : 1.0;
            const double th0 = state_.theta[c], th1 = next.theta[c];
            const double ch = share * e * std::abs(th1 - th0) / (e * std::max({th0, th1, 1e-30}) + floor);
            change = std::max(change, ch);
        }
    return change > 0.0 ? dt * n.max_theta_change / change : std::numeric_limits<double>::infinity();
}

double TfmSolver::step() { return step_within(std::numeric_limits<double>::infinity()); }

double TfmSolver::step_within(double cap) {
    const auto& n = settings_.numerics;
    TfmState next;
    DtLimit limit = DtLimit::Fixed;
    double wanted = dt_;
    if (n.adaptive) {
        const StableStep stable = stable_dt(state_);
        if (stable.dt < n.dt_min)
            throw SolverError(fmt::format("tfm: at t = {:.6g} s the {} velocity needs dt = {:.3g} s for cfl = {} (below "
                                          "dt_min = {:.3g} s): the flow runs away; lower the jet or inflow velocity, or "
                                          "check the drag law and closures",
                                          state_.time, stable.limit == DtLimit::CourantGas ? "gas" : "solids", stable.dt,
                                          n.cfl, n.dt_min));
        limit = dt_ <= stable.dt ? dt_limit_ : stable.limit;
        wanted = std::min(dt_, stable.dt);
    }
    const DtLimit wanted_limit = limit;  // what set the step before any landing or rejection
    double dt = wanted;
    if (cap < dt) {
        dt = cap;
        limit = DtLimit::Landing;
    }
    for (;;) {
        const StepFailure failure = try_step(dt, next);
        if (failure.what.empty()) break;
        const std::string& why = failure.what;
        ++stats_.rejected;
        stats_.last_rejection = why;
        limit = DtLimit::Rejection;
        if (!n.adaptive)
            throw SolverError(fmt::format("tfm: step at t = {:.6g} s with fixed dt = {:.3g} s failed: {}; reduce dt "
                                          "or enable the adaptive time step (and use implicit drag); or {}",
                                          state_.time, dt, why, failure.advice));
        dt *= 0.5;
        if (dt < n.dt_min)
            throw SolverError(fmt::format("tfm: no step above dt_min = {:.3g} s succeeds at t = {:.6g} s ({}); {}",
                                          n.dt_min, state_.time, why, failure.advice));
    }
    ++stats_.limited_by[static_cast<std::size_t>(limit)];
    stats_.min_dt = stats_.steps == 0 ? dt : std::min(stats_.min_dt, dt);
    stats_.last_dt = dt;
    ++stats_.steps;
    if (n.adaptive) {
        // Next step: at most 20 % above this one (or back to the wanted one when only the landing
        // shortened it), within the Θ-change limit and dt_max; the Courant limit is applied when
        // the next step starts.
        double proposal = dt * 1.2;
        dt_limit_ = DtLimit::Growth;
        if (limit == DtLimit::Landing) {
            proposal = wanted;
            dt_limit_ = wanted_limit;
        }
        const double theta_dt = theta_change_dt(next, dt);
        if (theta_dt < proposal) {
            proposal = theta_dt;
            dt_limit_ = DtLimit::ThetaChange;
        }
        if (proposal >= n.dt_max) {
            proposal = n.dt_max;
            dt_limit_ = DtLimit::MaxStep;
        }
        dt_ = std::max(proposal, n.dt_min);
    }
    state_ = std::move(next);
    return dt;
}

std::vector<double> TfmSolver::inflow_events() const {
    std::vector<double> t;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
            for (const grid::Jet& j : settings_.bc.face(axis, side).jets) {
                t.push_back(j.start);
                if (std::isfinite(j.start + j.duration)) t.push_back(j.start + j.duration);
            }
    std::sort(t.begin(), t.end());
    return t;
}

void TfmSolver::advance_to(double t_end, const std::function<void(const TfmSolver&)>& after_step) {
    const std::vector<double> events = inflow_events();
    const double tiny = 1e-12 * std::max(1.0, std::abs(t_end));
    const auto& n = settings_.numerics;
    while (state_.time < t_end - tiny) {
        check_interrupt_with([&] { return fmt::format("tfm: t = {:.6g} s of {:.6g} s", state_.time, t_end); });
        // The next target: t_end or a jet switching time before it, so no step straddles a jump
        // of the inflow. The remaining interval is split into equal steps no longer than the one
        // the controller wants (as OpenFOAM's Time::adjustDeltaT does for write times), so the
        // last step before a target is never a sliver: a sliver both misreports the step size
        // and perturbs the pressure (the splitting error of the mixture continuity that the
        // pressure corrects within one step gives δp ∝ 1/Δt).
        double target = t_end;
        for (double e : events)
            if (e > state_.time + tiny && e < target) target = e;
        const double remaining = target - state_.time;
        const double want = n.adaptive ? std::min(dt_, stable_dt(state_).dt) : dt_;
        double cap = std::numeric_limits<double>::infinity();
        if (want >= remaining - tiny) cap = remaining;
        else if (n.adaptive && remaining < 4.0 * want) cap = remaining / std::ceil(remaining / want - 1e-9);
        step_within(cap);
        if (cap == remaining && state_.time != target && std::abs(state_.time - target) <= tiny) state_.time = target;
        if (after_step) after_step(*this);
    }
}

double TfmSolver::pressure_drop() const {
    const auto& s = settings_;
    const double p_inlet = s.grid.n(2) > 1 ? 1.5 * row_pressure(0) - 0.5 * row_pressure(1) : row_pressure(0);
    const double p_out = s.bc.face(2, 1).kind == grid::BoundaryKind::PressureOutlet ? s.bc.face(2, 1).pressure : 0.0;
    return p_inlet - p_out - s.phases.rho_g * s.phases.gravity * s.grid.length(2);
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
    grid::CellField eps_s(g, 0.0);
    for (int i = 0; i < g.n(0); ++i)
        for (int k = 0; k < g.n(2); ++k) eps_s[g.cell(i, 0, k)] = g.cell_centre(2, k) < bed_height ? eps_bed : 0.0;
    return initial_state(s, std::move(eps_s), fluidised);
}

TfmState initial_state(const TfmSettings& s, grid::CellField eps_s, bool fluidised) {
    const auto& g = s.grid;
    TfmState st{0.0, std::move(eps_s), grid::CellField(g, s.numerics.theta_initial), grid::CellField(g, 0.0),
                grid::FaceField(g, 0.0), grid::FaceField(g, 0.0)};
    const double rg = s.phases.rho_g, rs = s.phases.rho_s, grav = s.phases.gravity;
    const double p_top = s.bc.face(2, 1).kind == grid::BoundaryKind::PressureOutlet ? s.bc.face(2, 1).pressure : 0.0;
    for (int i = 0; i < g.n(0); ++i) {
        double p = p_top;
        for (int k = g.n(2) - 1; k >= 0; --k) {
            const double e = st.eps_s[g.cell(i, 0, k)];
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
