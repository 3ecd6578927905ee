#include "rules/porosity.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/validate.hpp"

namespace mixture {

double grain_pressure_rate(double effective_pressure_rate, double pore_pressure_rate, double grain_modulus,
                           double drained_modulus) {
  require_finite(effective_pressure_rate, "effective_pressure_rate");
  require_finite(pore_pressure_rate, "pore_pressure_rate");
  require_positive_parameter(grain_modulus, "grain_modulus");
  require_positive_parameter(drained_modulus, "drained_modulus");
  return effective_pressure_rate * grain_modulus / drained_modulus + pore_pressure_rate;  // (41)_2
}

double porosity_rate(double porosity, double grain_pressure_rate, double grain_modulus, double velocity_divergence) {
  require_porosity(porosity, "porosity");
  require_finite(grain_pressure_rate, "grain_pressure_rate");
  require_positive_parameter(grain_modulus, "grain_modulus");
  require_finite(velocity_divergence, "velocity_divergence");
  return (1.0 - porosity) * (grain_pressure_rate / grain_modulus + velocity_divergence);  // (41)_1
}

double porosity_update(double porosity, double effective_pressure_rate, double pore_pressure_rate,
                       double grain_modulus, double drained_modulus, double velocity_divergence, double time_step) {
  require_porosity(porosity, "porosity");
  const double p_sG_rate = grain_pressure_rate(effective_pressure_rate, pore_pressure_rate, grain_modulus,
                                               drained_modulus);
  require_finite(velocity_divergence, "velocity_divergence");
  require_finite(time_step, "time_step");
  if (time_step < 0.0) throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, "argument 'time_step' is negative");
  const double exponent = -(p_sG_rate / grain_modulus + velocity_divergence) * time_step;
  const double updated = 1.0 - (1.0 - porosity) * std::exp(exponent);
  if (!(updated > 0.0 && updated < 1.0)) {
    std::ostringstream text;
    text.precision(17);
    text << "porosity update: the step takes the porosity from " << porosity << " to " << updated
         << ", outside (0, 1); reduce 'time_step'";
    throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, text.str());
  }
  return updated;
}

}  // namespace mixture
