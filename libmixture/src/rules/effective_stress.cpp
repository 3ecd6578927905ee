#include "rules/effective_stress.hpp"

#include "common/validate.hpp"

namespace mixture {
namespace {

// sigma + sign * (-p I + n s^fG): sign = +1 gives (49), -1 its inverse.
StressVector add_pore_fluid_stress(const StressVector& stress, const char* stress_name, double pore_pressure,
                                   double porosity, const StressVector& pore_fluid_extra_stress, double sign) {
  require_finite(stress, stress_name);
  require_finite(pore_pressure, "pore_pressure");
  require_porosity(porosity, "porosity");
  require_finite(pore_fluid_extra_stress, "pore_fluid_extra_stress");
  constexpr StressVector identity{1.0, 1.0, 1.0, 0.0};
  StressVector out{};
  for (std::size_t c = 0; c < stress_components; ++c) {
    out[c] = stress[c] + sign * (-pore_pressure * identity[c] + porosity * pore_fluid_extra_stress[c]);
  }
  return out;
}

}  // namespace

StressVector effective_stress(const StressVector& total_stress, double pore_pressure, double porosity,
                              const StressVector& pore_fluid_extra_stress) {
  return add_pore_fluid_stress(total_stress, "total_stress", pore_pressure, porosity, pore_fluid_extra_stress, -1.0);
}

StressVector total_stress(const StressVector& effective_stress, double pore_pressure, double porosity,
                          const StressVector& pore_fluid_extra_stress) {
  return add_pore_fluid_stress(effective_stress, "effective_stress", pore_pressure, porosity, pore_fluid_extra_stress,
                               1.0);
}

}  // namespace mixture
