#pragma once
// The two-fluid model with KTGF (REFERENCE.md §5) on the shared staggered grid of core/grid.
// One step (tfm_solver.cpp) is a sequence of named passes:
//   1. ghost-padded copies of the state; strain rate; KTGF closure fields; drag β per face
//   2. momentum predictor + coupled 2×2 face solve (implicit drag)            tfm_momentum.cpp
//   3. gas pressure from the divergence-free mixture flux (core PressureSolver) tfm_pressure.cpp
//   4. solids continuity (TVD) + implicit solids-pressure correction          tfm_solids.cpp
//   5. granular energy (PDE with implicit sinks, or algebraic)                 tfm_theta.cpp
// and a step that produces non-finite values, ε_s outside [0, eps_s_limit], a negative Θ or a
// non-converged linear solve is rejected and retried with half the step; below dt_min (or with a
// fixed dt) the solver throws SolverError saying what to change (exit status 3).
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

struct StepStats {
    long steps = 0;
    long rejected = 0;
    double last_dt = 0.0;
    std::string last_rejection;  // why the last rejected step failed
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
    // Steps until time t_end (the last step is shortened to land on it); calls `after_step` after
    // every accepted step.
    void advance_to(double t_end, const std::function<void(const TfmSolver&)>& after_step = {});

    double dt() const { return dt_; }
    void set_dt(double dt) { dt_ = dt; }
    const StepStats& stats() const { return stats_; }

    // Diagnostics.
    double solids_mass() const;  // Σ ε_s ρ_s V [kg]
    double gas_mass() const;     // Σ ε_g ρ_g V [kg]
    // Mean gas pressure over the cell row k [Pa].
    double row_pressure(int k) const;
    // Total solids pressure p_s + p_f per cell of the current state [Pa].
    std::vector<double> solids_pressure() const;

private:
    // Attempts a step of size dt from state_ into `next`; returns "" or the reason it failed.
    std::string try_step(double dt, TfmState& next);
    std::string check(const TfmState& next) const;
    double stable_dt(const TfmState& st) const;

    TfmSettings settings_;
    DragLaw drag_;
    TfmState state_;
    std::unique_ptr<detail::StepWork> work_;
    grid::PressureSolver pressure_;
    double dt_;
    StepStats stats_;
};

// A bed at rest: ε_s = eps_bed below `bed_height` (0 above), Θ = theta_initial, the gas at the
// inlet's background superficial velocity, the pressure in hydrostatic balance with the bed weight
// carried by the gas above U_mf (a fluidised start) or not (fluidised = false: gas hydrostatic).
TfmState initial_bed(const TfmSettings& s, double bed_height, double eps_bed, bool fluidised);

}  // namespace mlf::tfm
