// Conservative remap of element fields and of the nodal velocity with the
// transport volumes of a remap step: freestream preservation (uniform fields
// and velocity stay uniform), conservation, the identity step, exactness of
// the second-order remap for a linear field under a translation, and
// argument checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "remap_test_meshes.hpp"
#include "vof/vof.h"

namespace {

using vof::test::CartesianArrays;
using vof::test::MeshHandle;
using vof::test::TransportHandle;

std::string message() { return vof_last_error_message(); }

// Three materials on the unit square: a disk, a band below it, the rest.
std::vector<double> three_materials(const vof_mesh* mesh, std::int64_t n_elements) {
  std::vector<double> disk(static_cast<std::size_t>(n_elements)), band(disk.size());
  const double centre[2] = {0.5, 0.5};
  EXPECT_EQ(vof_mesh_volume_fractions_disk(mesh, centre, 0.3, disk.data()), VOF_SUCCESS);
  const double rectangle[8] = {-1, -1, 2, -1, 2, 0.41, -1, 0.41};
  EXPECT_EQ(vof_mesh_volume_fractions_polygon(mesh, 4, rectangle, band.data()), VOF_SUCCESS);
  std::vector<double> f;
  for (std::size_t e = 0; e < disk.size(); ++e) {
    const double b = (1.0 - disk[e]) * band[e];
    f.insert(f.end(), {disk[e], b, std::max(0.0, 1.0 - disk[e] - b)});
  }
  return f;
}

// A remap step between `before` and `after` with the material transport done.
struct Step {
  TransportHandle t;
  std::vector<double> fractions_after;
  Step(const vof_mesh* before, const vof_mesh* after, const std::vector<double>& fractions, int n_materials) {
    EXPECT_EQ(vof_transport_create(before, after, 1.0, &t.transport), VOF_SUCCESS) << message();
    fractions_after.resize(fractions.size());
    EXPECT_EQ(vof_transport_materials(t.transport, n_materials, fractions.data(), VOF_INTERFACE_YOUNGS, nullptr,
                                      fractions_after.data(), nullptr),
              VOF_SUCCESS)
        << message();
  }
};

class RandomRemaps : public ::testing::Test {
 protected:
  CartesianArrays grid{12, 12, 1.0 / 12};
  MeshHandle base = grid.create();
  std::mt19937_64 rng{1982};
  MeshHandle relocated() {
    return vof::test::moved_mesh(base.mesh, vof::test::relocated_nodes(grid, grid.xy, 0.2 * grid.h, rng));
  }
  std::size_t n_el() const { return static_cast<std::size_t>(grid.n_elements()); }
};

TEST_F(RandomRemaps, UniformMaterialFieldsStayUniform) {
  std::vector<double> f = three_materials(base.mesh, grid.n_elements());
  MeshHandle moved;
  for (int step = 0; step < 10; ++step) {
    if (step % 2 == 0) moved = relocated();
    const vof_mesh* before = step % 2 == 0 ? base.mesh : moved.mesh;
    const vof_mesh* after = step % 2 == 0 ? moved.mesh : base.mesh;
    Step s(before, after, f, 3);
    // Per-material density varying in space; uniform stress-like values.
    std::vector<double> density(n_el());
    for (std::size_t e = 0; e < n_el(); ++e) density[e] = 1.0 + 0.5 * std::sin(0.7 * static_cast<double>(e));
    const std::vector<double> values = [&] {
      std::vector<double> v;
      for (std::size_t e = 0; e < n_el(); ++e) v.insert(v.end(), {-3.25, 1e5});
      return v;
    }();
    for (const vof_remap_order order : {VOF_REMAP_FIRST_ORDER, VOF_REMAP_SECOND_ORDER}) {
      for (int k = 0; k < 3; ++k) {
        for (const double* rho : {static_cast<const double*>(nullptr), static_cast<const double*>(density.data())}) {
          std::vector<double> out(values.size(), 7.0);
          ASSERT_EQ(vof_transport_remap_material_field(s.t.transport, k, 2, rho, values.data(), order, out.data()),
                    VOF_SUCCESS)
              << message();
          for (std::size_t e = 0; e < n_el(); ++e) {
            if (s.fractions_after[3 * e + static_cast<std::size_t>(k)] > 0.0) {
              EXPECT_NEAR(out[2 * e], -3.25, 3.25e-13) << "element " << e << " material " << k << " order " << order;
              EXPECT_NEAR(out[2 * e + 1], 1e5, 1e-8) << "element " << e << " material " << k;
            } else {
              EXPECT_EQ(out[2 * e], 0.0);
              EXPECT_EQ(out[2 * e + 1], 0.0);
            }
          }
        }
      }
      std::vector<double> mixture(n_el(), 2.5), out(n_el());
      ASSERT_EQ(vof_transport_remap_field(s.t.transport, 1, nullptr, mixture.data(), order, out.data()), VOF_SUCCESS);
      for (const double u : out) EXPECT_NEAR(u, 2.5, 2.5e-13);
      ASSERT_EQ(vof_transport_remap_field(s.t.transport, 1, density.data(), mixture.data(), order, out.data()),
                VOF_SUCCESS);
      for (const double u : out) EXPECT_NEAR(u, 2.5, 2.5e-13);
    }
    f = s.fractions_after;
  }
}

// sum_e u_e f_k V_e (volume-weighted) and sum_e u_e rho_e V_e (mass-weighted)
// are conserved for non-uniform fields, at both orders.
TEST_F(RandomRemaps, FieldsAreConserved) {
  const std::vector<double> f = three_materials(base.mesh, grid.n_elements());
  const MeshHandle moved = relocated();
  Step s(base.mesh, moved.mesh, f, 3);
  const std::vector<double> v0 = vof::test::element_volumes(base.mesh, grid.n_elements());
  const std::vector<double> v1 = vof::test::element_volumes(moved.mesh, grid.n_elements());
  std::vector<double> u(n_el()), rho(n_el());
  for (std::size_t e = 0; e < n_el(); ++e) {
    u[e] = std::cos(0.3 * static_cast<double>(e)) + 2.0;
    rho[e] = 1.5 + std::sin(0.11 * static_cast<double>(e));
  }
  for (const vof_remap_order order : {VOF_REMAP_FIRST_ORDER, VOF_REMAP_SECOND_ORDER}) {
    for (int k = 0; k < 3; ++k) {
      std::vector<double> out(n_el());
      ASSERT_EQ(vof_transport_remap_material_field(s.t.transport, k, 1, nullptr, u.data(), order, out.data()),
                VOF_SUCCESS);
      double before = 0.0, after = 0.0;
      for (std::size_t e = 0; e < n_el(); ++e) {
        before += u[e] * f[3 * e + static_cast<std::size_t>(k)] * v0[e];
        after += out[e] * s.fractions_after[3 * e + static_cast<std::size_t>(k)] * v1[e];
      }
      EXPECT_NEAR(after, before, 1e-12 * before) << "material " << k << " order " << order;
    }
    std::vector<double> out(n_el()), density_after(n_el());
    ASSERT_EQ(vof_transport_remap_field(s.t.transport, 1, nullptr, rho.data(), order, density_after.data()),
              VOF_SUCCESS);
    ASSERT_EQ(vof_transport_remap_field(s.t.transport, 1, rho.data(), u.data(), order, out.data()), VOF_SUCCESS);
    double mass_before = 0.0, mass_after = 0.0, q_before = 0.0, q_after = 0.0;
    for (std::size_t e = 0; e < n_el(); ++e) {
      mass_before += rho[e] * v0[e];
      mass_after += density_after[e] * v1[e];
      q_before += u[e] * rho[e] * v0[e];
      q_after += out[e] * density_after[e] * v1[e];
    }
    EXPECT_NEAR(mass_after, mass_before, 1e-12 * mass_before);
    // The mass fluxes of the mass-weighted remap are those of the density
    // remap of the same order, so u rho V is conserved with that density.
    EXPECT_NEAR(q_after, q_before, 1e-12 * q_before);
  }
}

TEST_F(RandomRemaps, NodalVelocityFreestreamAndMomentum) {
  std::vector<double> f = three_materials(base.mesh, grid.n_elements());
  std::vector<double> densities(3 * n_el());
  for (std::size_t e = 0; e < n_el(); ++e) {
    densities[3 * e] = 2.7;
    densities[3 * e + 1] = 1.0 + 0.1 * std::sin(static_cast<double>(e));
    densities[3 * e + 2] = 1.8;
  }
  const auto n_np = static_cast<std::size_t>(grid.n_nodes());
  std::vector<double> velocity(2 * n_np);
  for (std::size_t x = 0; x < n_np; ++x) {
    velocity[2 * x] = std::sin(0.37 * static_cast<double>(x));
    velocity[2 * x + 1] = 0.5 + std::cos(0.21 * static_cast<double>(x));
  }
  MeshHandle moved;
  std::vector<double> masses(n_np);
  for (int step = 0; step < 10; ++step) {
    if (step % 2 == 0) moved = relocated();
    const vof_mesh* before = step % 2 == 0 ? base.mesh : moved.mesh;
    const vof_mesh* after = step % 2 == 0 ? moved.mesh : base.mesh;
    Step s(before, after, f, 3);
    // Node masses of x-: the same call on an identity step returns them.
    MeshHandle same;
    {
      std::vector<double> xy(2 * n_np);
      ASSERT_EQ(vof_mesh_node_coordinates(before, xy.data()), VOF_SUCCESS);
      same = vof::test::moved_mesh(before, xy);
    }
    Step identity(before, same.mesh, f, 3);
    std::vector<double> masses_before(n_np), unchanged(2 * n_np);
    ASSERT_EQ(vof_transport_remap_nodal_velocity(identity.t.transport, densities.data(), velocity.data(),
                                                 unchanged.data(), masses_before.data()),
              VOF_SUCCESS)
        << message();
    EXPECT_EQ(unchanged, velocity);

    std::vector<double> uniform(2 * n_np), uniform_after(2 * n_np);
    for (std::size_t x = 0; x < n_np; ++x) {
      uniform[2 * x] = -1.25;
      uniform[2 * x + 1] = 3.5;
    }
    ASSERT_EQ(vof_transport_remap_nodal_velocity(s.t.transport, densities.data(), uniform.data(),
                                                 uniform_after.data(), nullptr),
              VOF_SUCCESS);
    for (std::size_t x = 0; x < n_np; ++x) {
      EXPECT_NEAR(uniform_after[2 * x], -1.25, 1.25e-13);
      EXPECT_NEAR(uniform_after[2 * x + 1], 3.5, 3.5e-13);
    }

    std::vector<double> next(2 * n_np);
    ASSERT_EQ(vof_transport_remap_nodal_velocity(s.t.transport, densities.data(), velocity.data(), next.data(),
                                                 masses.data()),
              VOF_SUCCESS);
    double px0 = 0, py0 = 0, px1 = 0, py1 = 0, m0 = 0, m1 = 0;
    for (std::size_t x = 0; x < n_np; ++x) {
      px0 += masses_before[x] * velocity[2 * x];
      py0 += masses_before[x] * velocity[2 * x + 1];
      px1 += masses[x] * next[2 * x];
      py1 += masses[x] * next[2 * x + 1];
      m0 += masses_before[x];
      m1 += masses[x];
    }
    EXPECT_NEAR(m1, m0, 1e-12 * m0);
    EXPECT_NEAR(px1, px0, 1e-12 * (std::abs(px0) + m0));
    EXPECT_NEAR(py1, py0, 1e-12 * std::abs(py0));
    // In place (new_velocity aliasing velocity) gives the same.
    std::vector<double> in_place = velocity;
    ASSERT_EQ(vof_transport_remap_nodal_velocity(s.t.transport, densities.data(), in_place.data(), in_place.data(),
                                                 nullptr),
              VOF_SUCCESS);
    EXPECT_EQ(in_place, next);
    velocity = next;
    f = s.fractions_after;
  }
}

// Dense material as slivers (fractions 1e-9 .. 1e-3 of a disk) in void
// (density 0), random velocities: relocations nearly empty some nodes, whose
// v+ = (M- v- + Delta P) / M+ would then leave the velocities around them by
// orders of magnitude. The velocities must stay near the range of v- (the
// global range [-1, 1] is checked) and momentum stay conserved.
TEST_F(RandomRemaps, NearlyEmptiedNodesKeepTheirVelocitiesInRange) {
  const auto n_np = static_cast<std::size_t>(grid.n_nodes());
  std::vector<double> disk(n_el());
  const double centre[2] = {0.5, 0.5};
  ASSERT_EQ(vof_mesh_volume_fractions_disk(base.mesh, centre, 0.35, disk.data()), VOF_SUCCESS);
  std::vector<double> f(2 * n_el()), densities(2 * n_el(), 0.0);
  for (std::size_t e = 0; e < n_el(); ++e) {
    f[2 * e] = disk[e] * std::pow(10.0, -3.0 - 6.0 * static_cast<double>(e % 7) / 6.0);
    f[2 * e + 1] = 1.0 - f[2 * e];
    densities[2 * e] = 1000.0;
  }
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int step = 0; step < 6; ++step) {
    std::vector<double> velocity(2 * n_np);
    for (double& v : velocity) v = unit(rng);
    MeshHandle moved = relocated();
    Step s(base.mesh, moved.mesh, f, 2);
    std::vector<double> masses_before(n_np), masses(n_np), unchanged(2 * n_np), next(2 * n_np);
    {
      std::vector<double> xy(2 * n_np);
      ASSERT_EQ(vof_mesh_node_coordinates(base.mesh, xy.data()), VOF_SUCCESS);
      MeshHandle same = vof::test::moved_mesh(base.mesh, xy);
      Step identity(base.mesh, same.mesh, f, 2);
      ASSERT_EQ(vof_transport_remap_nodal_velocity(identity.t.transport, densities.data(), velocity.data(),
                                                   unchanged.data(), masses_before.data()),
                VOF_SUCCESS);
    }
    ASSERT_EQ(vof_transport_remap_nodal_velocity(s.t.transport, densities.data(), velocity.data(), next.data(),
                                                 masses.data()),
              VOF_SUCCESS)
        << message();
    double px0 = 0, py0 = 0, px1 = 0, py1 = 0, scale = 0;
    for (std::size_t x = 0; x < n_np; ++x) {
      if (masses[x] > 0.0) worst = std::max({worst, std::abs(next[2 * x]), std::abs(next[2 * x + 1])});
      px0 += masses_before[x] * velocity[2 * x];
      py0 += masses_before[x] * velocity[2 * x + 1];
      px1 += masses[x] * next[2 * x];
      py1 += masses[x] * next[2 * x + 1];
      scale += masses_before[x];
    }
    EXPECT_NEAR(px1, px0, 1e-12 * scale);
    EXPECT_NEAR(py1, py0, 1e-12 * scale);
  }
  // Without the bound: 4.5e15. With it, the clipped nodes are in range and
  // their neighbours take the momentum clipped off, within their room and
  // then by mass: 1.062 here.
  EXPECT_LE(worst, 1.1) << "a remapped velocity left the range [-1, 1] of the velocities";
}

