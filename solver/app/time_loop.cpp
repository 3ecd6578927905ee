#include "app/time_loop.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mmale {
namespace {

// Relative slack under which a step is taken to reach its target exactly.
constexpr double landing_slack = 1e-9;

}  // namespace

TimeLoopState initial_time_loop_state(const TimeControls& controls, double start_time) {
  TimeLoopState state;
  state.time = start_time;
  state.dt = controls.dt;
  return state;
}

TimeLoopState run_time_loop(const TimeControls& controls, double start_time, double output_interval,
                            const TimeLoopCallbacks& callbacks, TimeLoopState from) {
  TimeLoopState state = std::move(from);
  TimeLoopSummary& summary = state.summary;
  double& time = state.time;
  double& dt = state.dt;
  long& next_output = state.next_output;
  int& easy_streak = state.easy_streak;
  summary.interrupted = false;  // a checkpoint of an interrupted run continues
  while (time < controls.end_time) {
    if (callbacks.stop_requested && callbacks.stop_requested()) {
      summary.interrupted = true;
      break;
    }
    const double output_time = output_interval > 0.0 ? start_time + static_cast<double>(next_output) * output_interval
                                                     : controls.end_time;
    const double target = std::min(output_time, controls.end_time);
    const double remaining = target - time;
    double dt_try = dt;
    bool lands = false;
    if (dt_try >= remaining * (1.0 - landing_slack)) {
      dt_try = remaining;
      lands = true;
    } else if (dt_try > 0.5 * remaining) {
      dt_try = 0.5 * remaining;  // two equal steps rather than one and a sliver
    }
    const StepReport report = callbacks.step(dt_try);
    summary.newton_iterations += report.newton_iterations;
    summary.assembly_seconds += report.assembly_seconds;
    summary.solve_seconds += report.solve_seconds;
    if (!report.converged) {
      ++summary.rejected_steps;
      if (callbacks.rejected) callbacks.rejected(time, dt_try, report);
      easy_streak = 0;
      dt = 0.5 * dt_try;
      if (dt < controls.dt_min) {
        std::ostringstream s;
        s.precision(6);
        s << "the step failed at time " << time << " s with dt = " << dt_try << " s; halving it gives " << dt
          << " s < dt_min = " << controls.dt_min << " s; last failure: "
          << (report.message.empty() ? "(no message)" : report.message);
        throw StepFailure(s.str());
      }
      continue;
    }
    time = lands ? target : time + dt_try;
    ++summary.accepted_steps;
    summary.smallest_dt = summary.accepted_steps == 1 ? dt_try : std::min(summary.smallest_dt, dt_try);
    summary.largest_dt = std::max(summary.largest_dt, dt_try);
    const bool reached_output = output_interval == 0.0 || (lands && target == output_time) || time >= controls.end_time;
    if (lands && target == output_time) ++next_output;
    if (callbacks.accepted) callbacks.accepted({summary.accepted_steps, time, dt_try, reached_output, report});
    easy_streak = 2 * report.newton_iterations <= controls.max_newton_iterations ? easy_streak + 1 : 0;
    if (easy_streak >= easy_steps_before_growth && dt_try == dt) {
      dt = std::min(dt * controls.dt_growth, controls.dt_max);
      easy_streak = 0;
    }
    summary.end_time = time;
    if (callbacks.committed) callbacks.committed(state);
  }
  summary.end_time = time;
  return state;
}

}  // namespace mmale
