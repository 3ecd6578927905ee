// Reuss (iso-stress) average of the bulk moduli of the materials in an
// element, eq. (39)_1: 1/<K> = sum_k f^k / K^k.
#pragma once

#include <span>

namespace mixture {

/// Element bulk modulus <K> [Pa] of eq. (39)_1 from the volume fractions f^k
/// (eq. 21, validated to sum to 1) and the bulk moduli K^k [Pa] (>= 0).
///
/// VOID is a material with K^k = 0 (no stiffness, no mass). It is excluded
/// from the average: with the non-void fraction phi = sum over K^k > 0 of f^k,
///   1/<K> = sum_{K^k > 0} (f^k / phi) / K^k,
/// i.e. <K> is the modulus of the material actually present (void deforms
/// affinely with it, see volume_fraction_update). An all-void element
/// (phi = 0) returns exactly 0. The element stress carried by the present
/// material is scaled by phi (see averages.hpp), so the element's
/// stress-rate stiffness is phi * <K>.
double reuss_bulk_modulus(std::span<const double> fractions, std::span<const double> bulk_moduli);

/// Non-void fraction phi = sum of f^k over the materials with K^k > 0.
double non_void_fraction(std::span<const double> fractions, std::span<const double> bulk_moduli);

}  // namespace mixture
