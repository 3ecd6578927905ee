// The coordinate range of libvof (common/limits.hpp): coordinates beyond
// +-1e50 are refused with VOF_ERROR_INVALID_ARGUMENT naming the argument
// and the vertex (or node), where before they gave success with a wrong or
// non-finite result; at 1e49 the results are exact. Remapped fields whose
// differences overflow are VOF_ERROR_NOT_FINITE with the output untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "remap_test_meshes.hpp"
#include "vof/vof.h"

namespace {

std::string message() { return vof_last_error_message(); }

std::vector<double> square(double h) { return {-h, -h, h, -h, h, h, -h, h}; }

// The reproducers: success with 0, inf or NaN before.
TEST(CoordinateRange, HugePolygonsAreRefusedNamingTheVertex) {
  double area = -1.0, moment[2] = {-1.0, -1.0};
  const std::vector<double> big = square(1e200);
  EXPECT_EQ(vof_polygon_area(4, big.data(), VOF_AREA_REDUCED, &area), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("argument 'xy': vertex 0 has a coordinate of magnitude 1e+200"), std::string::npos)
      << message();
  EXPECT_EQ(area, -1.0);
  const std::vector<double> huge = square(1e300);
  EXPECT_EQ(vof_polygon_moments(4, huge.data(), &area, moment), VOF_ERROR_INVALID_ARGUMENT);
  const double h = 1e154;
  const std::vector<double> a = square(h), b{-h / 2, -h / 2, h, -h / 2, h, h, -h / 2, h};
  EXPECT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, a.data(), 4, b.data(), &area),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("'a_xy'"), std::string::npos) << message();
  const double center[2] = {0.0, 0.0};
  const std::vector<double> unit = square(1.0);
  EXPECT_EQ(vof_polygon_disk_area(4, unit.data(), center, 1e200, &area), VOF_ERROR_INVALID_ARGUMENT);
  const double far_center[2] = {1e51, 0.0};
  EXPECT_EQ(vof_polygon_disk_area(4, unit.data(), far_center, 1.0, &area), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("'center'"), std::string::npos) << message();
}

TEST(CoordinateRange, JustInsideTheRangeResultsAreExact) {
  const double h = 1e49;
  const std::vector<double> a = square(h), b{-h / 2, -h / 2, h, -h / 2, h, h, -h / 2, h};
  double area = 0.0, moment[2] = {0.0, 0.0};
  ASSERT_EQ(vof_polygon_area(4, a.data(), VOF_AREA_REDUCED, &area), VOF_SUCCESS) << message();
  EXPECT_DOUBLE_EQ(area, 4 * h * h);
  ASSERT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, a.data(), 4, b.data(), &area), VOF_SUCCESS);
  EXPECT_DOUBLE_EQ(area, 2.25 * h * h);
  ASSERT_EQ(vof_polygon_moments(4, b.data(), &area, moment), VOF_SUCCESS);
  EXPECT_DOUBLE_EQ(moment[0] / area, 0.25 * h);
}

TEST(CoordinateRange, MeshNodesBeyondTheRangeAreRefusedNamingTheNode) {
  vof::test::CartesianArrays grid(2, 2, 1.0);
  grid.xy[2 * 4] = 2e50;  // node 4, the centre
  vof_mesh* mesh = nullptr;
  EXPECT_EQ(vof_mesh_create(grid.n_nodes(), grid.xy.data(), 4, 4, grid.offsets.data(), grid.nodes.data(), 0, &mesh),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(mesh, nullptr);
  EXPECT_NE(message().find("'node_xy': vertex 4 has a coordinate of magnitude 2e+50"), std::string::npos)
      << message();
  grid.xy[2 * 4] = 1.0;
  vof::test::MeshHandle good = grid.create();
  std::vector<double> moved = grid.xy;
  moved[2 * 4 + 1] = -1e51;
  vof_mesh* bad = nullptr;
  EXPECT_EQ(vof_mesh_create_moved(good.mesh, moved.data(), &bad), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bad, nullptr);
  EXPECT_NE(message().find("node 4 has a coordinate beyond"), std::string::npos) << message();
}

// Second-order remap of values near the double range: their differences
// overflow (NaN before, with success).
TEST(CoordinateRange, OverflowingFieldRemapIsAnErrorAndTouchesNothing) {
  const vof::test::CartesianArrays grid(4, 4, 0.25);
  vof::test::MeshHandle before = grid.create();
  std::vector<double> xy = grid.xy;
  for (std::int64_t x = 0; x < grid.n_nodes(); ++x) {
    if (!grid.on_boundary(x)) xy[static_cast<std::size_t>(2 * x)] += 0.03;
  }
  vof::test::MeshHandle after = vof::test::moved_mesh(before.mesh, xy);
  vof::test::TransportHandle t;
  ASSERT_EQ(vof_transport_create(before.mesh, after.mesh, 1.0, &t.transport), VOF_SUCCESS) << message();
  std::vector<double> values(16);
  for (std::size_t e = 0; e < values.size(); ++e) values[e] = (e % 2 == 0 ? 1.0 : -1.0) * 1.7e308;
  std::vector<double> out(16, 7.0);
  EXPECT_EQ(vof_transport_remap_field(t.transport, 1, nullptr, values.data(), VOF_REMAP_SECOND_ORDER, out.data()),
            VOF_ERROR_NOT_FINITE);
  EXPECT_NE(message().find("the remapped value of element"), std::string::npos) << message();
  EXPECT_EQ(out, std::vector<double>(16, 7.0));
  for (double& v : values) v *= 1e-300;  // the same field at 1.7e8: fine
  EXPECT_EQ(vof_transport_remap_field(t.transport, 1, nullptr, values.data(), VOF_REMAP_SECOND_ORDER, out.data()),
            VOF_SUCCESS)
      << message();
}

}  // namespace
