#include "models/hypoplastic_substepping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.hpp"
#include "models/hypoplastic_tensor.hpp"
#include "models/intergranular_strain.hpp"

namespace mixture::hypoplastic {
namespace {

/// The work budget of one step: accepted plus rejected substeps. Typical
/// steps take 1-50; the budget bounds the time of a step (and of its
/// tangent's replays) whatever the tolerance and minimum substep.
constexpr int maximum_substeps = 100000;

/// Why a substep was not admissible: a stage crossed into tension or out of
/// the domain of F (the tension cut-off applies), or reached a state where
/// the rates are not defined at all: void ratio <= 0, non-finite values
/// (e.g. a mean pressure so large that e_i(p) underflows to 0).
enum class Inadmissible { tension, undefined };

/// Every entry of a state (or of a rate: the same type) finite.
bool finite(const State& y) {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(y.stress[i]) || !std::isfinite(y.intergranular_strain[i])) return false;
  return std::isfinite(y.void_ratio);
}

void add_scaled(State& y, double s, const Rate& k) {
  y.stress = axpy(y.stress, s, k.stress);
  y.void_ratio += s * k.void_ratio;
  y.intergranular_strain = axpy(y.intergranular_strain, s, k.intergranular_strain);
}

/// dy/ds; after the loss of contact the stress is frozen and only e and
/// delta evolve. False, with the reason, where y is not admissible.
bool stage_rate(const Constants& c, const State& y, const Tensor4& de, bool contact_lost, Rate& k,
                Inadmissible& reason) {
  reason = Inadmissible::undefined;
  if (!finite(y) || !(y.void_ratio > 0.0)) return false;
  if (!contact_lost) {
    if (!material_rate(c, y, de, k)) {
      reason = Inadmissible::tension;
      return false;
    }
    return finite(k);
  }
  k.stress = Tensor4{};
  k.void_ratio = (1.0 + y.void_ratio) * trace(de);
  k.intergranular_strain = c.parameters.use_intergranular_strain
                               ? intergranular_strain_evolution(c.parameters, y.intergranular_strain, de)
                               : Tensor4{};
  return finite(k);
}

void lose_contact(const Constants& c, State& y) { y.stress = scaled(-c.parameters.minimum_pressure, identity); }

/// Relative size of the difference of two solutions, see the header.
double relative_error(const Constants& c, const State& y, const Rate& difference) {
  const Parameters& p = c.parameters;
  const double stress_scale = std::max(norm(y.stress), std::sqrt(3.0) * p.minimum_pressure);
  double error = std::max(norm(difference.stress) / stress_scale, std::abs(difference.void_ratio) / y.void_ratio);
  if (p.use_intergranular_strain) error = std::max(error, norm(difference.intergranular_strain) / p.R);
  return error;
}

/// One Bogacki-Shampine 3(2) step of size h from (y, k1 = rate(y)): the
/// third-order solution y3, k4 = rate(y3) and the relative local error of
/// the embedded second-order solution. False, with the reason, if a stage
/// is not admissible.
bool bogacki_shampine_step(const Constants& c, const State& y, const Rate& k1, const Tensor4& de, double h,
                           bool contact_lost, State& y3, Rate& k4, double& error, Inadmissible& reason) {
  Rate k2, k3;
  State stage = y;
  add_scaled(stage, 0.5 * h, k1);
  if (!stage_rate(c, stage, de, contact_lost, k2, reason)) return false;
  stage = y;
  add_scaled(stage, 0.75 * h, k2);
  if (!stage_rate(c, stage, de, contact_lost, k3, reason)) return false;
  y3 = y;
  add_scaled(y3, h * 2.0 / 9.0, k1);
  add_scaled(y3, h / 3.0, k2);
  add_scaled(y3, h * 4.0 / 9.0, k3);
  if (!stage_rate(c, y3, de, contact_lost, k4, reason)) return false;
  // y2 - y3 = h (5/72 k1 - 1/12 k2 - 1/9 k3 + 1/8 k4)
  Rate difference{};
  add_scaled(difference, h * 5.0 / 72.0, k1);
  add_scaled(difference, -h / 12.0, k2);
  add_scaled(difference, -h / 9.0, k3);
  add_scaled(difference, h / 8.0, k4);
  error = relative_error(c, y3, difference);
  reason = Inadmissible::undefined;
  return std::isfinite(error);
}

/// Substep size factor after a rejected substep of error `error` > tol. The
/// embedded error is ~h^3 where the solution is smooth; where it is not
/// (rho^beta_r at delta -> 0, the switch of delta^:D) it falls more slowly,
/// and after a second rejection of the same substep the exponent observed
/// between the two trials, in [1, 3], predicts the size instead.
double rejection_factor(double tolerance, double error, double h, double previous_error, double previous_h) {
  double order = 3.0;
  if (previous_error > error && previous_h > h) {
    order = std::clamp(std::log(previous_error / error) / std::log(previous_h / h), 1.0, 3.0);
  }
  return std::clamp(0.9 * std::pow(tolerance / error, 1.0 / order), 0.05, 0.9);
}

[[noreturn]] void fail(const Constants& c, double s, double h, double error) {
  std::ostringstream text;
  text << "hypoplastic: adaptive substepping did not converge at s = " << s << " of the step: a substep of "
       << h << " (minimum_substep = " << c.parameters.minimum_substep << ") has relative local error " << error
       << " > integration_tolerance = " << c.parameters.integration_tolerance
       << "; reduce the step or raise integration_tolerance";
  throw Error(MIXTURE_ERROR_NOT_CONVERGED, text.str());
}

[[noreturn]] void fail_undefined(const Constants& c, double s, const State& y) {
  const LimitVoidRatios limits = limit_void_ratios(c.parameters, mean_pressure(y.stress));
  std::ostringstream text;
  text << "hypoplastic: the step leads to states where the model is not defined (void ratio <= 0 or non-finite "
          "rates) from s = "
       << s << " of the step, at mean pressure " << mean_pressure(y.stress) << " Pa and void ratio " << y.void_ratio
       << " (limit void ratios e_d, e_c, e_i at that pressure: " << limits.e_d << ", " << limits.e_c << ", "
       << limits.e_i << "); reduce the step or check the state";
  throw Error(MIXTURE_ERROR_NOT_CONVERGED, text.str());
}

}  // namespace