TEST_F(RandomRemaps, IdentityStepLeavesFieldsUnchanged) {
  const std::vector<double> f = three_materials(base.mesh, grid.n_elements());
  const MeshHandle same = vof::test::moved_mesh(base.mesh, grid.xy);
  Step s(base.mesh, same.mesh, f, 3);
  std::vector<double> u(2 * n_el()), rho(n_el());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::sin(0.9 * static_cast<double>(i));
  for (std::size_t e = 0; e < n_el(); ++e) rho[e] = 1.0 + 0.25 * std::cos(static_cast<double>(e));
  for (const vof_remap_order order : {VOF_REMAP_FIRST_ORDER, VOF_REMAP_SECOND_ORDER}) {
    std::vector<double> out(u.size());
    ASSERT_EQ(vof_transport_remap_field(s.t.transport, 2, rho.data(), u.data(), order, out.data()), VOF_SUCCESS);
    EXPECT_EQ(out, u);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(vof_transport_remap_material_field(s.t.transport, k, 2, nullptr, u.data(), order, out.data()),
                VOF_SUCCESS);
      for (std::size_t e = 0; e < n_el(); ++e) {
        const bool present = f[3 * e + static_cast<std::size_t>(k)] > 0.0;
        EXPECT_EQ(out[2 * e], present ? u[2 * e] : 0.0);
        EXPECT_EQ(out[2 * e + 1], present ? u[2 * e + 1] : 0.0);
      }
    }
  }
}

