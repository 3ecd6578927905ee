// The Newton-Raphson iteration of the Lagrangian step (Alg. 1, lines
// 6-16). The step is attempted on a trial copy of the state and committed
// only when Newton converged, so a failed step leaves the state unchanged.
//
// Unknowns: the free nodal velocities v_{n+1} and the element pressures
// p_{n+1}; each iteration solves J delta = -R with the consistent Jacobian.
// Start: the prescribed velocities of t_{n+1}, the free ones of t_n. If a
// prescribed velocity jumps, the predictor (predictor.cpp) is the first
// iteration when it lowers the residual below that start's. Trials are
// judged on their residual alone; the Jacobian is assembled only at an
// iterate Newton goes on from (not at the converged one, nor at rejected
// line-search trials).
//
// Norms in force units: the momentum residual of the free dofs, and each
// element's pressure residual R_p,e weighted by w_e = |int B^T m dV| on x_n
// (the nodal forces a unit pressure error of the element causes), so that
// both fields are measured against the same force reference and neither
// loses its meaning when the stress or the volume change is zero.
//  - Reference F_ref: the larger of the step's first residual and 1e-3 of
//    the force scale (the sum of the elements' internal force norms, the
//    external and inertia forces at the trial), so that a first residual
//    that happens to be tiny does not demand convergence below round-off.
//  - Converged: both residual norms <= residual_tolerance F_ref, and the
//    corrections small: |delta v| <= increment_tolerance max(|v|, |delta v_1|)
//    and |delta p w| <= increment_tolerance max(|p w|, F_ref), delta v_1
//    being the step's first correction (the scale of the step's change of
//    velocity, also from rest); or the residual at round-off (1e-12 of the
//    force scale, e.g. already in equilibrium: no iteration).
//  - Line search (damped Newton) with a watchdog (Chamberlain, Powell,
//    Lemarechal & Pedersen 1982): the merit is |R|^2 (force units) and the
//    Armijo condition merit(alpha) <= (1 - 2e-4 alpha) merit(anchor). A full
//    Newton step that meets it (or whose residual already meets the
//    tolerance: round-off may keep it from decreasing) is taken. One that
//    does not is still taken, relaxed, up to 2 times in a row: the merit may
//    rise before Newton's quadratic phase (K times the second-order volume
//    change of a rotating element in a slender or nearly incompressible
//    body); if the merit has not fallen below the anchor's (the last
//    iterate that met the condition) by then, Newton returns to the anchor
//    and backtracks along its direction, steps 1/2, ..., 1/64. A trial at
//    which an element inverts or a constitutive integration fails is
//    inadmissible. Once Newton had to return to an anchor, the rest of the
//    step is a monotone Armijo line search (no more relaxed steps): relaxed
//    steps that failed once mostly fail again where the iterates cycle
//    between elastic and plastic points. If no step qualifies, the step
//    fails and the driver retries with a smaller dt; a step is never
//    committed at a point that did not decrease the merit.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "fem/core_data.hpp"
#include "fem/element_kinematics.hpp"
#include "fem/time_text.hpp"

namespace mmale::fem {
namespace {

constexpr double round_off = 1e-12;
constexpr double reference_floor = 1e-3;
constexpr double armijo = 1e-4;
constexpr double smallest_damping = 1.0 / 64.0;
constexpr int watchdog_steps = 2;  // relaxed full steps before Newton returns to the anchor

/// sqrt(sum x_i^2) without overflow or underflow for finite x.
class Norm {
 public:
  void add(double x) {
    const double a = std::abs(x);
    if (a == 0.0) return;
    if (a > scale_) {
      sum_ = 1.0 + sum_ * (scale_ / a) * (scale_ / a);
      scale_ = a;
    } else {
      sum_ += (a / scale_) * (a / scale_);
    }
  }
  double value() const { return scale_ * std::sqrt(sum_); }