State integrate_adaptive(const Constants& c, const State& start, const Tensor4& strain_increment,
                         SubstepPlan* plan, SubstepStatistics* statistics) {
  const Parameters& p = c.parameters;
  if (plan != nullptr) {
    plan->sizes.clear();
    plan->contact_lost_after = -1;
  }
  SubstepStatistics counts;
  State y = start;
  Rate k1;
  bool contact_lost = false;
  Inadmissible reason = Inadmissible::undefined;
  if (!stage_rate(c, y, strain_increment, contact_lost, k1, reason)) {
    if (reason == Inadmissible::undefined) fail_undefined(c, 0.0, y);
    throw Error(MIXTURE_ERROR_INTERNAL, "hypoplastic: integration started from an inadmissible stress");
  }
  double s = 0.0;
  double h = 1.0;
  // the last rejected trial of the current substep (error 0: none)
  double rejected_error = 0.0, rejected_h = 0.0;
  State y3;
  Rate k4;
  while (s < 1.0) {
    if (counts.accepted + counts.rejected >= maximum_substeps) {
      std::ostringstream text;
      text << "hypoplastic: the step needs more than " << maximum_substeps << " substeps (at s = " << s
           << " of the step, substep " << h << "); reduce the step, or raise integration_tolerance or minimum_substep";
      throw Error(MIXTURE_ERROR_NOT_CONVERGED, text.str());
    }
    h = std::min(h, 1.0 - s);
    double error = std::numeric_limits<double>::infinity();
    const bool admissible =
        bogacki_shampine_step(c, y, k1, strain_increment, h, contact_lost, y3, k4, error, reason);
    if (admissible && error <= p.integration_tolerance) {
      y = y3;
      k1 = k4;
      s = h >= 1.0 - s ? 1.0 : s + h;
      ++counts.accepted;
      if (plan != nullptr) plan->sizes.push_back(h);
      rejected_error = 0.0;
      const double growth = error > 0.0 ? 0.9 * std::cbrt(p.integration_tolerance / error) : 4.0;
      // Never below minimum_substep: an accepted substep used to shrink the
      // next one by up to 0.2 each time, down to 1e-106 of the step.
      h = std::max(h * std::clamp(growth, 0.2, 4.0), p.minimum_substep);
      continue;
    }
    ++counts.rejected;
    if (h <= p.minimum_substep) {
      if (admissible) fail(c, s, h, error);
      if (reason == Inadmissible::undefined) fail_undefined(c, s, y);
      // Tension cut-off: the skeleton loses contact for the rest of the step.
      lose_contact(c, y);
      contact_lost = true;
      rejected_error = 0.0;
      if (plan != nullptr) plan->contact_lost_after = static_cast<int>(plan->sizes.size());
      if (!stage_rate(c, y, strain_increment, contact_lost, k1, reason)) fail_undefined(c, s, y);
      continue;
    }
    double shrink = 0.25;
    if (admissible) {
      shrink = rejection_factor(p.integration_tolerance, error, h, rejected_error, rejected_h);
      rejected_error = error;
      rejected_h = h;
    } else {
      rejected_error = 0.0;
    }
    h = std::max(h * shrink, p.minimum_substep);
  }
  if (statistics != nullptr) *statistics = counts;
  return y;
}

State integrate_planned(const Constants& c, const State& start, const Tensor4& strain_increment,
                        const SubstepPlan& plan) {
  State y = start;
  Rate k1;
  bool contact_lost = false;
  Inadmissible reason = Inadmissible::undefined;
  if (!stage_rate(c, y, strain_increment, contact_lost, k1, reason)) {
    throw Error(MIXTURE_ERROR_INTERNAL, "hypoplastic: integration started from an inadmissible stress");
  }
  const auto lose_contact_at = [&](double s) {
    lose_contact(c, y);
    contact_lost = true;
    if (!stage_rate(c, y, strain_increment, contact_lost, k1, reason)) fail_undefined(c, s, y);
  };
  State y3;
  Rate k4;
  double error = 0.0, s = 0.0;
  for (std::size_t i = 0; i < plan.sizes.size(); ++i) {
    if (!contact_lost && static_cast<int>(i) == plan.contact_lost_after) lose_contact_at(s);
    const double h = plan.sizes[i];
    if (!bogacki_shampine_step(c, y, k1, strain_increment, h, contact_lost, y3, k4, error, reason)) {
      if (contact_lost || reason == Inadmissible::undefined) fail_undefined(c, s, y);
      lose_contact_at(s);
      if (!bogacki_shampine_step(c, y, k1, strain_increment, h, contact_lost, y3, k4, error, reason))
        fail_undefined(c, s, y);
    }
    y = y3;
    k1 = k4;
    s += h;
  }
  return y;
}

}  // namespace mixture::hypoplastic
