// The consistent Jacobian of the Lagrangian step (fem/element_response.cpp,
// fem/boundary_loads.cpp): every column of the assembled dR/d(v, p) against
// central differences of the residual itself, at a trial state away from
// the initial guess (random velocities and pressures), for the inputs that
// would expose a missing term: a prestressed, rotating, dynamic mesh with
// follower pressure (geometric stiffness, spin, mass, load stiffness),
// hypoplastic sand under shear (a numerical tangent, incremental
// non-linearity), a multi-material element of sand, water and void (the
// volume partition of eq. 42 and its fraction derivative), von Mises in
// axisymmetry (hoop terms, plastic tangent) and triangles; and the residual
// assembled with the Jacobian is the one assembled alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fem/lagrangian_core.hpp"
#include "fem_test_support.hpp"

namespace mmale::fem {
namespace {

struct Comparison {
  double worst = 0.0;  // max |J_ij - FD_ij| / max |J|
  double scale = 0.0;  // max |J|
};

// Trial unknowns: the initial guess plus random velocities of size
// velocity_spread and pressures of size pressure_spread.
std::vector<double> trial_unknowns(LagrangianCore& core, double dt, double velocity_spread, double pressure_spread,
                                   std::size_t n_pressures) {
  std::vector<double> unknowns, residual;
  std::string message;
  EXPECT_TRUE(core.linearization(dt, unknowns, residual, nullptr, message)) << message;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n_velocities = unknowns.size() - n_pressures;
  for (std::size_t i = 0; i < unknowns.size(); ++i)
    unknowns[i] += (i < n_velocities ? velocity_spread : pressure_spread) * unit(random);
  return unknowns;
}

Comparison compare_with_differences(LagrangianCore& core, double dt, std::vector<double> unknowns,
                                    double velocity_step, double pressure_step, std::size_t n_pressures) {
  std::vector<double> residual, jacobian;
  std::string message;
  EXPECT_TRUE(core.linearization(dt, unknowns, residual, &jacobian, message)) << message;
  // Newton judges a trial on the residual alone and assembles the Jacobian
  // afterwards: both evaluations must give the same residual, bit for bit.
  std::vector<double> residual_alone;
  EXPECT_TRUE(core.linearization(dt, unknowns, residual_alone, nullptr, message)) << message;
  EXPECT_EQ(residual_alone, residual);
  const std::size_t n = unknowns.size(), n_velocities = n - n_pressures;
  Comparison c;
  for (double v : jacobian) c.scale = std::max(c.scale, std::abs(v));
  for (std::size_t j = 0; j < n; ++j) {
    const double h = j < n_velocities ? velocity_step : pressure_step;
    std::vector<double> plus = unknowns, minus = unknowns, r_plus, r_minus;
    plus[j] += h;
    minus[j] -= h;
    EXPECT_TRUE(core.linearization(dt, plus, r_plus, nullptr, message)) << message;
    EXPECT_TRUE(core.linearization(dt, minus, r_minus, nullptr, message)) << message;
    for (std::size_t i = 0; i < n; ++i) {
      const double difference = (r_plus[i] - r_minus[i]) / (2.0 * h);
      c.worst = std::max(c.worst, std::abs(jacobian[i * n + j] - difference) / c.scale);
    }
  }
  return c;
}

// A tight integration tolerance, so that libmixture's numerical tangent is
// as accurate as the differences it is compared with.
MaterialSpec hypoplastic_sand(double void_ratio) {
  return MaterialSpec{
      "sand", "hypoplastic", {{"initial_void_ratio", void_ratio}, {"integration_tolerance", 1e-10}}, 1600.0};
}

TEST(LagrangianCoreJacobian, PrestressedRotatingDynamicMeshWithFollowerPressure) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.0, 0.0, 2.0, 1.0, 2, 2);
  p.mesh.node_xy[2 * 4] += 0.17;  // a distorted interior node
  test::single_material(p, test::elastic("solid", 2e7, 1e7, 2000.0));
  p.gravity = {0.0, -9.81};
  p.initial_stress = {true, 30.0, 0.6, std::nullopt};  // about -0.6 MPa: sigma / G ~ 6e-2
  p.velocity_bcs = {{"bottom", 0, test::constant(0.0)}, {"bottom", 1, test::constant(0.0)}};
  p.traction_bcs = {{"top", test::constant(2e5), std::nullopt}, {"right", std::nullopt,
                     std::array<PiecewiseLinear, 2>{test::constant(3e4), test::constant(-1e4)}}};
  LagrangianCore core(p);
  const double dt = 1e-3;
  const auto unknowns = trial_unknowns(core, dt, 20.0, 1e5, 4);  // du ~ 2 cm: large rotations of the elements
  const Comparison c = compare_with_differences(core, dt, unknowns, 1e-5, 1.0, 4);
  std::printf("jacobian, elastic dynamic: max |J - FD| / max |J| = %.2e (max |J| = %.3e)\n", c.worst, c.scale);
  EXPECT_LT(c.worst, 1e-7);
}

