// Signed area by both forms of eq. (61), first moments and centroid.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/polygon_area.hpp"
#include "vof/vof.h"

using vof::Vec2;

TEST(PolygonArea, BothFormsOfEq61OnExactCases) {
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(vof::signed_area(square), 4.0);
  EXPECT_EQ(vof::signed_area_reduced(square), 4.0);
  const std::vector<Vec2> clockwise{{0, 0}, {0, 2}, {2, 2}, {2, 0}};
  EXPECT_EQ(vof::signed_area(clockwise), -4.0);
  EXPECT_EQ(vof::signed_area_reduced(clockwise), -4.0);
  const std::vector<Vec2> triangle{{1, 1}, {4, 1}, {1, 5}};
  EXPECT_EQ(vof::signed_area(triangle), 6.0);
  EXPECT_EQ(vof::signed_area_reduced(triangle), 6.0);
}

// The paper's remark on eq. (61): a rectangle twisted into a figure 8 has
// two triangular lobes of opposite sign, total zero.
TEST(PolygonArea, TwistedRectangleHasZeroArea) {
  const std::vector<Vec2> figure_eight{{0, 0}, {2, 1}, {2, 0}, {0, 1}};
  EXPECT_EQ(vof::signed_area(figure_eight), 0.0);
  EXPECT_EQ(vof::signed_area_reduced(figure_eight), 0.0);
}

TEST(PolygonArea, FormsAgreeOnRandomPolygons) {
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int k = 0; k < 10000; ++k) {
    std::vector<Vec2> p(3 + k % 20);
    for (Vec2& v : p) v = {u(rng), u(rng)};
    double scale = 0.0;
    for (const Vec2& v : p) scale += std::abs(v.x) + std::abs(v.y);
    EXPECT_NEAR(vof::signed_area(p), vof::signed_area_reduced(p), 1e-13 * scale * scale);
  }
}

TEST(PolygonArea, RegularPolygonAreaAndCentroid) {
  const int m = 64;
  const double r = 3.0;
  const Vec2 c{100.25, -7.5};
  std::vector<Vec2> p;
  for (int i = 0; i < m; ++i) {
    const double t = 2.0 * std::numbers::pi * i / m;
    p.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  const double exact = 0.5 * m * r * r * std::sin(2.0 * std::numbers::pi / m);
  const vof::PolygonMoments mo = vof::polygon_moments(p);
  EXPECT_NEAR(mo.area, exact, 1e-12 * exact);
  EXPECT_NEAR(mo.first_moment.x / mo.area, c.x, 1e-12 * std::abs(c.x));
  EXPECT_NEAR(mo.first_moment.y / mo.area, c.y, 1e-12 * std::abs(c.y));
}

TEST(PolygonArea, RectangleMomentsAreExact) {
  const std::vector<Vec2> rect{{1, 2}, {3, 2}, {3, 5}, {1, 5}};
  const vof::PolygonMoments mo = vof::polygon_moments(rect);
  EXPECT_EQ(mo.area, 6.0);
  EXPECT_EQ(mo.first_moment.x, 12.0);  // area * 2
  EXPECT_EQ(mo.first_moment.y, 21.0);  // area * 3.5
}

TEST(PolygonArea, CApi) {
  const double tri[6] = {0, 0, 3, 0, 0, 3};
  double area = 0, q[2] = {0, 0}, c[2] = {0, 0};
  ASSERT_EQ(vof_polygon_area(3, tri, VOF_AREA_REDUCED, &area), VOF_SUCCESS);
  EXPECT_EQ(area, 4.5);
  ASSERT_EQ(vof_polygon_moments(3, tri, &area, q), VOF_SUCCESS);
  EXPECT_DOUBLE_EQ(q[0], 4.5);
  EXPECT_DOUBLE_EQ(q[1], 4.5);
  ASSERT_EQ(vof_polygon_centroid(3, tri, c), VOF_SUCCESS);
  EXPECT_DOUBLE_EQ(c[0], 1.0);
  EXPECT_DOUBLE_EQ(c[1], 1.0);

  const double line[6] = {0, 0, 1, 1, 2, 2};
  EXPECT_EQ(vof_polygon_centroid(3, line, c), VOF_ERROR_DEGENERATE_GEOMETRY);
  EXPECT_DOUBLE_EQ(c[0], 1.0) << "outputs untouched on failure";
  const double nan_tri[6] = {0, 0, NAN, 0, 0, 3};
  EXPECT_EQ(vof_polygon_area(3, nan_tri, VOF_AREA_CROSS_PRODUCT, &area), VOF_ERROR_NOT_FINITE);
  EXPECT_NE(std::string(vof_last_error_message()).find("vertex 1"), std::string::npos);
  EXPECT_EQ(vof_polygon_area(3, tri, static_cast<vof_area_formula>(9), &area), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_polygon_area(3, nullptr, VOF_AREA_CROSS_PRODUCT, &area), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_polygon_area(-1, tri, VOF_AREA_CROSS_PRODUCT, &area), VOF_ERROR_INVALID_ARGUMENT);
}