// Centroid of element e of a quadrilateral mesh with node coordinates xy.
std::pair<double, double> quad_centroid(const CartesianArrays& grid, const std::vector<double>& xy, std::size_t e) {
  double a = 0.0, cx = 0.0, cy = 0.0;
  for (int I = 0; I < 4; ++I) {
    const auto p = static_cast<std::size_t>(grid.nodes[4 * e + static_cast<std::size_t>(I)]);
    const auto q = static_cast<std::size_t>(grid.nodes[4 * e + static_cast<std::size_t>((I + 1) % 4)]);
    const double c = xy[2 * p] * xy[2 * q + 1] - xy[2 * q] * xy[2 * p + 1];
    a += 0.5 * c;
    cx += (xy[2 * p] + xy[2 * q]) * c / 6.0;
    cy += (xy[2 * p + 1] + xy[2 * q + 1]) * c / 6.0;
  }
  return {cx / a, cy / a};
}

// The linear field u = 2 + 3x - 5y remapped from a Cartesian mesh to
// `moved`: the element averages on x+ are u at the new centroids. Returns
// the largest error of first and second order (mixture, and material 0 of
// a pure material-0 mesh) over the elements two or more from the boundary,
// whose donors' stencils are complete (the limiter is inactive there).
struct LinearErrors {
  double first = 0.0, second = 0.0, material_second = 0.0;
};
LinearErrors linear_field_errors(const CartesianArrays& grid, const std::vector<double>& moved_xy) {
  const MeshHandle mesh = grid.create();
  auto u = [](double x, double y) { return 2.0 + 3.0 * x - 5.0 * y; };
  std::vector<double> values, fractions;
  for (std::size_t e = 0; e < static_cast<std::size_t>(grid.n_elements()); ++e) {
    const auto [x, y] = quad_centroid(grid, grid.xy, e);
    values.push_back(u(x, y));
    fractions.insert(fractions.end(), {1.0, 0.0});
  }
  const MeshHandle moved = vof::test::moved_mesh(mesh.mesh, moved_xy);
  Step s(mesh.mesh, moved.mesh, fractions, 2);
  const auto n = values.size();
  std::vector<double> first(n), second(n), material_second(n);
  EXPECT_EQ(vof_transport_remap_field(s.t.transport, 1, nullptr, values.data(), VOF_REMAP_FIRST_ORDER, first.data()),
            VOF_SUCCESS);
  EXPECT_EQ(vof_transport_remap_field(s.t.transport, 1, nullptr, values.data(), VOF_REMAP_SECOND_ORDER,
                                      second.data()),
            VOF_SUCCESS);
  EXPECT_EQ(vof_transport_remap_material_field(s.t.transport, 0, 1, nullptr, values.data(), VOF_REMAP_SECOND_ORDER,
                                               material_second.data()),
            VOF_SUCCESS);
  LinearErrors errors;
  for (std::int64_t j = 2; j < grid.ny - 2; ++j) {
    for (std::int64_t i = 2; i < grid.nx - 2; ++i) {
      const auto e = static_cast<std::size_t>(i + grid.nx * j);
      const auto [x, y] = quad_centroid(grid, moved_xy, e);
      const double exact = u(x, y);
      errors.first = std::max(errors.first, std::abs(first[e] - exact));
      errors.second = std::max(errors.second, std::abs(second[e] - exact));
      errors.material_second = std::max(errors.material_second, std::abs(material_second[e] - exact));
    }
  }
  return errors;
}

