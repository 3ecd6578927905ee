// The driver's time loop (Alg. 1, the loop over time steps): steps of dt
// from the start to problem.time.end_time, landing exactly on the output
// times and the end time; a failed step is retried from the unchanged state
// with dt halved, and dt grows back by dt_growth (up to dt_max) after a few
// easy steps. Below dt_min the run stops with a StepFailure. The loop's
// state is explicit (TimeLoopState), so that a restart continues it exactly.
#pragma once

#include <functional>
#include <stdexcept>

#include "fem/simulation.hpp"
#include "model/problem.hpp"

namespace mmale {

/// Thrown when dt falls below dt_min; the message names the time, the dt
/// and the last failure.
class StepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AcceptedStep {
  int step = 0;            ///< 1, 2, ... accepted steps
  double time = 0.0;       ///< after the step [s]
  double dt = 0.0;         ///< the step taken [s]
  bool output_time = false;  ///< an output time (or the end) was reached
  StepReport report;
};

struct TimeLoopSummary {
  int accepted_steps = 0;
  int rejected_steps = 0;
  long newton_iterations = 0;  ///< over accepted and rejected attempts
  double assembly_seconds = 0.0, solve_seconds = 0.0;
  double smallest_dt = 0.0, largest_dt = 0.0;  ///< of the accepted steps
  double end_time = 0.0;
  bool interrupted = false;  ///< stopped early by stop_requested
};

/// Everything the loop carries from one step to the next: what a checkpoint
/// holds so that a restarted run takes the same steps as an uninterrupted one.
struct TimeLoopState {
  double time = 0.0;
  double dt = 0.0;        ///< the nominal step (the step taken may be shorter to land on a target)
  long next_output = 1;   ///< index k of the next output time start + k * interval
  int easy_streak = 0;    ///< consecutive easy steps since dt last changed
  TimeLoopSummary summary;
};

/// The state of a run that has not stepped yet.
TimeLoopState initial_time_loop_state(const TimeControls& controls, double start_time);

struct TimeLoopCallbacks {
  /// Attempts a step of dt from the current state (Simulation::step).
  std::function<StepReport(double dt)> step;
  std::function<void(const AcceptedStep&)> accepted;
  /// A failed attempt at `time` with `dt`; the next attempt uses dt / 2.
  std::function<void(double time, double dt, const StepReport&)> rejected;
  /// Asked before every attempt: true ends the loop there (interrupted).
  std::function<bool()> stop_requested;
  /// After each accepted step, with the loop's state for the next one.
  std::function<void(const TimeLoopState&)> committed;
};

/// Consecutive easy steps (converged in at most half the allowed Newton
/// iterations) after which dt grows.
inline constexpr int easy_steps_before_growth = 3;

/// Runs from `from` (initial_time_loop_state or a checkpoint's) to
/// controls.end_time, with output times start_time + k * output_interval
/// (0: every step is an output time). Returns the state it stopped in.
TimeLoopState run_time_loop(const TimeControls& controls, double start_time, double output_interval,
                            const TimeLoopCallbacks& callbacks, TimeLoopState from);
/// A run from the start: the summary of run_time_loop from the initial state.
inline TimeLoopSummary run_time_loop(const TimeControls& controls, double start_time, double output_interval,
                                     const TimeLoopCallbacks& callbacks) {
  return run_time_loop(controls, start_time, output_interval, callbacks,
                       initial_time_loop_state(controls, start_time))
      .summary;
}

}  // namespace mmale
