#include "models/drucker_prager.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "models/elasticity.hpp"
#include "models/tensor.hpp"

namespace mixture {
namespace {

constexpr std::array<ParameterSpec, 5> parameters{
    young_modulus_spec, poisson_ratio_spec,
    ParameterSpec{"cohesion", "Pa", required, 0.0, infinity, true, false, "Mohr-Coulomb cohesion c"},
    ParameterSpec{"friction_angle", "deg", required, 0.0, 90.0, true, false, "Mohr-Coulomb friction angle phi"},
    ParameterSpec{"dilatancy_angle", "deg", 0.0, 0.0, 90.0, true, false,
                  "dilatancy angle psi <= phi of the plastic potential"}};

double tan_degrees(double angle) { return std::tan(angle * std::numbers::pi / 180.0); }

class DruckerPrager final : public IsotropicPlasticSolid {
 public:
  DruckerPrager(IsotropicElasticity elasticity, double cohesion, double eta, double xi, double eta_bar)
      : IsotropicPlasticSolid(elasticity), cohesion_(cohesion), eta_(eta), xi_(xi), eta_bar_(eta_bar) {}

  std::string_view name() const noexcept override { return "drucker_prager"; }

  void integrate(const StepInput& step, const Tensor4& stress_n, std::span<const double> state_n,
                 Tensor4& stress_np1, std::span<double> state_np1, Tangent* tangent) const override {
    const double g = elasticity_.shear, k = elasticity_.bulk;
    const double alpha_n = start_plastic_strain(state_n);
    const ConeReturn r = return_map(elastic_step(stress_n, step, tangent));
    stress_np1 = r.stress;
    if (r.phi_trial <= 0.0) {  // elastic step
      state_np1[0] = alpha_n;
      return;
    }
    // Plastic strain of the step, C^-1 : (sigma_trial - sigma_np1).
    const Tensor4 plastic = (1.0 / (2.0 * g)) * (r.s_trial - r.s) + ((r.p_trial - r.p) / (3.0 * k)) * identity_tensor;
    state_np1[0] = alpha_n + std::sqrt(2.0 / 3.0) * norm(plastic);
    if (tangent == nullptr) return;
    Tangent d{};
    if (!r.apex) {
      // Consistent tangent of the cone return (derived from s and p of return_map).
      const double a = return_factor();
      const Tensor4 n = (1.0 / norm(r.s_trial)) * r.s_trial;
      add_deviatoric_projector(d, 2.0 * g * (1.0 - g * r.dgamma / r.j_trial));
      add_dyad(d, 2.0 * g * (g * r.dgamma / r.j_trial - g * a), n, n);
      add_dyad(d, -std::sqrt(2.0) * g * a * k * eta_, n, identity_tensor);
      add_dyad(d, -std::sqrt(2.0) * g * a * k * eta_bar_, identity_tensor, n);
      add_dyad(d, k * (1.0 - k * eta_ * eta_bar_ * a), identity_tensor, identity_tensor);
    }  // at the apex of a perfectly plastic cone the stress is fixed: D = 0
    *tangent = d;
  }

  // After a remap: the model's return map with zero strain (the stress as
  // the trial) brings a stress outside the cone onto the cone or its apex;
  // alpha >= 0 and is not incremented (no plastic flow).
  void project_state(Tensor4& stress, std::span<double> state) const override {
    project_plastic_strain(state);
    stress = return_map(stress).stress;
  }

 private:
  // A trial stress and its backward-Euler return (de Souza Neto, Peric &
  // Owen 2008, Sect. 8.3.3): the trial itself inside the cone
  // (phi_trial <= 0), else the smooth cone or, beyond its reach, the apex.
  struct ConeReturn {
    Tensor4 s_trial;
    double p_trial, j_trial, phi_trial;  ///< p = tr/3 (tension positive), sqrt(J2), yield function
    double dgamma = 0.0;
    bool apex = false;
    Tensor4 s;       ///< deviator after the return
    double p = 0.0;  ///< mean stress after the return
    Tensor4 stress;  ///< s + p I after a return, else the trial itself
  };

  double return_factor() const { return 1.0 / (elasticity_.shear + elasticity_.bulk * eta_ * eta_bar_); }

  ConeReturn return_map(const Tensor4& trial) const {
    const double g = elasticity_.shear, k = elasticity_.bulk;
    ConeReturn r{};
    r.s_trial = deviator(trial);
    r.p_trial = trace(trial) / 3.0;
    r.j_trial = norm(r.s_trial) / std::sqrt(2.0);
    r.phi_trial = r.j_trial + eta_ * r.p_trial - xi_ * cohesion_;
    r.s = r.s_trial;
    r.p = r.p_trial;
    r.stress = trial;
    if (r.phi_trial <= 0.0) return r;
    r.dgamma = return_factor() * r.phi_trial;  // return to the smooth cone
    // For phi = 0 (eta = 0) the cone is a cylinder without an apex; there
    // j_trial - G dgamma = xi c >= 0 holds exactly, up to rounding.
    r.apex = eta_ > 0.0 && r.j_trial - g * r.dgamma < 0.0;
    if (!r.apex) {
      r.s = (1.0 - g * r.dgamma / r.j_trial) * r.s_trial;
      r.p = r.p_trial - k * eta_bar_ * r.dgamma;
    } else {  // the apex p = xi c / eta
      r.s = Tensor4{};
      r.p = xi_ * cohesion_ / eta_;
    }
    r.stress = r.s + r.p * identity_tensor;
    return r;
  }

  double cohesion_, eta_, xi_, eta_bar_;
};

}  // namespace

double drucker_prager_eta(double angle_degrees) {
  const double t = tan_degrees(angle_degrees);
  return 3.0 * t / std::sqrt(9.0 + 12.0 * t * t);
}

double drucker_prager_xi(double friction_angle_degrees) {
  const double t = tan_degrees(friction_angle_degrees);
  return 3.0 / std::sqrt(9.0 + 12.0 * t * t);
}

std::span<const ParameterSpec> drucker_prager_parameters() noexcept { return parameters; }

std::unique_ptr<Model> make_drucker_prager(const ParameterValues& values) {
  const double phi = values("friction_angle"), psi = values("dilatancy_angle");
  if (psi > phi) throw_invalid_parameter("dilatancy_angle", psi, "must not exceed friction_angle");
  return std::make_unique<DruckerPrager>(read_isotropic_elasticity(values), values("cohesion"),
                                         drucker_prager_eta(phi), drucker_prager_xi(phi), drucker_prager_eta(psi));
}

}  // namespace mixture