// Under a uniform translation both orders are exact for linear data: the
// first-order update u_e + Co_x (u_{i+1} - u_e) + Co_y (u_{j+1} - u_e) is
// the linear field at the shifted centroid.
TEST(SecondOrderRemap, LinearFieldUnderTranslationIsExact) {
  const CartesianArrays grid(12, 10, 0.1);
  std::vector<double> xy = grid.xy;
  for (std::size_t x = 0; x < xy.size(); x += 2) {
    xy[x] += 0.3 * grid.h;
    xy[x + 1] += 0.2 * grid.h;
  }
  const LinearErrors errors = linear_field_errors(grid, xy);
  EXPECT_LT(errors.second, 1e-13);
  EXPECT_LT(errors.material_second, 1e-13);
  EXPECT_LT(errors.first, 1e-13);
}

// Under a random relocation only second order is exact.
TEST(SecondOrderRemap, LinearFieldUnderRandomRelocationIsExact) {
  const CartesianArrays grid(12, 12, 0.1);
  std::mt19937_64 rng(74);
  const std::vector<double> xy = vof::test::relocated_nodes(grid, grid.xy, 0.25 * grid.h, rng);
  const LinearErrors errors = linear_field_errors(grid, xy);
  EXPECT_LT(errors.second, 1e-13);
  EXPECT_LT(errors.material_second, 1e-13);
  EXPECT_GT(errors.first, 1e-3);
}

