// C API of the principle of effective stress, eq. (49).
#include <algorithm>

#include "capi/guard.hpp"
#include "rules/effective_stress.hpp"

using mixture::capi::guard;
using mixture::capi::read_array;
using mixture::capi::require_pointer;

namespace {

mixture::StressVector read_stress(const double* values, const char* name) {
  const auto span = read_array(1, 4, values, name);
  mixture::StressVector stress{};
  std::copy(span.begin(), span.end(), stress.begin());
  return stress;
}

}  // namespace

extern "C" {

mixture_status mixture_effective_stress(const double total_stress[4], double pore_pressure, double porosity,
                                        const double pore_fluid_extra_stress[4], double effective_stress[4]) {
  return guard([&] {
    const auto sigma = read_stress(total_stress, "total_stress");
    const auto s_fluid = read_stress(pore_fluid_extra_stress, "pore_fluid_extra_stress");
    require_pointer(effective_stress, "effective_stress");
    const auto out = mixture::effective_stress(sigma, pore_pressure, porosity, s_fluid);
    std::copy(out.begin(), out.end(), effective_stress);
  });
}

mixture_status mixture_total_stress(const double effective_stress[4], double pore_pressure, double porosity,
                                    const double pore_fluid_extra_stress[4], double total_stress[4]) {
  return guard([&] {
    const auto sigma_eff = read_stress(effective_stress, "effective_stress");
    const auto s_fluid = read_stress(pore_fluid_extra_stress, "pore_fluid_extra_stress");
    require_pointer(total_stress, "total_stress");
    const auto out = mixture::total_stress(sigma_eff, pore_pressure, porosity, s_fluid);
    std::copy(out.begin(), out.end(), total_stress);
  });
}

}  // extern "C"
