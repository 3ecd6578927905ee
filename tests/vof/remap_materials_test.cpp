// Material transport (Alg. 6, eq. (73)): exact propagation of an
// axis-aligned interface, conservation and bounds over many ALE remaps with
// two and three materials, the identity step, and argument checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "remap_test_meshes.hpp"
#include "vof/vof.h"

namespace {

using vof::test::CartesianArrays;
using vof::test::MeshHandle;
using vof::test::TransportHandle;

std::string message() { return vof_last_error_message(); }

// A vertical interface x = x0 through the middle of column 3 (f = 1/2
// there, material 0 on the left) translated by a uniform shift of every node
// (boundary included): the fractions on x+ are the exact fractions of the
// half-plane x < x0 in the shifted elements. Youngs' normal is exactly
// horizontal here (the stencil is symmetric and f = 1/2 makes the boundary
// rows symmetric too), so truncation is exact up to round-off.
void check_translated_interface(double sx, double sy, vof_interface_method method = VOF_INTERFACE_YOUNGS,
                                double tolerance = 1e-14) {
  const CartesianArrays grid(8, 4, 0.125);
  const double h = grid.h, x0 = 3.5 * h;
  const MeshHandle mesh = grid.create();
  std::vector<double> fractions;
  for (std::int64_t j = 0; j < grid.ny; ++j) {
    for (std::int64_t i = 0; i < grid.nx; ++i) {
      const double f = i < 3 ? 1.0 : (i == 3 ? 0.5 : 0.0);
      fractions.push_back(f);
      fractions.push_back(1.0 - f);
    }
  }
  std::vector<double> xy = grid.xy;
  for (std::size_t x = 0; x < xy.size(); x += 2) {
    xy[x] += sx * h;
    xy[x + 1] += sy * h;
  }
  const MeshHandle moved = vof::test::moved_mesh(mesh.mesh, xy);
  TransportHandle t;
  ASSERT_EQ(vof_transport_create(mesh.mesh, moved.mesh, 1.0, &t.transport), VOF_SUCCESS) << message();
  std::vector<double> after(fractions.size(), -1.0);
  double repaired = -1.0;
  ASSERT_EQ(vof_transport_materials(t.transport, 2, fractions.data(), method, nullptr, after.data(), &repaired),
            VOF_SUCCESS)
      << message();
  EXPECT_LE(repaired, 1e-15);
  for (std::int64_t j = 0; j < grid.ny; ++j) {
    for (std::int64_t i = 0; i < grid.nx; ++i) {
      const double left = static_cast<double>(i) * h + sx * h;
      const double exact = std::clamp((x0 - left) / h, 0.0, 1.0);
      const auto e = static_cast<std::size_t>(i + grid.nx * j);
      EXPECT_NEAR(after[2 * e], exact, tolerance) << "element (" << i << ", " << j << ")";
      EXPECT_NEAR(after[2 * e + 1], 1.0 - exact, tolerance) << "element (" << i << ", " << j << ")";
    }
  }
  // Boundary exchange: material 0 leaves through the left boundary (the
  // left column is pure 0), material 1 enters through the right one; the
  // bottom and top boundaries exchange the interface column's mixture.
  std::vector<double> boundary(2);
  ASSERT_EQ(vof_transport_boundary_volumes(t.transport, boundary.data()), VOF_SUCCESS);
  const double height = static_cast<double>(grid.ny) * h;
  EXPECT_NEAR(boundary[0], -sx * h * height, tolerance * h * h);
  EXPECT_NEAR(boundary[1], sx * h * height, tolerance * h * h);
}

TEST(MaterialTransport, TranslatedVerticalInterfaceIsExact) { check_translated_interface(0.7, 0.0); }
TEST(MaterialTransport, DiagonallyTranslatedVerticalInterfaceIsExact) { check_translated_interface(0.3, 0.2); }
TEST(MaterialTransport, BackwardsTranslatedVerticalInterfaceIsExact) { check_translated_interface(-0.6, -0.1); }
// LVIRA finds the same line to its angle tolerance (1e-12 rad).
TEST(MaterialTransport, TranslatedVerticalInterfaceIsExactWithLvira) {
  check_translated_interface(0.3, 0.2, VOF_INTERFACE_LVIRA, 1e-11);
}

// Two unit squares, material 0 left and 1 right; the shared edge turns
// about its midpoint (bottom node +0.2 in x, top node -0.2): its swept
// region is two lobes of 0.05 of opposite sign and zero net volume. Each
// lobe is transported from its own donor, so each element gives the other
// 0.05 of its material -- the exact fractions of x < 1 in the new elements.
TEST(MaterialTransport, TurningEdgeExchangesBothLobes) {
  const CartesianArrays grid(2, 1, 1.0);
  const MeshHandle mesh = grid.create();
  std::vector<double> xy = grid.xy;
  xy[2 * 1] += 0.2;  // node (1, 0)
  xy[2 * 4] -= 0.2;  // node (1, 1)
  const MeshHandle moved = vof::test::moved_mesh(mesh.mesh, xy);
  TransportHandle t;
  ASSERT_EQ(vof_transport_create(mesh.mesh, moved.mesh, 1.0, &t.transport), VOF_SUCCESS) << message();
  std::vector<double> edge(8);
  ASSERT_EQ(vof_transport_volumes(t.transport, edge.data(), nullptr, nullptr), VOF_SUCCESS);
  EXPECT_NEAR(edge[1], 0.0, 1e-17);
  const std::vector<double> f{1, 0, 0, 1};
  std::vector<double> after(4);
  ASSERT_EQ(vof_transport_materials(t.transport, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(), nullptr),
            VOF_SUCCESS);
  EXPECT_NEAR(after[0], 0.95, 1e-15);
  EXPECT_NEAR(after[1], 0.05, 1e-15);
  EXPECT_NEAR(after[2], 0.05, 1e-15);
  EXPECT_NEAR(after[3], 0.95, 1e-15);
}

// Initial fractions of 2 or 3 materials on the unit square: a disk, a lower
// band outside the disk, and the rest.
std::vector<double> initial_fractions(const vof_mesh* mesh, std::int64_t n_elements, int n_materials) {
  std::vector<double> disk(static_cast<std::size_t>(n_elements)), band(disk.size());
  const double centre[2] = {0.45, 0.55};
  EXPECT_EQ(vof_mesh_volume_fractions_disk(mesh, centre, 0.27, disk.data()), VOF_SUCCESS);
  const double rectangle[8] = {-1, -1, 2, -1, 2, 0.37, -1, 0.37};
  EXPECT_EQ(vof_mesh_volume_fractions_polygon(mesh, 4, rectangle, band.data()), VOF_SUCCESS);
  std::vector<double> f;
  for (std::size_t e = 0; e < disk.size(); ++e) {
    f.push_back(disk[e]);
    if (n_materials == 3) {
      const double b = (1.0 - disk[e]) * band[e];
      f.push_back(b);
      f.push_back(std::max(0.0, 1.0 - disk[e] - b));
    } else {
      f.push_back(1.0 - disk[e]);
    }
  }
  return f;
}

std::vector<double> material_volumes(const std::vector<double>& f, const std::vector<double>& v, int n) {
  std::vector<double> total(static_cast<std::size_t>(n), 0.0);
  for (std::size_t e = 0; e < v.size(); ++e) {
    for (int k = 0; k < n; ++k) total[static_cast<std::size_t>(k)] += f[e * static_cast<std::size_t>(n) + static_cast<std::size_t>(k)] * v[e];
  }
  return total;
}

// 50 remaps back and forth between a Cartesian mesh and random relocations
// of its interior nodes (boundary fixed: no boundary exchange).
void check_conservation(int n_materials) {
  const CartesianArrays grid(16, 16, 1.0 / 16);
  const MeshHandle base = grid.create();
  std::vector<double> f = initial_fractions(base.mesh, grid.n_elements(), n_materials);
  const std::vector<double> v0 = vof::test::element_volumes(base.mesh, grid.n_elements());
  const std::vector<double> initial = material_volumes(f, v0, n_materials);
  std::mt19937_64 rng(2015);
  MeshHandle relocated;
  double total_repaired = 0.0;
  for (int step = 0; step < 50; ++step) {
    if (step % 2 == 0) relocated = vof::test::moved_mesh(base.mesh, vof::test::relocated_nodes(grid, grid.xy, 0.2 * grid.h, rng));
    const vof_mesh* before = step % 2 == 0 ? base.mesh : relocated.mesh;
    const vof_mesh* after = step % 2 == 0 ? relocated.mesh : base.mesh;
    TransportHandle t;
    ASSERT_EQ(vof_transport_create(before, after, 1.0, &t.transport), VOF_SUCCESS) << message();
    std::vector<double> next(f.size());
    double repaired = 0.0;
    ASSERT_EQ(vof_transport_materials(t.transport, n_materials, f.data(), VOF_INTERFACE_YOUNGS, nullptr,
                                      next.data(), &repaired),
              VOF_SUCCESS)
        << "step " << step << ": " << message();
    total_repaired += repaired;
    f = next;
    const std::vector<double> v = vof::test::element_volumes(after, grid.n_elements());
    const std::vector<double> now = material_volumes(f, v, n_materials);
    for (int k = 0; k < n_materials; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      EXPECT_NEAR(now[uk], initial[uk], 1e-12 * initial[uk]) << "step " << step << " material " << k;
    }
    for (std::size_t e = 0; e < v.size(); ++e) {
      double sum = 0.0;
      for (int k = 0; k < n_materials; ++k) {
        const double fk = f[e * static_cast<std::size_t>(n_materials) + static_cast<std::size_t>(k)];
        EXPECT_GE(fk, 0.0);
        EXPECT_LE(fk, 1.0);
        sum += fk;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
    }
    std::vector<double> boundary(static_cast<std::size_t>(n_materials), 1.0);
    ASSERT_EQ(vof_transport_boundary_volumes(t.transport, boundary.data()), VOF_SUCCESS);
    for (const double b : boundary) EXPECT_EQ(b, 0.0);
    std::vector<double> unplaced(static_cast<std::size_t>(n_materials), 1.0);
    ASSERT_EQ(vof_transport_unplaced_volumes(t.transport, unplaced.data()), VOF_SUCCESS);
    for (int k = 0; k < n_materials; ++k) {
      EXPECT_LE(std::abs(unplaced[static_cast<std::size_t>(k)]), 1e-15 * initial[static_cast<std::size_t>(k)]);
    }
  }
  EXPECT_LT(total_repaired, 1e-12);
}

TEST(MaterialTransport, ConservesTwoMaterialsOverFiftyRemaps) { check_conservation(2); }
TEST(MaterialTransport, ConservesThreeMaterialsOverFiftyRemaps) { check_conservation(3); }

// Seventeen materials mixed in every element: each donor is cut 16 times
// (beyond the stack storage of the clipped polygons); every material is
// conserved and the fractions stay valid.
TEST(MaterialTransport, ManyMaterialsAreConserved) {
  const int n_materials = 17;
  const CartesianArrays grid(5, 5, 0.2);
  const MeshHandle mesh = grid.create();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  std::vector<double> f;
  for (std::int64_t e = 0; e < grid.n_elements(); ++e) {
    std::vector<double> w(n_materials);
    double sum = 0.0;
    for (double& x : w) sum += (x = weight(rng));
    for (const double x : w) f.push_back(x / sum);
  }
  const MeshHandle moved = vof::test::moved_mesh(mesh.mesh, vof::test::relocated_nodes(grid, grid.xy, 0.05, rng));
  TransportHandle t;
  ASSERT_EQ(vof_transport_create(mesh.mesh, moved.mesh, 1.0, &t.transport), VOF_SUCCESS) << message();
  std::vector<double> after(f.size());
  ASSERT_EQ(vof_transport_materials(t.transport, n_materials, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(),
                                    nullptr),
            VOF_SUCCESS)
      << message();
  const std::vector<double> before_total =
      material_volumes(f, vof::test::element_volumes(mesh.mesh, grid.n_elements()), n_materials);
  const std::vector<double> after_total =
      material_volumes(after, vof::test::element_volumes(moved.mesh, grid.n_elements()), n_materials);
  for (int k = 0; k < n_materials; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    EXPECT_NEAR(after_total[uk], before_total[uk], 1e-12 * before_total[uk]) << "material " << k;
  }
  for (const double x : after) {
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 1.0);
  }
}

TEST(MaterialTransport, IdentityStepChangesNothing) {
  const CartesianArrays grid(10, 10, 0.1);
  const MeshHandle mesh = grid.create();
  const std::vector<double> f = initial_fractions(mesh.mesh, grid.n_elements(), 3);
  const MeshHandle same = vof::test::moved_mesh(mesh.mesh, grid.xy);
  TransportHandle t;
  ASSERT_EQ(vof_transport_create(mesh.mesh, same.mesh, 1.0, &t.transport), VOF_SUCCESS);
  std::vector<double> after(f.size());
  double repaired = -1.0;
  ASSERT_EQ(vof_transport_materials(t.transport, 3, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(), &repaired),
            VOF_SUCCESS)
      << message();
  EXPECT_EQ(repaired, 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(after[i], f[i], 2e-16) << i;
}

TEST(MaterialTransport, MaterialOrderInTheIndexBase) {
  const CartesianArrays grid(6, 6, 1.0 / 6);
  std::vector<std::int64_t> offsets = grid.offsets, nodes = grid.nodes;
  for (auto& o : offsets) ++o;
  for (auto& x : nodes) ++x;
  vof_mesh* mesh = nullptr;
  ASSERT_EQ(vof_mesh_create(grid.n_nodes(), grid.xy.data(), 36, 36, offsets.data(), nodes.data(), 1, &mesh),
            VOF_SUCCESS);
  const std::vector<double> f = initial_fractions(mesh, 36, 3);
  std::vector<double> xy = grid.xy;
  for (std::size_t x = 0; x < xy.size(); x += 2) xy[x] += 0.02;
  vof_mesh* moved = nullptr;
  ASSERT_EQ(vof_mesh_create_moved(mesh, xy.data(), &moved), VOF_SUCCESS);
  vof_transport* t = nullptr;
  ASSERT_EQ(vof_transport_create(mesh, moved, 1.0, &t), VOF_SUCCESS);
  std::vector<double> after(f.size());
  const int32_t order[3] = {3, 1, 2};
  EXPECT_EQ(vof_transport_materials(t, 3, f.data(), VOF_INTERFACE_YOUNGS, order, after.data(), nullptr), VOF_SUCCESS)
      << message();
  const int32_t zero_based[3] = {2, 0, 1};
  EXPECT_EQ(vof_transport_materials(t, 3, f.data(), VOF_INTERFACE_YOUNGS, zero_based, after.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("material_order"), std::string::npos) << message();
  // Range-checked before the shift to 0-based (INT32_MIN - 1 would overflow).
  const int32_t extreme[3] = {3, std::numeric_limits<int32_t>::min(), 2};
  EXPECT_EQ(vof_transport_materials(t, 3, f.data(), VOF_INTERFACE_YOUNGS, extreme, after.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("material_order[1] = -2147483648"), std::string::npos) << message();
  vof_transport_destroy(&t);
  vof_mesh_destroy(&moved);
  vof_mesh_destroy(&mesh);
}

TEST(MaterialTransport, RejectsBadArguments) {
  const CartesianArrays grid(2, 2, 0.5);
  const MeshHandle mesh = grid.create();
  TransportHandle t;
  ASSERT_EQ(vof_transport_create(mesh.mesh, mesh.mesh, 1.0, &t.transport), VOF_SUCCESS);
  std::vector<double> f{0.3, 0.7, 1, 0, 0, 1, 0.5, 0.5};
  std::vector<double> after(8, -7.0);
  std::vector<double> boundary(2);
  EXPECT_EQ(vof_transport_boundary_volumes(t.transport, boundary.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("vof_transport_materials first"), std::string::npos) << message();
  EXPECT_EQ(vof_transport_materials(t.transport, 1, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("n_materials"), std::string::npos) << message();
  EXPECT_EQ(vof_transport_materials(nullptr, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(), nullptr),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_transport_materials(t.transport, 2, nullptr, VOF_INTERFACE_YOUNGS, nullptr, after.data(), nullptr),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_transport_materials(t.transport, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, nullptr, nullptr),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_transport_materials(t.transport, 2, f.data(), static_cast<vof_interface_method>(7), nullptr,
                                    after.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT);
  f[2] = 0.9;  // element 1 sums to 0.9
  EXPECT_EQ(vof_transport_materials(t.transport, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("element 1"), std::string::npos) << message();
  f[2] = std::nan("");
  EXPECT_EQ(vof_transport_materials(t.transport, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(), nullptr),
            VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(after, std::vector<double>(8, -7.0));  // untouched on failure
  EXPECT_EQ(vof_transport_boundary_volumes(t.transport, boundary.data()), VOF_ERROR_INVALID_ARGUMENT);
  f[2] = 1.0;
  ASSERT_EQ(vof_transport_materials(t.transport, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, after.data(), nullptr),
            VOF_SUCCESS);
  EXPECT_EQ(after, f);
  EXPECT_EQ(vof_transport_boundary_volumes(t.transport, nullptr), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_transport_boundary_volumes(nullptr, boundary.data()), VOF_ERROR_NULL_POINTER);
}

}  // namespace