// A step in a field (0 left of x = 0.5, 1 right) stays within [0, 1] at
// second order (limited reconstruction, no new extrema) over remaps back
// and forth, and is conserved.
TEST_F(RandomRemaps, SecondOrderMakesNoNewExtrema) {
  std::vector<double> f(2 * n_el()), u(n_el());
  for (std::size_t e = 0; e < n_el(); ++e) {
    f[2 * e] = 1.0;
    u[e] = (static_cast<double>(e % 12) + 0.5) / 12.0 < 0.5 ? 0.0 : 1.0;
  }
  const std::vector<double> v0 = vof::test::element_volumes(base.mesh, grid.n_elements());
  double total = 0.0;
  for (std::size_t e = 0; e < n_el(); ++e) total += u[e] * v0[e];
  MeshHandle moved;
  for (int step = 0; step < 10; ++step) {
    if (step % 2 == 0) moved = relocated();
    const vof_mesh* before = step % 2 == 0 ? base.mesh : moved.mesh;
    const vof_mesh* after = step % 2 == 0 ? moved.mesh : base.mesh;
    Step s(before, after, f, 2);
    std::vector<double> next(n_el());
    ASSERT_EQ(vof_transport_remap_field(s.t.transport, 1, nullptr, u.data(), VOF_REMAP_SECOND_ORDER, next.data()),
              VOF_SUCCESS);
    u = next;
    const std::vector<double> v = vof::test::element_volumes(after, grid.n_elements());
    double now = 0.0;
    for (std::size_t e = 0; e < n_el(); ++e) {
      EXPECT_GE(u[e], -1e-14) << "step " << step << " element " << e;
      EXPECT_LE(u[e], 1.0 + 1e-14) << "step " << step << " element " << e;
      now += u[e] * v[e];
    }
    EXPECT_NEAR(now, total, 1e-13 * total);
  }
}

