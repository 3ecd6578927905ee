// Compression models of the constituents, eq. (43): rho' = (rho / K) p',
// with p the pressure the constituent responds to (<p> for the bulk solid
// and fluid, p^sG for the grains, p^fG for the pore fluid).
#pragma once

namespace mixture {

/// Density [kg/m^3] after a pressure increment dp [Pa] for constant K [Pa]:
/// the exact solution of (43), rho = rho_0 exp(dp / K). Void (rho = 0,
/// K = 0) stays void.
double constituent_density_update(double density, double bulk_modulus, double pressure_increment);

}  // namespace mixture
