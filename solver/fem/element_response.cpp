// The element kernel of the Lagrangian step (Alg. 1, lines 7-12) for one
// mixed element at trial velocities and pressure: Newmark kinematics of its
// nodes, mid- and end-configuration quadrature, the B-bar rate of
// deformation, one multi-material step of libmixture per quadrature point
// (each material's own stress response, eqs. 32-43), the element averages,
// internal, inertia and gravity forces, the pressure residual and the
// consistent Jacobian. See lagrangian_step.cpp for the formulation.
//
// The kernel is written once as a template on the number type: with double
// it gives the residual, with Dual (seeded with d du / d v on the element's
// velocity dofs) the residual and its exact derivative. The constitutive
// step enters the derivative through libmixture's tangents d<sigma>/d eps
// and d<sigma>/d w (chain rule in linearized_stress), so the Jacobian holds
// every term: material tangent, mid-configuration kinematics, spin,
// geometric stiffness, the change of the lumped mass with the shape, and
// the velocity-pressure coupling blocks.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "fem/core_data.hpp"
#include "fem/element_kinematics.hpp"

namespace mmale::fem {
namespace {

/// The number `value` as a function of the element's velocity dof `j`
/// with slope d value / d v_j (a plain double when no derivative is wanted).
template <class T>
T seeded(double value, int j, double slope) {
  if constexpr (std::is_same_v<T, Dual>)
    return Dual::variable(value, j, slope);
  else
    return value;
}

/// The element stress at a point: libmixture's value and, for Dual, its
/// linearization d<sigma> = T d eps + t_w dw through the kinematics, with
/// eps = dbar dt in Voigt form (engineering shear).
template <class T>
std::array<T, 4> linearized_stress(const materials::PointResponse& r, const std::array<T, 4>& dbar, const T& w,
                                   double dt) {
  if constexpr (std::is_same_v<T, Dual>) {
    std::array<Dual, 4> s;
    for (int i = 0; i < 4; ++i) {
      s[i].v = r.stress[i];
      for (int m = 0; m < dual_size; ++m) {
        double sum = r.spin_tangent[i] * w.d[m];
        for (int j = 0; j < 4; ++j) sum += r.tangent[4 * i + j] * dbar[j].d[m] * dt * (j == 3 ? 2.0 : 1.0);
        s[i].d[m] = sum;
      }
    }
    return s;
  } else {
    (void)dbar, (void)w, (void)dt;
    return r.stress;
  }
}

template <class T>
ElementResponse kernel(const LagrangianCore::Data& data, int e, const std::array<double, 8>& ve, double p, double dt,
                       double* fractions_np1, double* stress_np1, double* state_np1) {
  using std::atan;
  constexpr bool linearize = std::is_same_v<T, Dual>;
  const Problem& problem = data.problem;
  const TimeControls& tc = problem.time;
  const CoreState& s = data.state;
  const Geometry geometry = problem.geometry;
  const bool dynamic = !tc.quasi_static;
  const double gamma = tc.newmark_gamma, beta = tc.newmark_beta;
  const double position_per_velocity = dynamic ? beta * dt / gamma : dt;  // d x_{n+1} / d v_{n+1}
  const int n = data.element_size[e];
  ElementResponse out;
  out.n_local = 2 * n + 1;

  // Newmark-beta kinematics of the element's nodes.
  std::array<T, 8> xe{}, xm{}, rate{}, acc{};
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < 2; ++c) {
      const std::size_t dof = 2 * static_cast<std::size_t>(data.element_nodes[e][a]) + c;
      const int j = 2 * a + c;
      double du = dt * ve[j], a_np1 = 0.0;
      if (dynamic) {
        a_np1 = (ve[j] - s.velocity[dof] - dt * (1.0 - gamma) * s.acceleration[dof]) / (gamma * dt);
        du = dt * s.velocity[dof] + dt * dt * ((0.5 - beta) * s.acceleration[dof] + beta * a_np1);
      }
      const T du_t = seeded<T>(du, j, position_per_velocity);
      rate[j] = du_t / dt;
      xe[j] = s.node_xy[dof] + du_t;
      xm[j] = s.node_xy[dof] + 0.5 * du_t;
      acc[j] = seeded<T>(a_np1, j, dynamic ? 1.0 / (gamma * dt) : 0.0);
    }
  const auto end = basic_element_quadrature<T>(geometry, n, std::span<const T>(xe.data(), 2 * n));
  const auto mid = basic_element_quadrature<T>(geometry, n, std::span<const T>(xm.data(), 2 * n));
  if (end.inverted || mid.inverted) {
    out.failure = "inverted (det J <= 0)";
    return out;
  }
  out.volume_end = value_of(end.volume);

