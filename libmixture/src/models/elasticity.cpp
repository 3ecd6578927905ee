#include "models/elasticity.hpp"

#include <string>

#include "common/error.hpp"
#include "models/tensor.hpp"

namespace mixture {

IsotropicElasticity read_isotropic_elasticity(const ParameterValues& values) {
  const double young = values("young_modulus");
  const double poisson = values("poisson_ratio");
  return {young / (3.0 * (1.0 - 2.0 * poisson)), young / (2.0 * (1.0 + poisson))};
}

Tensor4 elastic_trial_stress(const IsotropicElasticity& elasticity, const Tensor4& stress_n, const StepInput& step) {
  const Tensor4 eps = strain_increment(step);
  return stress_n + (elasticity.bulk * trace(eps)) * identity_tensor + (2.0 * elasticity.shear) * deviator(eps);
}

Tensor4 IsotropicSolid::elastic_step(const Tensor4& stress_n, const StepInput& step, Tangent* tangent) const {
  if (tangent != nullptr) *tangent = isotropic_tangent(elasticity_.bulk, elasticity_.shear);
  return elastic_trial_stress(elasticity_, stress_n, step);
}

std::optional<Tangent> IsotropicSolid::predictor_compliance() const {
  Tangent c{};
  const double off = 1.0 / (9.0 * elasticity_.bulk) - 1.0 / (6.0 * elasticity_.shear);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = off + (i == j ? 0.5 / elasticity_.shear : 0.0);
  c[3][3] = 1.0 / elasticity_.shear;
  return c;
}

double IsotropicPlasticSolid::start_plastic_strain(std::span<const double> state_n) const {
  if (!(state_n[0] >= 0.0)) {
    throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, std::string(name()) + ": state 'equivalent_plastic_strain' is " +
                                                    std::to_string(state_n[0]) + ", must be >= 0");
  }
  return state_n[0];
}

}  // namespace mixture
