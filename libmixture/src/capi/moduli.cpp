// C API of the bulk moduli: Reuss average (39)_1, Biot-Willis (39)_2,
// Gassmann (40).
#include "capi/guard.hpp"
#include "rules/gassmann.hpp"
#include "rules/reuss.hpp"

using mixture::capi::guard;
using mixture::capi::read_array;
using mixture::capi::require_material_count;
using mixture::capi::require_pointer;

extern "C" {

mixture_status mixture_reuss_bulk_modulus(int32_t n_materials, const double* fractions, const double* bulk_moduli,
                                          double* k) {
  return guard([&] {
    require_material_count(n_materials, "n_materials");
    const auto f = read_array(n_materials, 1, fractions, "fractions");
    const auto moduli = read_array(n_materials, 1, bulk_moduli, "bulk_moduli");
    require_pointer(k, "k");
    *k = mixture::reuss_bulk_modulus(f, moduli);
  });
}

mixture_status mixture_biot_willis_coefficient(double drained_modulus, double grain_modulus, double* zeta) {
  return guard([&] {
    require_pointer(zeta, "zeta");
    *zeta = mixture::biot_willis_coefficient(drained_modulus, grain_modulus);
  });
}

mixture_status mixture_gassmann_bulk_modulus(double porosity, double grain_modulus, double fluid_modulus,
                                             double drained_modulus, double* k) {
  return guard([&] {
    require_pointer(k, "k");
    *k = mixture::gassmann_bulk_modulus(porosity, grain_modulus, fluid_modulus, drained_modulus);
  });
}

}  // extern "C"
