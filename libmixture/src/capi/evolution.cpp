// C API of the evolution over a step: volume fractions (42), porosity (41),
// compression models (43).
#include <algorithm>

#include "capi/guard.hpp"
#include "rules/compression.hpp"
#include "rules/porosity.hpp"
#include "rules/volume_fraction.hpp"

using mixture::capi::guard;
using mixture::capi::read_array;
using mixture::capi::require_material_count;
using mixture::capi::require_pointer;

extern "C" {

mixture_status mixture_volume_fraction_update(int32_t n_materials, const double* fractions,
                                              const double* bulk_moduli, double div_v, double dt,
                                              double* fractions_out) {
  return guard([&] {
    require_material_count(n_materials, "n_materials");
    const auto f = read_array(n_materials, 1, fractions, "fractions");
    const auto moduli = read_array(n_materials, 1, bulk_moduli, "bulk_moduli");
    require_pointer(fractions_out, "fractions_out");
    const std::vector<double> updated = mixture::volume_fraction_update(f, moduli, div_v, dt);
    std::copy(updated.begin(), updated.end(), fractions_out);
  });
}

mixture_status mixture_porosity_update(double porosity, double effective_pressure_rate, double pore_pressure_rate,
                                       double grain_modulus, double drained_modulus, double div_v, double dt,
                                       double* porosity_out) {
  return guard([&] {
    require_pointer(porosity_out, "porosity_out");
    *porosity_out = mixture::porosity_update(porosity, effective_pressure_rate, pore_pressure_rate, grain_modulus,
                                             drained_modulus, div_v, dt);
  });
}

mixture_status mixture_constituent_density_update(double density, double bulk_modulus, double pressure_increment,
                                                  double* density_out) {
  return guard([&] {
    require_pointer(density_out, "density_out");
    *density_out = mixture::constituent_density_update(density, bulk_modulus, pressure_increment);
  });
}

}  // extern "C"
