// Bulk modulus of the fluid-saturated granular material G, eqs. (39)_2-(40).
//
// Variables (all SI, Pa except the porosity):
//   n      porosity n^G = pi^fG of eq. (31), in (0, 1)
//   K_sG   intrinsic bulk modulus of the grains (solid phase sG), > 0
//   K_fG   intrinsic bulk modulus of the pore fluid (fluid phase fG), >= 0;
//          0 means dry (empty) pores
//   K_dr   bulk modulus of the drained granular skeleton K^G_dr (the paper
//          writes K^G_d in (39)_2 and K^G_dr in (40); both are the drained
//          modulus), 0 <= K_dr <= (1 - n) K_sG (Voigt bound of the skeleton)
#pragma once

namespace mixture {

/// Biot-Willis coefficient zeta^G = 1 - K_dr / K_sG, eq. (39)_2.
double biot_willis_coefficient(double drained_modulus, double grain_modulus);

/// Biot modulus M with 1/M = (zeta - n)/K_sG + n/K_fG (the denominator of
/// (40) divided by K_dr); +infinity is never returned: dry pores (K_fG = 0)
/// give M = 0.
double biot_modulus(double porosity, double grain_modulus, double fluid_modulus, double drained_modulus);

/// Gassmann modulus K^G of eq. (40), evaluated as K^G = K_dr + zeta^2 M,
/// which equals (40) after multiplying out K_dr and stays finite for
/// K_dr -> 0 (suspension: Reuss average of grains and fluid) and for
/// K_fG -> 0 (dry: K^G = K_dr).
double gassmann_bulk_modulus(double porosity, double grain_modulus, double fluid_modulus, double drained_modulus);

}  // namespace mixture
