#include "rules/reuss.hpp"

#include "common/validate.hpp"

namespace mixture {

double non_void_fraction(std::span<const double> fractions, std::span<const double> bulk_moduli) {
  require_fractions(fractions, "fractions");
  require_same_count(fractions.size(), bulk_moduli.size(), "bulk_moduli");
  require_moduli_or_void(bulk_moduli, "bulk_moduli");
  double phi = 0.0;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    if (bulk_moduli[k] > 0.0) phi += fractions[k];
  }
  return phi;
}

double reuss_bulk_modulus(std::span<const double> fractions, std::span<const double> bulk_moduli) {
  const double phi = non_void_fraction(fractions, bulk_moduli);
  if (phi == 0.0) return 0.0;  // all void: no stiffness
  double compliance = 0.0;     // sum (f^k / phi) / K^k, eq. (39)_1
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    if (bulk_moduli[k] > 0.0) compliance += (fractions[k] / phi) / bulk_moduli[k];
  }
  return 1.0 / compliance;
}

}  // namespace mixture
