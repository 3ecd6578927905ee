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

// An ellipse far smaller than the polygon's coordinates (a semi-axis of
// 1e-80 against a unit square: the mapped polygon reaches 1e80 semi-axes)
// used to give SUCCESS with a NaN area; huge semi-axes and a centroid at
// 1e300 are refused like other coordinates.
TEST(CoordinateRange, EllipsesTooThinForThePolygonAndHugeCentroidsAreRefused) {
  const double center[2] = {0.0, 0.0};
  const std::vector<double> unit = square(1.0), twice = square(2.0);
  double area = -1.0;
  for (const double thin : {1e-80, 1e-160}) {  // below the coordinate range
    const double axes[2] = {thin, 1.0};
    EXPECT_EQ(vof_polygon_ellipse_area(4, twice.data(), center, axes, 0.3, &area), VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(message().find("argument 'semi_axes[0]' is " + std::string(thin == 1e-80 ? "1e-80" : "1e-160") +
                             ", must be in [1e-50, 1e+50] (lengths of the disk areas)"),
              std::string::npos)
        << message();
    EXPECT_EQ(area, -1.0);
  }
  const std::vector<double> far = square(1e10);  // 1e55 semi-axes of 1e-45 from the centre
  const double thin_for_it[2] = {1e-45, 1.0};
  EXPECT_EQ(vof_polygon_ellipse_area(4, far.data(), center, thin_for_it, 0.3, &area), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("are too small for the polygon"), std::string::npos) << message();
  const double thin_but_fine[2] = {1e-40, 1.0};  // 2e40 semi-axes at most: exact
  ASSERT_EQ(vof_polygon_ellipse_area(4, twice.data(), center, thin_but_fine, 0.0, &area), VOF_SUCCESS) << message();
  EXPECT_DOUBLE_EQ(area, std::acos(-1.0) * 1e-40);
  const double huge_axes[2] = {1e60, 1.0};
  EXPECT_EQ(vof_polygon_ellipse_area(4, unit.data(), center, huge_axes, 0.0, &area), VOF_ERROR_INVALID_ARGUMENT);
  const vof::test::CartesianArrays grid(4, 4, 0.25);
  vof::test::MeshHandle mesh = grid.create();
  std::vector<double> fractions(16, -1.0);
  const double axes[2] = {1e-80, 0.5};
  EXPECT_EQ(vof_mesh_volume_fractions_ellipse(mesh.mesh, center, axes, 0.0, fractions.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("semi_axes[0]"), std::string::npos) << message();
  EXPECT_EQ(fractions, std::vector<double>(16, -1.0));
  double centroid[2] = {-1.0, -1.0};
  const std::vector<double> huge = square(1e300);
  EXPECT_EQ(vof_polygon_centroid(4, huge.data(), centroid), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(centroid[0], -1.0);
}

// Non-zero coordinates below 1e-140 (found by the polygon fuzz target): the
// products in the exact predicates underflowed, orient2d((1e-200, 0),
// (0, 0), (1, 1e-160)) returned 0 instead of -1 and the intersection failed
// with "internal error: result boundary does not close". They are refused
// naming the vertex; 0 and 1e-140 itself are fine, and a constructed point
// below 1e-140 comes out as 0 (outputs are valid inputs).
TEST(CoordinateRange, TinyNonZeroCoordinatesAreRefused) {
  const double polygon[8] = {1, 1e-160, 1e-160, 1e-160, 1e-200, 0, 0, 0};
  const std::vector<double> big = square(2.0);
  double area = -1.0;
  EXPECT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, polygon, 4, big.data(), &area),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(message().find("argument 'a_xy': vertex 0 has a coordinate of magnitude 1e-160, below 1e-140 and not 0"),
            std::string::npos)
      << message();
  EXPECT_EQ(area, -1.0);
  const double at_the_limit[8] = {0, 0, 1, 0, 1, 1e-140, 0, 1e-140};
  ASSERT_EQ(vof_polygon_area(4, at_the_limit, VOF_AREA_CROSS_PRODUCT, &area), VOF_SUCCESS) << message();
  EXPECT_EQ(area, 1e-140);
  // The triangle (-1e-140, -1e-140), (1e-140, -1e-140), (0, 1e-140) cut at
  // y = 0 has its corners at x = +-5e-141: written as 0.
  const double triangle[6] = {-1e-140, -1e-140, 1e-140, -1e-140, 0, 1e-140}, normal[2] = {0, 1};
  std::int64_t offsets[2], n_pieces = 0, n_vertices = 0;
  double pieces[16];
  ASSERT_EQ(vof_clip_halfplane(3, triangle, normal, 0.0, 1, 8, offsets, pieces, &n_pieces, &n_vertices), VOF_SUCCESS)
      << message();
  for (std::int64_t i = 0; i < 2 * n_vertices; ++i) EXPECT_TRUE(pieces[i] == 0.0 || std::abs(pieces[i]) >= 1e-140);
  const double p[2] = {1e-150, 0.5};
  vof_location location;
  EXPECT_EQ(vof_point_in_polygon_crossing(p, 4, big.data(), &location), VOF_ERROR_INVALID_ARGUMENT);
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

namespace {

// Counts beyond what any array can hold (2^60, 2^62, INT64_MAX) are invalid
// arguments naming the argument; they used to reach std::vector and come back
// as "internal error" (its length_error). A large but addressable count
// (2^40 vertices) is an allocation that fails: out of memory.
TEST(CountRange, CountsNoArrayCanHoldAreInvalidArguments) {
  const double square[8] = {0, 0, 1, 0, 1, 1, 0, 1}, normal[2] = {1, 0}, p[2] = {0.5, 0.5};
  for (const std::int64_t n : {std::int64_t{1} << 60, std::int64_t{1} << 62, INT64_MAX}) {
    double value = 0.0;
    EXPECT_EQ(vof_polygon_area(n, square, VOF_AREA_CROSS_PRODUCT, &value), VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(vof_last_error_message()).find("argument 'n' is " + std::to_string(n) +
                                                         ", more entries than any array can hold"),
              std::string::npos)
        << vof_last_error_message();
    EXPECT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, n, square, 4, square, &value),
              VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(vof_line_constant(n, square, normal, 0.5, &value), VOF_ERROR_INVALID_ARGUMENT);
    vof_location location;
    EXPECT_EQ(vof_point_in_polygon_crossing(p, n, square, &location), VOF_ERROR_INVALID_ARGUMENT);
    vof_mesh* mesh = nullptr;
    const std::int64_t offsets[2] = {0, 4}, nodes[4] = {0, 1, 2, 3};
    EXPECT_EQ(vof_mesh_create(n, square, 1, 1, offsets, nodes, 0, &mesh), VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(mesh, nullptr);
  }
}

}  // namespace