  // B-bar: the mean volumetric rate of the step, (1 / V_mid) int div(du/dt)
  // dV_mid on the mid configuration (in plane strain exactly
  // (V_{n+1} - V_n) / (dt V_mid), the area being quadratic in the node
  // coordinates), replaces the volumetric part of d at every point, so
  // that the element's volume change is what every material sees and a
  // rigid motion leaves every stress exactly rotated.
  std::array<BasicDeformationRate<T>, max_quadrature_points> rates;
  T divergence = 0.0;
  for (int g = 0; g < mid.n_points; ++g) {
    rates[g] = basic_deformation_rate<T>(
        basic_velocity_gradient<T>(geometry, n, mid.points[g], std::span<const T>(rate.data(), 2 * n)));
    divergence += (rates[g].d[0] + rates[g].d[1] + rates[g].d[2]) * mid.points[g].volume;
  }
  const T theta_bar = divergence / mid.volume;

  // Constitutive step per point (Alg. 1, lines 8-10), internal force
  // f_int = int B^T (<s> - p I) dV on x_{n+1} and the model pressure p_bar.
  const std::size_t fbase = s.material_index(e, 0);
  const double element_mass = s.mass[e];
  std::array<T, 8> f_int{};
  std::array<double, 8> divergence_end{};
  std::array<T, 4> node_mass{};
  T p_model = 0.0;
  for (int g = 0; g < end.n_points; ++g) {
    auto& rate_g = rates[g];
    const T shift = (theta_bar - (rate_g.d[0] + rate_g.d[1] + rate_g.d[2])) / 3.0;
    for (int c = 0; c < 3; ++c) rate_g.d[c] += shift;
    // The midpoint rule rotates by the Cayley transform of W dt (Hughes &
    // Winget 1980, exact for a rigid rotation); libmixture rotates by
    // exp(W dt): pass the spin whose exponential is that rotation.
    const T w = 2.0 * atan(0.5 * rate_g.spin * dt) / dt;
    materials::PointResponse response;
    const materials::Tensor4 d_value{value_of(rate_g.d[0]), value_of(rate_g.d[1]), value_of(rate_g.d[2]),
                                     value_of(rate_g.d[3])};
    const std::string failure = data.materials.element_step(
        &s.fractions[fbase], &s.bulk_moduli[fbase], &s.stress[s.stress_index(e, g, 0)],
        s.state.data() + s.state_index(e, g, 0), d_value, value_of(w), dt,
        stress_np1 + static_cast<std::size_t>(g) * 4 * data.n_materials,
        state_np1 + static_cast<std::size_t>(g) * s.state_block, g == 0 ? fractions_np1 : nullptr, linearize,
        response);
    if (!failure.empty()) {
      out.failure = failure;
      return out;
    }
    const std::array<T, 4> sigma = linearized_stress<T>(response, rate_g.d, w, dt);
    const T p_g = -(sigma[0] + sigma[1] + sigma[2]) / 3.0;
    // B^T s dV written out (B as in basic_strain_displacement).
    const auto& qe = end.points[g];
    const T pressure_jump = p_g - p;  // the model pressure replaced by the unknown p
    const T sxx = (sigma[0] + pressure_jump) * qe.volume, syy = (sigma[1] + pressure_jump) * qe.volume;
    const T szz = (sigma[2] + pressure_jump) * qe.volume, sxy = sigma[3] * qe.volume;
    const bool axi = geometry == Geometry::axisymmetric;
    for (int a = 0; a < n; ++a) {
      const T& gx = qe.grad[a][0];
      const T& gy = qe.grad[a][1];
      f_int[2 * a] += gx * sxx + gy * sxy;
      f_int[2 * a + 1] += gy * syy + gx * sxy;
      double hoop = 0.0;
      if (axi) {
        const T n_over_r = qe.shape[a] / qe.radius;
        f_int[2 * a] += n_over_r * szz;
        hoop = value_of(n_over_r);
      }
      divergence_end[2 * a] += (value_of(gx) + hoop) * value_of(qe.volume);
      divergence_end[2 * a + 1] += value_of(gy) * value_of(qe.volume);
    }
    p_model += p_g * qe.volume;
    // Lumped mass: the conserved element mass spread by int N_a dV / V.
    for (int a = 0; a < n; ++a) node_mass[a] += element_mass * qe.shape[a] * qe.volume;
  }
  const T p_bar = p_model / end.volume;

