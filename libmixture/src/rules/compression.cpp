#include "rules/compression.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/validate.hpp"

namespace mixture {

double constituent_density_update(double density, double bulk_modulus, double pressure_increment) {
  require_non_negative_parameter(density, "density");
  require_non_negative_parameter(bulk_modulus, "bulk_modulus");
  require_finite(pressure_increment, "pressure_increment");
  if (bulk_modulus == 0.0) {
    if (density != 0.0) {
      throw Error(MIXTURE_ERROR_INVALID_PARAMETER,
                  "argument 'bulk_modulus' is 0 (void) but 'density' is not 0: void has no mass");
    }
    return 0.0;
  }
  const double updated = density * std::exp(pressure_increment / bulk_modulus);  // eq. (43)
  if (!std::isfinite(updated)) {
    throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, "argument 'pressure_increment' overflows the density");
  }
  return updated;
}

}  // namespace mixture