 private:
  double scale_ = 0.0, sum_ = 0.0;
};

struct Norms {
  double momentum = 0.0, pressure = 0.0;
  double total() const { return std::hypot(momentum, pressure); }
};

Norms residual_norms(const Trial& tr, int n_free, const std::vector<double>& weight) {
  Norm momentum, pressure;
  for (int i = 0; i < n_free; ++i) momentum.add(tr.unknown_residual[i]);
  for (std::size_t e = 0; e < weight.size(); ++e) pressure.add(tr.unknown_residual[n_free + e] * weight[e]);
  return {momentum.value(), pressure.value()};
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", v);
  return text;
}

}  // namespace

bool LagrangianCore::linearization(double dt, std::vector<double>& unknowns, std::vector<double>& residual,
                                   std::vector<double>* jacobian, std::string& message) {
  Data& d = *data_;
  const double t_np1 = d.state.time + dt;
  d.update_activity();
  Trial trial = d.start_trial(t_np1);
  if (unknowns.empty()) {
    unknowns.resize(d.n_unknowns());
    for (std::size_t dof = 0; dof < d.unknown_of_dof.size(); ++dof)
      if (d.unknown_of_dof[dof] >= 0) unknowns[d.unknown_of_dof[dof]] = trial.velocity[dof];
    for (int e = 0; e < d.n_elements; ++e) unknowns[d.n_free + e] = trial.pressure[e];
  }
  for (std::size_t dof = 0; dof < d.unknown_of_dof.size(); ++dof)
    if (d.unknown_of_dof[dof] >= 0) trial.velocity[dof] = unknowns[d.unknown_of_dof[dof]];
  for (int e = 0; e < d.n_elements; ++e) trial.pressure[e] = unknowns[d.n_free + e];
  d.evaluate(trial, dt, t_np1, jacobian != nullptr);
  message = trial.message;
  if (!trial.ok) return false;
  residual = trial.unknown_residual;
  if (jacobian != nullptr) *jacobian = d.system->dense();
  return true;
}

StepReport LagrangianCore::step(double dt) {
  using clock = std::chrono::steady_clock;
  Data& d = *data_;
  StepReport report;
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    report.message = "the time step must be positive and finite";
    return report;
  }
  const TimeControls& tc = d.problem.time;
  const double t_np1 = d.state.time + dt;
  d.update_activity();  // the remap may have filled or emptied elements
  const auto count = [&](clock::time_point start, bool jacobian) {
    const double seconds = std::chrono::duration<double>(clock::now() - start).count();
    report.assembly_seconds += seconds;
    if (!jacobian) return;
    ++report.jacobian_assemblies;
    report.jacobian_seconds += seconds;
  };
  auto evaluate = [&](Trial& tr, bool jacobian) {
    const auto start = clock::now();
    d.evaluate(tr, dt, t_np1, jacobian);
    count(start, jacobian);
  };
  // Pressure weights w_e = |int B^T m dV| on x_n.
  std::vector<double> weight(d.n_elements, 0.0);
  for (int e = 0; e < d.n_elements; ++e) {
    const int n = d.element_size[e];
    const std::array<double, 8> xe = d.element_xy(e, d.state.node_xy);
    const ElementQuadrature q = element_quadrature(d.problem.geometry, n, std::span<const double>(xe.data(), 2 * n));
    std::array<double, 8> divergence{};
    for (int g = 0; g < q.n_points; ++g) {
      const BMatrix b = strain_displacement(d.problem.geometry, n, q.points[g]);
      for (int j = 0; j < 2 * n; ++j) divergence[j] += (b[0][j] + b[1][j] + b[2][j]) * q.points[g].volume;
    }
    Norm w;
    for (int j = 0; j < 2 * n; ++j) w.add(divergence[j]);
    weight[e] = w.value();
  }

  Trial trial = d.start_trial(t_np1);
  std::vector<double> jump;  // of the prescribed velocities: the predictor may start Newton (predictor.cpp)
  const bool jumps = d.prescribed_jump(trial, jump);
  evaluate(trial, !jumps);
  if (!trial.ok) {
    report.message = trial.message;
    return report;
  }
  const Norms first = residual_norms(trial, d.n_free, weight);
  const auto reference = [&](const Trial& tr) { return std::max(first.total(), reference_floor * tr.force_scale); };
  const auto residual_met = [&](const Norms& n, const Trial& tr) {
    const double limit = tc.residual_tolerance * reference(tr);
    return n.momentum <= limit && n.pressure <= limit;
  };
  const auto at_round_off = [&](const Norms& n, const Trial& tr) { return n.total() <= round_off * tr.force_scale; };
  const auto finish = [&](Trial& tr, const Norms& n, int iterations) {
    report.residual_norm = reference(tr) > 0.0 ? n.total() / reference(tr) : 0.0;
    report.newton_iterations = iterations;
    report.converged = d.commit(tr, t_np1, report.message);
  };
  if (!std::isfinite(first.total())) {
    report.message = "the residual is not finite at t = " + time_text(t_np1);
    return report;
  }
  if (at_round_off(first, trial)) {
    finish(trial, first, 0);  // already in equilibrium at t_{n+1}
    return report;
  }

