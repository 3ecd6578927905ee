#include "models/von_mises.hpp"

#include <array>
#include <cmath>

#include "models/elasticity.hpp"
#include "models/tensor.hpp"

namespace mixture {
namespace {

constexpr std::array<ParameterSpec, 4> parameters{
    young_modulus_spec, poisson_ratio_spec,
    ParameterSpec{"yield_stress", "Pa", required, 0.0, infinity, false, false,
                  "initial uniaxial yield stress sigma_y (= sqrt(3) c_u for undrained soil)"},
    ParameterSpec{"hardening_modulus", "Pa", 0.0, 0.0, infinity, true, false,
                  "linear isotropic hardening modulus H: sigma_y + H alpha"}};

class VonMises final : public IsotropicPlasticSolid {
 public:
  VonMises(IsotropicElasticity elasticity, double yield_stress, double hardening)
      : IsotropicPlasticSolid(elasticity), yield_stress_(yield_stress), hardening_(hardening) {}

  std::string_view name() const noexcept override { return "von_mises"; }

  void integrate(const StepInput& step, const Tensor4& stress_n, std::span<const double> state_n,
                 Tensor4& stress_np1, std::span<double> state_np1, Tangent* tangent) const override {
    const double g = elasticity_.shear, k = elasticity_.bulk;
    const double alpha_n = start_plastic_strain(state_n);
    const Tensor4 trial = elastic_step(stress_n, step, tangent);
    const Tensor4 s_trial = deviator(trial);
    const double q_trial = std::sqrt(1.5) * norm(s_trial);  // von Mises equivalent stress
    const double yield = yield_stress_ + hardening_ * alpha_n;
    if (q_trial - yield <= 0.0) {  // elastic step
      stress_np1 = trial;
      state_np1[0] = alpha_n;
      return;
    }
    // Radial return: q = q_trial - 3 G dgamma = sigma_y(alpha_n + dgamma).
    const double dgamma = (q_trial - yield) / (3.0 * g + hardening_);
    const double theta = 1.0 - 3.0 * g * dgamma / q_trial;  // s = theta s_trial
    const double mean = trace(trial) / 3.0;
    stress_np1 = theta * s_trial + mean * identity_tensor;
    state_np1[0] = alpha_n + dgamma;
    if (tangent != nullptr) {
      // D = K I(x)I + 2 G theta I_dev - 2 G (3G/(3G+H) - (1 - theta)) n(x)n.
      const Tensor4 n = (1.0 / norm(s_trial)) * s_trial;
      Tangent d{};
      add_dyad(d, k, identity_tensor, identity_tensor);
      add_deviatoric_projector(d, 2.0 * g * theta);
      add_dyad(d, -2.0 * g * (3.0 * g / (3.0 * g + hardening_) - (1.0 - theta)), n, n);
      *tangent = d;
    }
  }

  // After a remap: alpha >= 0, and a stress outside the yield surface at
  // that alpha has its deviator scaled back radially onto it, q = sigma_y +
  // H alpha (pressure kept; alpha is not incremented: no plastic flow).
  void project_state(Tensor4& stress, std::span<double> state) const override {
    project_plastic_strain(state);
    const Tensor4 s = deviator(stress);
    const double q = std::sqrt(1.5) * norm(s);
    const double yield = yield_stress_ + hardening_ * state[0];
    if (q > yield) stress = (yield / q) * s + (trace(stress) / 3.0) * identity_tensor;
  }

 private:
  double yield_stress_;
  double hardening_;
};

}  // namespace

std::span<const ParameterSpec> von_mises_parameters() noexcept { return parameters; }

std::unique_ptr<Model> make_von_mises(const ParameterValues& values) {
  return std::make_unique<VonMises>(read_isotropic_elasticity(values), values("yield_stress"),
                                    values("hardening_modulus"));
}

}  // namespace mixture
