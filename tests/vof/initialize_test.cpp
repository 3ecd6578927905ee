// Exact areas of polygon ∩ disk / ellipse and the initial volume fractions
// of eq. (68) for polygonal, round and implicit regions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/disk_area.hpp"
#include "geometry/halfplane_clip.hpp"
#include "vof/vof.h"

using vof::Vec2;
constexpr double pi = std::numbers::pi;

namespace {

const std::vector<Vec2> unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// |[0,1]^2 ∩ disk(0, r)| for 1 <= r <= sqrt 2, by integrating min(1, sqrt(r^2 - x^2)).
double square_quarter_disk_area(double r) {
  const double s = std::sqrt(r * r - 1.0);
  return s + 0.5 * r * r * (std::asin(1.0 / r) - std::asin(s / r));
}

// An n x n mesh of [x0, x0 + n h]^2 as a vof_mesh.
struct CartesianMesh {
  vof_mesh* mesh = nullptr;
  std::vector<double> volumes;
  CartesianMesh(int n, double x0, double h) {
    std::vector<double> xy;
    std::vector<int64_t> offsets{0}, nodes;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) xy.insert(xy.end(), {x0 + i * h, x0 + j * h});
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int64_t a = j * (n + 1) + i;
        nodes.insert(nodes.end(), {a, a + 1, a + n + 2, a + n + 1});
        offsets.push_back(static_cast<int64_t>(nodes.size()));
        volumes.push_back(h * h);
      }
    EXPECT_EQ(vof_mesh_create((n + 1) * (n + 1), xy.data(), n * n, n * n, offsets.data(), nodes.data(), 0, &mesh),
              VOF_SUCCESS);
  }
  ~CartesianMesh() { vof_mesh_destroy(&mesh); }
  double material_volume(const std::vector<double>& f) const {
    double v = 0;
    for (std::size_t e = 0; e < f.size(); ++e) v += f[e] * volumes[e];
    return v;
  }
};

}  // namespace

TEST(DiskArea, ClosedFormCases) {
  EXPECT_NEAR(vof::polygon_disk_area(unit_square, {0.5, 0.5}, 0.3), pi * 0.09, 1e-15);  // disk inside
  // disk minus the four circular segments beyond the edges (0.5 < r < sqrt 0.5)
  EXPECT_NEAR(vof::polygon_disk_area(unit_square, {0.5, 0.5}, 0.6),
              pi * 0.36 - 4 * (0.36 * std::acos(0.5 / 0.6) - 0.5 * std::sqrt(0.36 - 0.25)), 1e-15);
  EXPECT_NEAR(vof::polygon_disk_area(unit_square, {0.5, 0.5}, 2.0), 1.0, 1e-15);        // square inside
  EXPECT_NEAR(vof::polygon_disk_area(unit_square, {0, 0}, 1.0), pi / 4, 1e-15);         // quarter disk
  EXPECT_NEAR(vof::polygon_disk_area(unit_square, {0, 0}, 1.2), square_quarter_disk_area(1.2), 1e-15);
  EXPECT_EQ(vof::polygon_disk_area(unit_square, {3, 3}, 1.0), 0.0);                     // apart
  const std::vector<Vec2> clockwise(unit_square.rbegin(), unit_square.rend());
  EXPECT_NEAR(vof::polygon_disk_area(clockwise, {0, 0}, 1.0), -pi / 4, 1e-15);
  // half disk: the strip above a diameter
  const std::vector<Vec2> strip{{-2, 0}, {2, 0}, {2, 2}, {-2, 2}};
  EXPECT_NEAR(vof::polygon_disk_area(strip, {0, 0}, 0.5), pi / 8, 1e-15);
}

