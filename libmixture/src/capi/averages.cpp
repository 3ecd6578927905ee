// C API of the element averages, eqs. (36)-(38).
#include <algorithm>

#include "capi/guard.hpp"
#include "rules/averages.hpp"

using mixture::capi::guard;
using mixture::capi::read_array;
using mixture::capi::require_material_count;
using mixture::capi::require_pointer;

extern "C" {

mixture_status mixture_average_pressure(int32_t n_materials, const double* fractions, const double* pressures,
                                        double* p) {
  return guard([&] {
    require_material_count(n_materials, "n_materials");
    const auto f = read_array(n_materials, 1, fractions, "fractions");
    const auto values = read_array(n_materials, 1, pressures, "pressures");
    require_pointer(p, "p");
    *p = mixture::mixture_pressure(f, values);
  });
}

mixture_status mixture_average_density(int32_t n_materials, const double* fractions, const double* densities,
                                       double* rho) {
  return guard([&] {
    require_material_count(n_materials, "n_materials");
    const auto f = read_array(n_materials, 1, fractions, "fractions");
    const auto values = read_array(n_materials, 1, densities, "densities");
    require_pointer(rho, "rho");
    *rho = mixture::mixture_density(f, values);
  });
}

mixture_status mixture_average_extra_stress(int32_t n_materials, const double* fractions, const double* stresses,
                                            double s[4]) {
  return guard([&] {
    require_material_count(n_materials, "n_materials");
    const auto f = read_array(n_materials, 1, fractions, "fractions");
    const auto values = read_array(n_materials, 4, stresses, "stresses");
    require_pointer(s, "s");
    const mixture::StressVector average = mixture::mixture_extra_stress(f, values);
    std::copy(average.begin(), average.end(), s);
  });
}

mixture_status mixture_granular_density(double porosity, double grain_density, double fluid_density, double* rho) {
  return guard([&] {
    require_pointer(rho, "rho");
    *rho = mixture::granular_density(porosity, grain_density, fluid_density);
  });
}

}  // extern "C"
