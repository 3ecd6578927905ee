// Porosity evolution of the granular material, eq. (41):
//   n' = (1 - n) (p^sG' / K^sG + div v),
//   p^sG' = p^G'' K^sG / K^G_dr + p^fG'        (41)_2,
// pressures positive in compression. SI units: Pa, Pa/s, 1/s, s.
#pragma once

namespace mixture {

/// Rate of the intrinsic grain pressure p^sG' [Pa/s], eq. (41)_2, from the
/// mean effective stress rate p^G'' and the pore pressure rate p^fG'.
double grain_pressure_rate(double effective_pressure_rate, double pore_pressure_rate, double grain_modulus,
                           double drained_modulus);

/// n' [1/s] of eq. (41)_1.
double porosity_rate(double porosity, double grain_pressure_rate, double grain_modulus, double velocity_divergence);

/// Porosity after a step with constant rates: (41)_1 is linear in 1 - n,
///   1 - n(t + dt) = (1 - n) exp(-(p^sG'/K^sG + div v) dt),
/// exactly. INVALID_ARGUMENT if the step would leave (0, 1) (pores closed).
double porosity_update(double porosity, double effective_pressure_rate, double pore_pressure_rate,
                       double grain_modulus, double drained_modulus, double velocity_divergence, double time_step);

}  // namespace mixture
