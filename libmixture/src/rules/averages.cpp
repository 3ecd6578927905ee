#include "rules/averages.hpp"

#include "common/validate.hpp"

namespace mixture {
namespace {

// sum_k f^k q^k: the volume average of a per-material scalar.
double volume_weighted_sum(std::span<const double> fractions, std::span<const double> values) {
  double sum = 0.0;
  for (std::size_t k = 0; k < fractions.size(); ++k) sum += fractions[k] * values[k];
  return sum;
}

}  // namespace

double mixture_pressure(std::span<const double> fractions, std::span<const double> pressures) {
  require_fractions(fractions, "fractions");
  require_same_count(fractions.size(), pressures.size(), "pressures");
  require_finite(pressures, "pressures");
  return volume_weighted_sum(fractions, pressures);  // eq. (37)
}

double mixture_density(std::span<const double> fractions, std::span<const double> densities) {
  require_fractions(fractions, "fractions");
  require_same_count(fractions.size(), densities.size(), "densities");
  require_moduli_or_void(densities, "densities");
  return volume_weighted_sum(fractions, densities);  // eq. (38)
}

StressVector mixture_extra_stress(std::span<const double> fractions, std::span<const double> stresses) {
  require_fractions(fractions, "fractions");
  require_same_count(stress_components * fractions.size(), stresses.size(), "stresses");
  require_finite(stresses, "stresses");
  StressVector s{};
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    for (std::size_t c = 0; c < stress_components; ++c) {
      s[c] += fractions[k] * stresses[stress_components * k + c];  // eq. (36)
    }
  }
  return s;
}

double granular_pressure(double effective_pressure, double pore_pressure) {
  require_finite(effective_pressure, "effective_pressure");
  require_finite(pore_pressure, "pore_pressure");
  return effective_pressure + pore_pressure;
}

double granular_density(double porosity, double grain_density, double fluid_density) {
  require_porosity(porosity, "porosity");
  require_non_negative_parameter(grain_density, "grain_density");
  require_non_negative_parameter(fluid_density, "fluid_density");
  return (1.0 - porosity) * grain_density + porosity * fluid_density;
}

StressVector granular_extra_stress(const StressVector& effective_extra_stress, double porosity,
                                   const StressVector& pore_fluid_extra_stress) {
  require_finite(effective_extra_stress, "effective_extra_stress");
  require_porosity(porosity, "porosity");
  require_finite(pore_fluid_extra_stress, "pore_fluid_extra_stress");
  StressVector s{};
  for (std::size_t c = 0; c < stress_components; ++c) {
    s[c] = effective_extra_stress[c] + porosity * pore_fluid_extra_stress[c];
  }
  return s;
}

}  // namespace mixture