// Convergence: a smooth field remapped back and forth 20 times between a
// Cartesian mesh and a smoothly deformed copy (displacement 0.25 h sin(pi x)
// sin(pi y), boundary fixed) returns to the Cartesian mesh with an error
// that, for displacements proportional to h, falls like h^2 at first order
// (numerical diffusion ~ displacement * h per step) and faster at second.
double round_trip_error(std::int64_t n, vof_remap_order order) {
  const CartesianArrays grid(n, n, 1.0 / static_cast<double>(n));
  const MeshHandle mesh = grid.create();
  std::vector<double> xy = grid.xy;
  const double pi = 3.14159265358979323846;
  for (std::size_t x = 0; x < xy.size(); x += 2) {
    const double bump = 0.25 * grid.h * std::sin(pi * grid.xy[x]) * std::sin(pi * grid.xy[x + 1]);
    xy[x] += bump;
    xy[x + 1] += 0.5 * bump;
  }
  const MeshHandle moved = vof::test::moved_mesh(mesh.mesh, xy);
  const auto n_el = static_cast<std::size_t>(grid.n_elements());
  std::vector<double> u(n_el), fractions(2 * n_el);
  for (std::size_t e = 0; e < n_el; ++e) {
    const auto [x, y] = quad_centroid(grid, grid.xy, e);
    u[e] = std::sin(2 * pi * x) * std::cos(2 * pi * y);
    fractions[2 * e] = 1.0;
  }
  const std::vector<double> initial = u;
  TransportHandle forth, back;
  EXPECT_EQ(vof_transport_create(mesh.mesh, moved.mesh, 1.0, &forth.transport), VOF_SUCCESS);
  EXPECT_EQ(vof_transport_create(moved.mesh, mesh.mesh, 1.0, &back.transport), VOF_SUCCESS);
  std::vector<double> next(n_el);
  for (int step = 0; step < 10; ++step) {
    EXPECT_EQ(vof_transport_remap_field(forth.transport, 1, nullptr, u.data(), order, next.data()), VOF_SUCCESS);
    EXPECT_EQ(vof_transport_remap_field(back.transport, 1, nullptr, next.data(), order, u.data()), VOF_SUCCESS);
  }
  double error = 0.0;
  for (std::size_t e = 0; e < n_el; ++e) error += std::abs(u[e] - initial[e]) * grid.h * grid.h;
  return error;
}

