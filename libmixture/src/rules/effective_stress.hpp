// Principle of effective stress for a saturated grain-fluid mixture,
// eqs. (48)-(49), with the paper's signs: tension positive for stresses,
// pressure positive in compression, sigma = -p I + s (eq. 3):
//   sigma^G = sigma^G' - p^fG I + n^G s^fG                        (49)
// (Terzaghi form, no Biot coefficient; with s^fG = 0 it is eq. 48).
#pragma once

#include "rules/stress_vector.hpp"

namespace mixture {

/// sigma^G' = sigma^G + p^fG I - n^G s^fG, eq. (49) solved for sigma^G'.
StressVector effective_stress(const StressVector& total_stress, double pore_pressure, double porosity,
                              const StressVector& pore_fluid_extra_stress);

/// sigma^G = sigma^G' - p^fG I + n^G s^fG, eq. (49).
StressVector total_stress(const StressVector& effective_stress, double pore_pressure, double porosity,
                          const StressVector& pore_fluid_extra_stress);

}  // namespace mixture