  // Residuals: momentum (5) without the tractions, and R_p = p - p_bar.
  const int nl = out.n_local;
  double force_sq = 0.0;
  for (int a = 0; a < n; ++a) {
    const T m_a = node_mass[a] / end.volume;
    for (int c = 0; c < 2; ++c) {
      const int j = 2 * a + c;
      const T inertia = dynamic ? m_a * acc[j] : T(0.0);
      const T body = m_a * problem.gravity[c];
      const T residual = f_int[j] + inertia - body;
      out.residual[j] = value_of(residual);
      out.inertia[j] = value_of(inertia);
      out.body_force[j] = value_of(body);
      force_sq += value_of(f_int[j]) * value_of(f_int[j]);
      if constexpr (linearize) {
        for (int m = 0; m < 2 * n; ++m) out.jacobian[j * nl + m] = residual.d[m];
        out.jacobian[j * nl + 2 * n] = -divergence_end[j];  // d f_int / d p
      }
    }
  }
  // The size of the terms the element's residuals are computed from, the
  // scale of their round-off: |f_int|; the force a bulk modulus K (the
  // fraction-weighted one) makes of the step's displacement du over the
  // element size, K |du| / h |int B^T m dV|; and in dynamics the momentum
  // change m |v| / dt of its mass.
  double modulus = 0.0, du_max = 0.0, v_max = 0.0;
  for (int k = 0; k < data.n_materials; ++k) modulus += s.fractions[fbase + k] * s.bulk_moduli[fbase + k];
  for (int j = 0; j < 2 * n; ++j) {
    du_max = std::max(du_max, std::abs(value_of(rate[j])) * dt);
    v_max = std::max(v_max, std::abs(ve[j]));
  }
  double divergence_sq = 0.0;
  for (int j = 0; j < 2 * n; ++j) divergence_sq += divergence_end[j] * divergence_end[j];
  out.force_scale = std::sqrt(force_sq) + modulus * du_max / std::sqrt(out.volume_end) * std::sqrt(divergence_sq) +
                    (dynamic ? element_mass * v_max / dt : 0.0);
  out.residual[2 * n] = p - value_of(p_bar);
  if constexpr (linearize) {
    for (int m = 0; m < 2 * n; ++m) out.jacobian[2 * n * nl + m] = -p_bar.d[m];
    out.jacobian[2 * n * nl + 2 * n] = 1.0;
  }
  return out;
}

}  // namespace

ElementResponse LagrangianCore::Data::element_response(int e, const std::array<double, 8>& ve, double p, double dt,
                                                       bool jacobian, double* fractions_np1, double* stress_np1,
                                                       double* state_np1) const {
  return jacobian ? kernel<Dual>(*this, e, ve, p, dt, fractions_np1, stress_np1, state_np1)
                  : kernel<double>(*this, e, ve, p, dt, fractions_np1, stress_np1, state_np1);
}

}  // namespace mmale::fem
