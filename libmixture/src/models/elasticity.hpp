// Isotropic linear elasticity shared by the bulk-solid models: the moduli
// from Young's modulus and Poisson's ratio, the parameter specifications of
// that pair, the hypoelastic trial stress sigma_n + D^e : (d dt), and the
// base classes of the models built on it (linear_elastic; von_mises,
// drucker_prager).
#pragma once

#include <array>
#include <limits>
#include <span>

#include "models/model.hpp"
#include "models/parameters.hpp"

namespace mixture {

inline constexpr double infinity = std::numeric_limits<double>::infinity();
inline constexpr double required = std::numeric_limits<double>::quiet_NaN();  ///< ParameterSpec default: must be given

inline constexpr ParameterSpec young_modulus_spec{
    "young_modulus", "Pa", required, 0.0, infinity, false, false,
    "Young's modulus E (alternatively give bulk_modulus and shear_modulus)"};
inline constexpr ParameterSpec poisson_ratio_spec{"poisson_ratio", "1", required, -1.0, 0.5, false, false,
                                                  "Poisson's ratio nu"};

struct IsotropicElasticity {
  double bulk;   ///< K = E / (3 (1 - 2 nu)) [Pa]
  double shear;  ///< G = E / (2 (1 + nu)) [Pa]
};

/// K and G from the validated "young_modulus" and "poisson_ratio".
IsotropicElasticity read_isotropic_elasticity(const ParameterValues& values);

/// Hypoelastic (Hooke) stress after the step: sigma_n + K tr(eps) I + 2 G eps_dev,
/// eps = d dt.
Tensor4 elastic_trial_stress(const IsotropicElasticity& elasticity, const Tensor4& stress_n, const StepInput& step);

/// A bulk solid with isotropic linear elasticity: its bulk modulus for
/// (35) and (39) is the elastic K in every state (also during plastic flow).
class IsotropicSolid : public Model {
 public:
  explicit IsotropicSolid(IsotropicElasticity elasticity) : elasticity_(elasticity) {}

  double bulk_modulus(const Tensor4& /*stress*/, std::span<const double> /*state*/) const override {
    return elasticity_.bulk;
  }
  /// Hooke's compliance: eps_ii = (1/(9K) - 1/(6G)) tr sigma + sigma_ii / (2G),
  /// gamma_xy = sigma_xy / G.
  std::optional<Tangent> predictor_compliance() const override;

 protected:
  /// The elastic step: the trial stress of elastic_trial_stress and, if
  /// requested, the elastic tangent K I(x)I + 2 G I_dev.
  Tensor4 elastic_step(const Tensor4& stress_n, const StepInput& step, Tangent* tangent) const;

  IsotropicElasticity elasticity_;
};

/// An elastoplastic IsotropicSolid whose state is the equivalent plastic
/// strain alone [1] (von_mises, drucker_prager), initially 0.
class IsotropicPlasticSolid : public IsotropicSolid {
 public:
  using IsotropicSolid::IsotropicSolid;

  std::span<const StateSpec> state_specs() const noexcept override { return states_; }
  void initial_state(std::span<double> state) const override { state[0] = 0.0; }

 protected:
  /// The admissible equivalent plastic strain after a remap: >= 0.
  static void project_plastic_strain(std::span<double> state) {
    if (state[0] < 0.0) state[0] = 0.0;
  }
  /// The equivalent plastic strain of the state a step starts from; throws
  /// MIXTURE_ERROR_INVALID_ARGUMENT, naming the model, if it is negative.
  double start_plastic_strain(std::span<const double> state_n) const;

 private:
  static constexpr std::array<StateSpec, 1> states_{StateSpec{"equivalent_plastic_strain", "1", 1}};
};

}  // namespace mixture