  const int n_unknowns = d.n_unknowns();
  std::vector<double> rhs(n_unknowns), delta(n_unknowns);
  Norms norms = first;
  double first_velocity_correction = 0.0;
  // The watchdog's anchor: the last iterate that met the Armijo condition
  // (or the start), with its Newton direction, while relaxed full steps are
  // tried from it.
  struct Anchor {
    Trial trial;
    Norms norms;
    std::vector<double> delta;
    int relaxed_steps = 0;
  };
  std::optional<Anchor> anchor;
  bool watchdog_armed = true;  // disarmed for the rest of the step once it had to return to its anchor
  const auto merit = [](const Norms& n) { return n.total() * n.total(); };
  const auto apply = [&](const Trial& base, const std::vector<double>& direction, double alpha) {
    Trial next = d.start_trial(t_np1);
    next.velocity = base.velocity;
    next.pressure = base.pressure;
    for (std::size_t dof = 0; dof < d.unknown_of_dof.size(); ++dof)
      if (d.unknown_of_dof[dof] >= 0) next.velocity[dof] += alpha * direction[d.unknown_of_dof[dof]];
    for (int e = 0; e < d.n_elements; ++e) next.pressure[e] += alpha * direction[d.n_free + e];
    return next;
  };
  // Takes the iterate `next` = base + alpha direction: records its
  // corrections, velocity and pressure (in force units), and finishes the
  // step if it converged (then true).
  const auto conclude = [&](Trial& next, const Norms& next_norms, const std::vector<double>& direction, double alpha,
                            int iteration) {
    Norm dv, vv, dpw, pw;
    for (int i = 0; i < d.n_free; ++i) dv.add(alpha * direction[i]);
    for (double v : next.velocity) vv.add(v);
    for (int e = 0; e < d.n_elements; ++e) {
      dpw.add(alpha * direction[d.n_free + e] * weight[e]);
      pw.add(next.pressure[e] * weight[e]);
    }
    if (iteration == 1) first_velocity_correction = dv.value();
    const double velocity_scale = std::max(vv.value(), first_velocity_correction);
    const double pressure_scale = std::max(pw.value(), reference(next));
    const double inc_v = velocity_scale > 0.0 ? dv.value() / velocity_scale : 0.0;
    const double inc_p = pressure_scale > 0.0 ? dpw.value() / pressure_scale : 0.0;
    report.increment_norm = std::max(inc_v, inc_p);
    trial = std::move(next);
    norms = next_norms;
    const double ref = reference(trial);
    report.iterations.push_back({norms.momentum / ref, norms.pressure / ref, inc_v, inc_p, alpha});
    if ((residual_met(norms, trial) && report.increment_norm <= tc.increment_tolerance) ||
        at_round_off(norms, trial)) {
      finish(trial, norms, iteration);
      return true;
    }
    report.residual_norm = norms.total() / ref;
    return false;
  };
  // The Jacobian at the iterate Newton goes on from; a failure there ends the step.
  const auto linearize_iterate = [&](int iteration) {
    evaluate(trial, true);
    if (trial.ok) return true;
    report.newton_iterations = iteration;
    report.message = "Newton iteration " + std::to_string(iteration) + ": Jacobian: " + trial.message;
    return false;
  };
  // The predictor is the first iteration if it lowers the residual below
  // the plain start's; else Newton starts from the plain start.
  int first_iteration = 1;
  if (jumps) {
    Trial rest;
    std::optional<Trial> predicted;
    const auto assembly_start = clock::now();
    const bool linearized = d.prediction_system(dt, t_np1, jump, rest, rhs);
    count(assembly_start, true);
    if (linearized) {
      const auto solve_start = clock::now();
      std::string message;
      const bool solved = d.system->solve(rhs, delta, message);
      report.solve_seconds += std::chrono::duration<double>(clock::now() - solve_start).count();
      if (solved) {
        predicted = d.predicted_trial(rest, delta, t_np1);
        evaluate(*predicted, false);
      }
    }
    const Norms predicted_norms = predicted && predicted->ok ? residual_norms(*predicted, d.n_free, weight) : Norms{};
    if (predicted && predicted->ok && merit(predicted_norms) <= (1.0 - 2.0 * armijo) * merit(norms)) {
      if (conclude(*predicted, predicted_norms, delta, 1.0, 1)) return report;
      first_iteration = 2;
    }
    if (!linearize_iterate(first_iteration - 1)) return report;  // at the predicted iterate or the plain start
  }
  for (int iteration = first_iteration; iteration <= tc.max_newton_iterations; ++iteration) {
    for (int i = 0; i < n_unknowns; ++i) rhs[i] = -trial.unknown_residual[i];
    const auto solve_start = clock::now();
    std::string message;
    const bool solved = d.system->solve(rhs, delta, message);
    report.solve_seconds += std::chrono::duration<double>(clock::now() - solve_start).count();
    if (!solved) {
      report.newton_iterations = iteration;
      report.message = message;
      return report;
    }
    // The full Newton step first.
    Trial next = apply(trial, delta, 1.0);
    evaluate(next, false);
    Norms next_norms = next.ok ? residual_norms(next, d.n_free, weight) : Norms{};
    const double reference_merit = anchor ? merit(anchor->norms) : merit(norms);
    double alpha = 1.0;
    const Trial* base = &trial;
    const std::vector<double>* direction = &delta;
    bool leave_anchor = false;
    const bool decreases = next.ok && (merit(next_norms) <= (1.0 - 2.0 * armijo) * reference_merit ||
                                       residual_met(next_norms, next));
    if (decreases) {
      anchor.reset();
    } else if (next.ok && watchdog_armed && (!anchor || anchor->relaxed_steps < watchdog_steps)) {
      // Watchdog: keep the full step for now, the merit may rise before
      // Newton's quadratic phase (e.g. K times the second-order volume
      // change of a rotating element); it must fall below the anchor's
      // within watchdog_steps full steps, else Newton returns to the anchor.
      if (!anchor) anchor = Anchor{trial, norms, delta, 0};
      ++anchor->relaxed_steps;
    } else {
      // Backtracking (Armijo) from the anchor along its Newton direction,
      // or from this iterate if the full step was inadmissible.
      if (anchor) {
        base = &anchor->trial;
        direction = &anchor->delta;
        watchdog_armed = false;
      }
      const Norms& base_norms = anchor ? anchor->norms : norms;
      std::string failure = next.ok ? "" : next.message;
      bool accepted = false;
      for (alpha = 0.5; alpha >= smallest_damping; alpha *= 0.5) {
        next = apply(*base, *direction, alpha);
        evaluate(next, false);
        if (!next.ok) {
          failure = next.message;
          continue;
        }
        next_norms = residual_norms(next, d.n_free, weight);
        if (merit(next_norms) <= (1.0 - 2.0 * armijo * alpha) * merit(base_norms)) {
          accepted = true;
          break;
        }
        failure = "no step length in [1/64, 1] decreases the residual (" + number(base_norms.total()) + " N/m)";
      }
      if (!accepted) {
        report.newton_iterations = iteration;
        report.message = "Newton iteration " + std::to_string(iteration) + ": line search: " + failure;
        return report;
      }
      leave_anchor = true;  // after the corrections below: direction may be the anchor's
    }
    const bool finished = conclude(next, next_norms, *direction, alpha, iteration);
    if (leave_anchor) anchor.reset();
    if (finished || !linearize_iterate(iteration)) return report;
  }
  report.newton_iterations = tc.max_newton_iterations;
  report.message = "Newton did not converge in " + std::to_string(tc.max_newton_iterations) +
                   " iterations (relative residual " + number(report.residual_norm) + ", increment " +
                   number(report.increment_norm) + ")";
  return report;
}

}  // namespace mmale::fem