TEST(LagrangianCoreJacobian, HypoplasticSandUnderShear) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.0, 0.0, 1.0, 1.0, 2, 2);
  test::single_material(p, hypoplastic_sand(0.8));
  p.material_stresses = {{0, {-1e5, -1.2e5, -1e5, 1e4}, 0.0}};
  p.velocity_bcs = {{"bottom", 0, test::constant(0.0)}, {"bottom", 1, test::constant(0.0)},
                    {"top", 0, test::constant(1e-3)}};
  p.time.quasi_static = true;
  LagrangianCore core(p);
  const double dt = 1.0;
  const auto unknowns = trial_unknowns(core, dt, 3e-4, 2e3, 4);
  const Comparison c = compare_with_differences(core, dt, unknowns, 1e-8, 1e-2, 4);
  std::printf("jacobian, hypoplastic shear: max |J - FD| / max |J| = %.2e\n", c.worst);
  EXPECT_LT(c.worst, 1e-7);
}

TEST(LagrangianCoreJacobian, MultiMaterialElementOfSandWaterAndVoid) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.0, 0.0, 1.0, 1.0, 1, 1);
  p.materials = {hypoplastic_sand(0.7), MaterialSpec{"water", "newtonian_fluid", {{"bulk_modulus", 2.2e8},
                                                                                  {"viscosity", 1e-3}}, 1000.0},
                 MaterialSpec{"void", "void", {}, 0.0}};
  p.fractions = {0.5, 0.3, 0.2};
  p.material_stresses = {{0, {-1e5, -1e5, -1e5, 0.0}, 0.0}, {1, {-1e5, -1e5, -1e5, 0.0}, 0.0}};
  p.velocity_bcs = {{"bottom", 0, test::constant(0.0)}, {"bottom", 1, test::constant(0.0)}};
  p.time.quasi_static = true;
  LagrangianCore core(p);
  const double dt = 1.0;
  const auto unknowns = trial_unknowns(core, dt, 1e-4, 1e3, 1);
  const Comparison c = compare_with_differences(core, dt, unknowns, 1e-8, 1e-2, 1);  // 1e-9: round-off, 1e-7: truncation
  std::printf("jacobian, sand + water + void: max |J - FD| / max |J| = %.2e\n", c.worst);
  EXPECT_LT(c.worst, 1e-7);
}

TEST(LagrangianCoreJacobian, PlasticAxisymmetricTriangles) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.5, 0.0, 1.0, 1.0, 2, 1);
  // Split each quadrilateral into two triangles.
  Mesh2D& m = p.mesh;
  std::vector<std::int64_t> nodes, offsets{0};
  for (int e = 0; e < 2; ++e) {
    const auto* q = &m.element_nodes[4 * e];
    for (auto tri : {std::array<std::int64_t, 3>{q[0], q[1], q[2]}, std::array<std::int64_t, 3>{q[0], q[2], q[3]}}) {
      nodes.insert(nodes.end(), tri.begin(), tri.end());
      offsets.push_back(static_cast<std::int64_t>(nodes.size()));
    }
  }
  m.element_nodes = nodes;
  m.element_offsets = offsets;
  m.element_groups.assign(4, "");
  m.edge_sets.clear();
  p.geometry = Geometry::axisymmetric;
  p.materials = {MaterialSpec{"steel", "von_mises", {{"young_modulus", 2e8}, {"poisson_ratio", 0.3},
                                                     {"yield_stress", 2e5}, {"hardening_modulus", 1e6}}, 7800.0}};
  p.fractions.assign(4, 1.0);
  p.velocity_bcs = {{"bottom", 1, test::constant(0.0)}, {"left", 0, test::constant(0.0)}};
  p.time.quasi_static = true;
  LagrangianCore core(p);
  const double dt = 1.0;
  const auto unknowns = trial_unknowns(core, dt, 5e-3, 1e4, 4);  // strains ~ 1e-2: plastic
  const Comparison c = compare_with_differences(core, dt, unknowns, 1e-8, 1e-2, 4);
  std::printf("jacobian, von Mises axisymmetric triangles: max |J - FD| / max |J| = %.2e\n", c.worst);
  EXPECT_LT(c.worst, 1e-6);
}

}  // namespace
}  // namespace mmale::fem