// Complementary half-planes split the disk area exactly, whatever the cut.
TEST(DiskArea, PiecesOfADiskAddUp) {
  const Vec2 c{10.3, -4.1};
  const double r = 0.37;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.1 + 0.05 * k, offset = 0.9 * r * std::sin(1.7 * k);
    const Vec2 n{std::cos(t), std::sin(t)};
    // a big square cut by the line n.x = n.c + offset, as two polygons
    std::vector<Vec2> box{{c.x - 1, c.y - 1}, {c.x + 1, c.y - 1}, {c.x + 1, c.y + 1}, {c.x - 1, c.y + 1}};
    const vof::PolygonSet below = vof::clip_halfplane(box, n, dot(n, c) + offset);
    const vof::PolygonSet above = vof::clip_halfplane(box, -1.0 * n, -(dot(n, c) + offset));
    ASSERT_EQ(below.size(), 1);
    ASSERT_EQ(above.size(), 1);
    const double a = vof::polygon_disk_area(below.polygon(0), c, r), b = vof::polygon_disk_area(above.polygon(0), c, r);
    ASSERT_NEAR(a + b, pi * r * r, 1e-15) << k;
    // the circular segment beyond the chord at distance |offset|
    const double h = std::abs(offset), segment = r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h);
    ASSERT_NEAR(offset >= 0 ? b : a, segment, 2e-15) << k;
  }
}

TEST(EllipseArea, InsideAndCut) {
  const vof::Ellipse e{{0.5, 0.5}, 0.3, 0.1, pi / 6};
  EXPECT_NEAR(vof::polygon_ellipse_area(unit_square, e), pi * 0.03, 1e-15);
  // an axis-aligned ellipse cut through its centre by a square edge: half of it
  const vof::Ellipse on_edge{{1.0, 0.5}, 0.2, 0.4, 0.0};
  EXPECT_NEAR(vof::polygon_ellipse_area(unit_square, on_edge), 0.5 * pi * 0.08, 1e-15);
  // rotating by pi/2 swaps the semi-axes
  const vof::Ellipse turned{{1.0, 0.5}, 0.4, 0.2, pi / 2};
  EXPECT_NEAR(vof::polygon_ellipse_area(unit_square, turned), 0.5 * pi * 0.08, 1e-15);
}

TEST(InitialFractions, DiskOnMeshConservesItsArea) {
  CartesianMesh m(64, -1.0, 2.0 / 64);
  std::vector<double> f(64 * 64);
  const double center[2] = {0.1234, -0.2345};
  ASSERT_EQ(vof_mesh_volume_fractions_disk(m.mesh, center, 0.4, f.data()), VOF_SUCCESS);
  EXPECT_NEAR(m.material_volume(f), pi * 0.16, 1e-13 * pi * 0.16);
  int mixed = 0;
  for (double v : f) {
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 1.0);
    mixed += v > 0 && v < 1;
  }
  EXPECT_GT(mixed, 50);
  const double semi_axes[2] = {0.5, 0.25};
  ASSERT_EQ(vof_mesh_volume_fractions_ellipse(m.mesh, center, semi_axes, 0.3, f.data()), VOF_SUCCESS);
  EXPECT_NEAR(m.material_volume(f), pi * 0.125, 1e-13);
}

TEST(InitialFractions, PolygonOnMeshMatchesTheFig6Triangle) {
  CartesianMesh m(5, 0.0, 1.0);
  std::vector<double> f(25);
  const double triangle[6] = {0, 0, 4, 0, 0, 5};
  ASSERT_EQ(vof_mesh_volume_fractions_polygon(m.mesh, 3, triangle, f.data()), VOF_SUCCESS);
  // Fig. 6/7: f of element [i,i+1] x [j,j+1] is its area under 5x + 4y <= 20.
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const std::vector<Vec2> element{{1.0 * i, 1.0 * j}, {i + 1.0, 1.0 * j}, {i + 1.0, j + 1.0}, {1.0 * i, j + 1.0}};
      EXPECT_NEAR(f[j * 5 + i], vof::clip_halfplane_area(element, {5, 4}, 20), 1e-15) << "element " << j * 5 + i + 1;
    }
  EXPECT_NEAR(m.material_volume(f), 10.0, 1e-14);
}

namespace {
double circle_level_set(double x, double y, void* data) {
  const double* c = static_cast<const double*>(data);  // {cx, cy, r}
  return std::hypot(x - c[0], y - c[1]) - c[2];
}
double nan_level_set(double, double, void*) { return NAN; }
}  // namespace

