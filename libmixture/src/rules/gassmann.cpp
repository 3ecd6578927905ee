#include "rules/gassmann.hpp"

#include <sstream>

#include "common/error.hpp"
#include "common/validate.hpp"

namespace mixture {
namespace {

void require_skeleton(double porosity, double grain_modulus, double fluid_modulus, double drained_modulus) {
  require_porosity(porosity, "porosity");
  require_positive_parameter(grain_modulus, "grain_modulus");
  require_non_negative_parameter(fluid_modulus, "fluid_modulus");
  require_non_negative_parameter(drained_modulus, "drained_modulus");
  const double voigt_bound = (1.0 - porosity) * grain_modulus;
  if (drained_modulus > voigt_bound) {
    std::ostringstream text;
    text.precision(17);
    text << "argument 'drained_modulus' is " << drained_modulus
         << ", must not exceed the Voigt bound (1 - porosity) * grain_modulus = " << voigt_bound;
    throw Error(MIXTURE_ERROR_INVALID_PARAMETER, text.str());
  }
}

}  // namespace

double biot_willis_coefficient(double drained_modulus, double grain_modulus) {
  require_positive_parameter(grain_modulus, "grain_modulus");
  require_non_negative_parameter(drained_modulus, "drained_modulus");
  if (drained_modulus > grain_modulus) {
    throw Error(MIXTURE_ERROR_INVALID_PARAMETER, "argument 'drained_modulus' exceeds 'grain_modulus'");
  }
  return 1.0 - drained_modulus / grain_modulus;  // eq. (39)_2
}

double biot_modulus(double porosity, double grain_modulus, double fluid_modulus, double drained_modulus) {
  require_skeleton(porosity, grain_modulus, fluid_modulus, drained_modulus);
  if (fluid_modulus == 0.0) return 0.0;  // dry pores carry no pressure
  const double zeta = biot_willis_coefficient(drained_modulus, grain_modulus);
  // zeta >= n by the Voigt bound, so both terms are >= 0 and the second > 0.
  return 1.0 / ((zeta - porosity) / grain_modulus + porosity / fluid_modulus);
}

double gassmann_bulk_modulus(double porosity, double grain_modulus, double fluid_modulus, double drained_modulus) {
  const double m = biot_modulus(porosity, grain_modulus, fluid_modulus, drained_modulus);
  const double zeta = biot_willis_coefficient(drained_modulus, grain_modulus);
  return drained_modulus + zeta * zeta * m;  // eq. (40)
}

}  // namespace mixture