TEST(SecondOrderRemap, ConvergesFasterThanFirstOrder) {
  const double first_coarse = round_trip_error(16, VOF_REMAP_FIRST_ORDER);
  const double first_fine = round_trip_error(32, VOF_REMAP_FIRST_ORDER);
  const double second_coarse = round_trip_error(16, VOF_REMAP_SECOND_ORDER);
  const double second_fine = round_trip_error(32, VOF_REMAP_SECOND_ORDER);
  const double first_order = std::log2(first_coarse / first_fine);
  const double second_order = std::log2(second_coarse / second_fine);
  std::printf("L1 round-trip error: first order %.3e -> %.3e (order %.2f), second order %.3e -> %.3e (order %.2f)\n",
              first_coarse, first_fine, first_order, second_coarse, second_fine, second_order);
  EXPECT_GT(first_order, 1.5);
  EXPECT_GT(second_order, 2.5);
  EXPECT_LT(second_fine, 0.2 * first_fine);
}

TEST(FieldRemap, RejectsBadArguments) {
  const CartesianArrays grid(2, 2, 0.5);
  const MeshHandle mesh = grid.create();
  TransportHandle t;
  ASSERT_EQ(vof_transport_create(mesh.mesh, mesh.mesh, 1.0, &t.transport), VOF_SUCCESS);
  std::vector<double> values(4, 1.0), out(4, -9.0), densities(8, 1.0), velocity(18, 0.0);
  EXPECT_EQ(vof_transport_remap_material_field(t.transport, 0, 1, nullptr, values.data(), VOF_REMAP_FIRST_ORDER,
                                               out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("vof_transport_materials first"), std::string::npos) << message();
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.transport, densities.data(), velocity.data(), velocity.data(),
                                               nullptr),
            VOF_ERROR_INVALID_ARGUMENT);
  const std::vector<double> f{1, 0, 0.5, 0.5, 0, 1, 1, 0};
  std::vector<double> f_after(8);
  ASSERT_EQ(vof_transport_materials(t.transport, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, f_after.data(), nullptr),
            VOF_SUCCESS);
  EXPECT_EQ(vof_transport_remap_material_field(t.transport, 2, 1, nullptr, values.data(), VOF_REMAP_FIRST_ORDER,
                                               out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("material"), std::string::npos) << message();
  EXPECT_EQ(vof_transport_remap_field(t.transport, 0, nullptr, values.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("n_components"), std::string::npos) << message();
  EXPECT_EQ(vof_transport_remap_field(t.transport, 1, nullptr, values.data(), static_cast<vof_remap_order>(3),
                                      out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_transport_remap_field(t.transport, 1, nullptr, nullptr, VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_transport_remap_field(t.transport, 1, nullptr, values.data(), VOF_REMAP_FIRST_ORDER, nullptr),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_transport_remap_field(nullptr, 1, nullptr, values.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_NULL_POINTER);
  values[3] = std::nan("");
  EXPECT_EQ(vof_transport_remap_field(t.transport, 1, nullptr, values.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_NOT_FINITE);
  EXPECT_NE(message().find("element 3"), std::string::npos) << message();
  values[3] = 1.0;
  std::vector<double> rho{1, 1, -1, 1};
  EXPECT_EQ(vof_transport_remap_field(t.transport, 1, rho.data(), values.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("element 2"), std::string::npos) << message();
  EXPECT_EQ(out, std::vector<double>(4, -9.0));
  densities[5] = std::nan("");
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.transport, densities.data(), velocity.data(), velocity.data(),
                                               nullptr),
            VOF_ERROR_NOT_FINITE);
  EXPECT_NE(message().find("element 2 material 1"), std::string::npos) << message();
  densities[5] = 1.0;
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.transport, nullptr, velocity.data(), velocity.data(), nullptr),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.transport, densities.data(), nullptr, velocity.data(), nullptr),
            VOF_ERROR_NULL_POINTER);
  velocity[7] = INFINITY;
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.transport, densities.data(), velocity.data(), velocity.data(),
                                               nullptr),
            VOF_ERROR_NOT_FINITE);
  EXPECT_NE(message().find("node 3"), std::string::npos) << message();
}

}  // namespace