// The implicit circle against the exact disk fractions: the achieved error
// is reported honestly and meets the request.
TEST(InitialFractions, ImplicitCircleConvergesToTheExactFractions) {
  CartesianMesh m(32, 0.0, 1.0 / 32);
  double circle[3] = {0.5, 0.75, 0.15};
  std::vector<double> exact(32 * 32), f(32 * 32);
  ASSERT_EQ(vof_mesh_volume_fractions_disk(m.mesh, circle, circle[2], exact.data()), VOF_SUCCESS);
  for (double tolerance : {1e-4, 1e-6, 1e-8}) {
    double estimate = -1;
    ASSERT_EQ(vof_mesh_volume_fractions_implicit(m.mesh, circle_level_set, circle, tolerance, f.data(), &estimate),
              VOF_SUCCESS);
    double worst = 0;
    for (std::size_t e = 0; e < f.size(); ++e) worst = std::max(worst, std::abs(f[e] - exact[e]));
    EXPECT_LE(estimate, tolerance);
    EXPECT_LE(worst, tolerance) << "tolerance " << tolerance;
    // an estimate, not a bound; with the extrapolation it errs on the safe side
    EXPECT_LE(worst, 2.0 * estimate) << "tolerance " << tolerance;
    std::printf("tolerance %.0e: achieved %.3e, estimate %.3e\n", tolerance, worst, estimate);
  }
}

// At the edge of the coordinate range (1e49; beyond 1e50 the mesh is
// refused, coordinate_range_test.cpp) the fractions are right (at 1e200 the
// element areas were inf and the fractions 0; at 1e99 the disk areas' chord
// discriminant overflowed, now an error naming the element).
TEST(InitialFractions, AtTheEdgeOfTheCoordinateRangeAreExact) {
  const double h = 1e49;
  CartesianMesh m(2, 0.0, h);
  ASSERT_NE(m.mesh, nullptr);
  std::vector<double> f(4, -1.0);
  const double c[2] = {h, h}, axes[2] = {h, 0.5 * h};
  ASSERT_EQ(vof_mesh_volume_fractions_disk(m.mesh, c, h, f.data()), VOF_SUCCESS) << vof_last_error_message();
  for (const double x : f) EXPECT_NEAR(x, pi / 4, 1e-14);
  ASSERT_EQ(vof_mesh_volume_fractions_ellipse(m.mesh, c, axes, 0.0, f.data()), VOF_SUCCESS);
  for (const double x : f) EXPECT_NEAR(x, pi / 8, 1e-14);
  const double square[8] = {0, 0, h, 0, h, h, 0, h};
  ASSERT_EQ(vof_mesh_volume_fractions_polygon(m.mesh, 4, square, f.data()), VOF_SUCCESS);
  EXPECT_EQ(f, (std::vector<double>{1.0, 0.0, 0.0, 0.0}));
}

TEST(InitialFractions, CApiErrors) {
  CartesianMesh m(4, 0.0, 1.0);
  std::vector<double> f(16, -1.0);
  const double c[2] = {1, 1}, bad_axes[2] = {1, 0};
  double estimate = 0;
  EXPECT_EQ(vof_mesh_volume_fractions_disk(m.mesh, c, -1.0, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_mesh_volume_fractions_disk(nullptr, c, 1.0, f.data()), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_volume_fractions_ellipse(m.mesh, c, bad_axes, 0.0, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_mesh_volume_fractions_implicit(m.mesh, nan_level_set, nullptr, 1e-6, f.data(), &estimate),
            VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(f[0], -1.0) << "fractions untouched on failure";
  EXPECT_EQ(vof_mesh_volume_fractions_implicit(m.mesh, circle_level_set, nullptr, 0.0, f.data(), &estimate),
            VOF_ERROR_INVALID_ARGUMENT);
  double area = 0;
  const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  EXPECT_EQ(vof_polygon_disk_area(4, sq, c, NAN, &area), VOF_ERROR_NOT_FINITE);
  ASSERT_EQ(vof_polygon_disk_area(4, sq, c, 1.0, &area), VOF_SUCCESS);
  EXPECT_NEAR(area, pi / 4, 1e-15);
}
