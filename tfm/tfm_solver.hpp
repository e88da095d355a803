#pragma once
// The two-fluid model with KTGF (docs/physics/tfm.md §5) on the shared staggered grid of core/grid.
// One step (tfm_solver.cpp) is a sequence of named passes:
//   1. ghost-padded copies of the state; strain rate; KTGF closure fields; drag β per face
//   2. momentum predictor + coupled 2×2 face solve (implicit drag)            tfm_momentum.cpp
//   3. gas pressure from the divergence-free mixture flux (core PressureSolver) tfm_pressure.cpp
//   4. solids continuity (TVD) + implicit solids-pressure correction          tfm_solids.cpp
//   5. granular energy (PDE with implicit sinks, or algebraic)                 tfm_theta.cpp
// and a step that produces non-finite values, ε_s outside [0, eps_s_limit], a negative Θ or a
// non-converged linear solve is rejected and retried with half the step; below dt_min (or with a
// fixed dt, or when the Courant limit itself falls below dt_min) the solver throws SolverError
// saying what failed where and what to change (exit status 3).
//
// Step control (tfm_solver.cpp): the step is the smallest of dt_max, 1.2× the previous step, the
// Courant limit cfl·h/|u| of both phases and the Θ-change limit (theta_change_dt: a mixed
// relative/absolute tolerance on ε_sΘ, weighted by the kinetic share of the solids pressure);
// advance_to lands on output and jet switching times in equal steps, and the inflow of a step is
// taken at its mid-time, so a jet injects exactly its volume and no sample falls on a sliver step.
#include <array>
#include <functional>
#include <memory>
#include <string>

#include "closures/drag_law.hpp"
#include "core/grid/pressure_solver.hpp"
#include "tfm/tfm_settings.hpp"
#include "tfm/tfm_state.hpp"

namespace mlf::tfm {

namespace detail {
struct StepWork;
}

// What set the size of an accepted step.
enum class DtLimit {
    MaxStep,        // dt_max
    Growth,         // at most 20 % above the previous step
    CourantGas,     // cfl · h/|u_g| on some face
    CourantSolids,  // cfl · h/|u_s| on some face
    ThetaChange,    // the relative Θ change of the previous step (max_theta_change)
    Landing,        // shortened to land on an output or inflow-switching time
    Rejection,      // halved after a rejected attempt
    Fixed,          // fixed dt
};
inline constexpr std::size_t kDtLimitCount = 8;
const char* to_string(DtLimit limit);  // "max_step", "growth", "courant_gas", ...

struct StepStats {
    long steps = 0;
    long rejected = 0;
    double last_dt = 0.0;
    double min_dt = 0.0;          // smallest accepted step so far
    std::string last_rejection;  // why the last rejected step failed
    std::array<long, kDtLimitCount> limited_by{};  // accepted steps per DtLimit
};

// Why an attempted step failed (empty `what`: it did not) and what to change if no smaller step helps.
struct StepFailure {
    std::string what;
    std::string advice;
};

class TfmSolver {
public:
    explicit TfmSolver(TfmSettings settings);
    ~TfmSolver();
    TfmSolver(TfmSolver&&) noexcept;

    const TfmSettings& settings() const { return settings_; }
    const TfmState& state() const { return state_; }
    void set_state(TfmState state);

    // One accepted step (with rejections inside); returns the dt taken.
    double step();
    // Steps until time t_end, landing on it and on every jet switching time before it (the
    // remaining interval is split into equal steps, never a sliver); calls `after_step` after
    // every accepted step.
    void advance_to(double t_end, const std::function<void(const TfmSolver&)>& after_step = {});

    double dt() const { return dt_; }
    void set_dt(double dt) { dt_ = dt; }
    const StepStats& stats() const { return stats_; }

    // Diagnostics.
    double solids_mass() const;  // Σ ε_s ρ_s V [kg]
    double gas_mass() const;     // Σ ε_g ρ_g V [kg]
    // Pressure drop over the column as the DPM reports it: the inlet-face pressure (linear
    // extrapolation of the two bottom rows) minus the outlet pressure minus the gas head ρ_g g H [Pa].
    double pressure_drop() const;
    // Mean gas pressure over the cell row k [Pa].
    double row_pressure(int k) const;
    // Total solids pressure p_s + p_f per cell of the current state [Pa].
    std::vector<double> solids_pressure() const;

private:
    // Attempts a step of size dt from state_ into `next`; returns "" or the reason it failed.
    StepFailure try_step(double dt, TfmState& next);
    StepFailure check(const TfmState& next) const;
    struct StableStep {
        double dt;
        DtLimit limit;
    };
    StableStep stable_dt(const TfmState& st) const;  // Courant limit of both phases (or dt_max)
    double theta_change_dt(const TfmState& next, double dt) const;
    double step_within(double cap);  // one accepted step no longer than cap
    std::vector<double> inflow_events() const;  // jet start and end times, sorted

    TfmSettings settings_;
    DragLaw drag_;
    TfmState state_;
    std::unique_ptr<detail::StepWork> work_;
    grid::PressureSolver pressure_;
    double dt_;
    DtLimit dt_limit_ = DtLimit::Growth;  // what set dt_
    StepStats stats_;
};

// A bed at rest: ε_s = eps_bed below `bed_height` (0 above), Θ = theta_initial, the gas at the
// inlet's background superficial velocity, the pressure in hydrostatic balance with the bed weight
// carried by the gas above U_mf (a fluidised start) or not (fluidised = false: gas hydrostatic).
TfmState initial_bed(const TfmSettings& s, double bed_height, double eps_bed, bool fluidised);
// The same start for a given solids fraction field: Θ = theta_initial, velocities as initial_bed.
TfmState initial_state(const TfmSettings& s, grid::CellField eps_s, bool fluidised);

}  // namespace mlf::tfm
