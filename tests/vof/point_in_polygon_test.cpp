// Point-in-polygon by crossing number and winding number (Sect. 5.2).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/point_in_polygon.hpp"
#include "vof/vof.h"

using vof::Vec2;

namespace {
const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
// U shape: the notch (1..2) x (1..3) is outside.
const std::vector<Vec2> u_shape{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
// Pentagram drawn in one stroke: the central pentagon has winding number 2.
std::vector<Vec2> pentagram() {
  std::vector<Vec2> p;
  for (int i = 0; i < 5; ++i) {
    const double t = M_PI / 2 + 2 * M_PI * (2 * i) / 5;
    p.push_back({std::cos(t), std::sin(t)});
  }
  return p;
}
}  // namespace

TEST(PointInPolygon, ConvexInsideOutsideBoundary) {
  EXPECT_EQ(vof::locate_by_crossing({1, 1}, square), VOF_INSIDE);
  EXPECT_EQ(vof::locate_by_crossing({3, 1}, square), VOF_OUTSIDE);
  EXPECT_EQ(vof::locate_by_crossing({-1, 1}, square), VOF_OUTSIDE);
  EXPECT_EQ(vof::locate_by_crossing({2, 1}, square), VOF_ON_BOUNDARY);
  EXPECT_EQ(vof::locate_by_crossing({0, 0}, square), VOF_ON_BOUNDARY);
  EXPECT_EQ(vof::locate_by_crossing({1, 2}, square), VOF_ON_BOUNDARY);
  EXPECT_EQ(vof::locate_by_winding({1, 1}, square).winding_number, 1);
  const std::vector<Vec2> clockwise(square.rbegin(), square.rend());
  EXPECT_EQ(vof::locate_by_winding({1, 1}, clockwise).winding_number, -1);
}

// Rays through vertices and along horizontal edges are where naive
// crossing counts go wrong.
TEST(PointInPolygon, RayThroughVerticesAndAlongEdges) {
  EXPECT_EQ(vof::locate_by_crossing({0.5, 1}, u_shape), VOF_INSIDE);   // ray passes (1,1),(2,1)
  EXPECT_EQ(vof::locate_by_crossing({1.5, 2}, u_shape), VOF_OUTSIDE);  // in the notch
  EXPECT_EQ(vof::locate_by_crossing({1.5, 1}, u_shape), VOF_ON_BOUNDARY);
  EXPECT_EQ(vof::locate_by_crossing({-1, 3}, u_shape), VOF_OUTSIDE);   // ray along the top edges
  EXPECT_EQ(vof::locate_by_crossing({1.5, 3}, u_shape), VOF_OUTSIDE);  // between the prongs' tops
  EXPECT_EQ(vof::locate_by_crossing({2.5, 3}, u_shape), VOF_ON_BOUNDARY);
  EXPECT_EQ(vof::locate_by_crossing({-1, 0}, u_shape), VOF_OUTSIDE);
  const std::vector<Vec2> diamond{{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  EXPECT_EQ(vof::locate_by_crossing({-0.5, 0}, diamond), VOF_INSIDE);  // ray through vertex (1,0)
  EXPECT_EQ(vof::locate_by_crossing({-2, 0}, diamond), VOF_OUTSIDE);   // ray through two vertices
  EXPECT_EQ(vof::locate_by_crossing({-2, 1}, diamond), VOF_OUTSIDE);   // ray grazing the top
}

TEST(PointInPolygon, SelfIntersectingEvenOddVersusNonZero) {
  const std::vector<Vec2> star = pentagram();
  EXPECT_EQ(vof::locate_by_crossing({0, 0}, star), VOF_OUTSIDE);
  const vof::WindingResult w = vof::locate_by_winding({0, 0}, star);
  EXPECT_EQ(w.winding_number, 2);
  EXPECT_EQ(w.location, VOF_INSIDE);
  // a point in a tip: inside under both rules, winding number 1
  EXPECT_EQ(vof::locate_by_crossing({0, 0.7}, star), VOF_INSIDE);
  EXPECT_EQ(vof::locate_by_winding({0, 0.7}, star).winding_number, 1);
  EXPECT_EQ(vof::locate_by_winding({0, 2}, star).winding_number, 0);
}

TEST(PointInPolygon, BoundaryIsExactAtOneUlp) {
  const std::vector<Vec2> tri{{0, 0}, {3, 3}, {0, 3}};
  const double ulp = std::ldexp(1.0, -52);
  EXPECT_EQ(vof::locate_by_crossing({1, 1}, tri), VOF_ON_BOUNDARY);
  EXPECT_EQ(vof::locate_by_crossing({1, 1 + ulp}, tri), VOF_INSIDE);
  EXPECT_EQ(vof::locate_by_crossing({1, 1 - ulp}, tri), VOF_OUTSIDE);
  EXPECT_EQ(vof::locate_by_winding({1, 1 + ulp}, tri).winding_number, 1);
}

TEST(PointInPolygon, CApi) {
  const double xy[8] = {0, 0, 2, 0, 2, 2, 0, 2}, p[2] = {1, 1}, q[2] = {2, 2};
  vof_location loc = VOF_OUTSIDE;
  int32_t w = 0;
  ASSERT_EQ(vof_point_in_polygon_crossing(p, 4, xy, &loc), VOF_SUCCESS);
  EXPECT_EQ(loc, VOF_INSIDE);
  ASSERT_EQ(vof_point_in_polygon_winding(q, 4, xy, &w, &loc), VOF_SUCCESS);
  EXPECT_EQ(loc, VOF_ON_BOUNDARY);
  EXPECT_EQ(w, 0);
  EXPECT_EQ(vof_point_in_polygon_crossing(p, 2, xy, &loc), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_point_in_polygon_winding(p, 4, xy, nullptr, &loc), VOF_ERROR_NULL_POINTER);
}
