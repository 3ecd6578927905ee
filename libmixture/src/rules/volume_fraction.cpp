#include "rules/volume_fraction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/validate.hpp"
#include "rules/reuss.hpp"

namespace mixture {
namespace {

constexpr int max_newton_iterations = 200;

// Newton on dp stops at a relative step of newton_tolerance or when the
// log-volume residual is below residual_tolerance.
constexpr double newton_tolerance = 1e-14;
constexpr double residual_tolerance = 1e-15;

// g(dp) = log sum_k (f^k/phi) exp(-dp/K^k) - theta over the present
// materials (log-sum-exp shifted against overflow) and its slope dg/d(dp).
struct Residual {
  double value;
  double slope;
};

Residual log_volume_residual(std::span<const double> fractions, std::span<const double> bulk_moduli, double phi,
                             double theta, double dp) {
  double shift = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    if (bulk_moduli[k] > 0.0 && fractions[k] > 0.0) {
      shift = std::max(shift, std::log(fractions[k] / phi) - dp / bulk_moduli[k]);
    }
  }
  double sum = 0.0;
  double weighted_compliance = 0.0;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    if (bulk_moduli[k] > 0.0 && fractions[k] > 0.0) {
      const double w = std::exp(std::log(fractions[k] / phi) - dp / bulk_moduli[k] - shift);
      sum += w;
      weighted_compliance += w / bulk_moduli[k];
    }
  }
  return {shift + std::log(sum) - theta, -weighted_compliance / sum};
}

void require_step(double velocity_divergence, double time_step) {
  require_finite(velocity_divergence, "velocity_divergence");
  require_finite(time_step, "time_step");
  if (time_step < 0.0) throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, "argument 'time_step' is negative");
  require_finite(velocity_divergence * time_step, "velocity_divergence * time_step");
}

}  // namespace

std::vector<double> volume_fraction_rate(std::span<const double> fractions, std::span<const double> bulk_moduli,
                                         double velocity_divergence) {
  const double k_mix = reuss_bulk_modulus(fractions, bulk_moduli);
  require_finite(velocity_divergence, "velocity_divergence");
  std::vector<double> rate(fractions.size(), 0.0);
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    if (bulk_moduli[k] > 0.0) rate[k] = fractions[k] * (k_mix / bulk_moduli[k] - 1.0) * velocity_divergence;
  }
  return rate;
}

double homogeneous_pressure_increment(std::span<const double> fractions, std::span<const double> bulk_moduli,
                                      double velocity_divergence, double time_step) {
  const double phi = non_void_fraction(fractions, bulk_moduli);
  require_step(velocity_divergence, time_step);
  if (phi == 0.0) return 0.0;
  const double theta = velocity_divergence * time_step;
  // Linearised (35) as the start; Newton on the convex decreasing residual.
  double dp = -reuss_bulk_modulus(fractions, bulk_moduli) * theta;
  for (int iteration = 0; iteration < max_newton_iterations; ++iteration) {
    const Residual r = log_volume_residual(fractions, bulk_moduli, phi, theta, dp);
    const double step = -r.value / r.slope;
    dp += step;
    if (std::abs(step) <= newton_tolerance * std::abs(dp) || std::abs(r.value) <= residual_tolerance) {
      return dp;
    }
  }
  throw Error(MIXTURE_ERROR_NOT_CONVERGED, "volume fraction update: the pressure increment did not converge");
}

std::vector<double> volume_fraction_update(std::span<const double> fractions, std::span<const double> bulk_moduli,
                                           double velocity_divergence, double time_step) {
  const double dp = homogeneous_pressure_increment(fractions, bulk_moduli, velocity_divergence, time_step);
  const double phi = non_void_fraction(fractions, bulk_moduli);
  std::vector<double> updated(fractions.begin(), fractions.end());
  if (phi == 0.0) return updated;
  const double theta = velocity_divergence * time_step;
  std::size_t largest = 0;
  double others = 0.0;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    if (bulk_moduli[k] > 0.0 && fractions[k] > 0.0) {
      updated[k] = std::exp(std::log(fractions[k]) - dp / bulk_moduli[k] - theta);
      if (bulk_moduli[largest] == 0.0 || updated[k] > updated[largest]) largest = k;
    }
  }
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    if (bulk_moduli[k] > 0.0 && k != largest) others += updated[k];
  }
  // The present materials keep their share phi; the largest absorbs rounding.
  updated[largest] = std::clamp(phi - others, 0.0, 1.0);
  return updated;
}

}  // namespace mixture
