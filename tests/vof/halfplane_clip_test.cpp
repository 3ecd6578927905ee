// Clipping by the half-plane n.x - d <= 0 (material side of eq. 62).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/halfplane_clip.hpp"
#include "geometry/polygon_area.hpp"
#include "random_polygons.hpp"
#include "vof/vof.h"

using vof::Vec2;
using vof::test::random_star;

namespace {
const std::vector<Vec2> unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const std::vector<Vec2> u_shape{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};

}  // namespace

TEST(HalfplaneClip, AreaOfSquareAgainstExactValues) {
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {1, 0}, 0.25), 0.25);   // x <= 0.25
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {-1, 0}, -0.25), 0.75);  // x >= 0.25
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {1, 1}, 1.0), 0.5);     // below the diagonal
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {1, 1}, 0.5), 0.125);   // corner triangle
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {0, 1}, 5.0), 1.0);     // all kept
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {0, 1}, -5.0), 0.0);    // all removed
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {0, 1}, 0.0), 0.0);     // line on an edge
  EXPECT_EQ(vof::clip_halfplane_area(unit_square, {0, 1}, 1.0), 1.0);
}

// Fig. 6 of the paper: the dark material 5x + 4y <= 20 on unit squares; the
// element [1,2]x[2,3] is cut at y = (20 - 5x)/4 from 2.5 to 3.75 (clipped at 3).
TEST(HalfplaneClip, PaperFig6Element) {
  const std::vector<Vec2> element{{1, 2}, {2, 2}, {2, 3}, {1, 3}};
  const double x_top = 8.0 / 5.0;  // 5x + 12 = 20
  // exact: trapezoid-minus-corner = 1 - 1/2 (2 - x_top) (3 - 2.5)
  const double exact = 1.0 - 0.5 * (2.0 - x_top) * (3.0 - 2.5);
  EXPECT_NEAR(vof::clip_halfplane_area(element, {5, 4}, 20), exact, 1e-15);
}

TEST(HalfplaneClip, ComplementaryHalfPlanesPartitionThePolygon) {
  std::mt19937_64 rng(74);
  std::uniform_real_distribution<double> u(-1.2, 1.2), angle(0, 2 * std::numbers::pi);
  for (int k = 0; k < 20000; ++k) {
    std::vector<Vec2> p = random_star(rng, 3 + k % 14);
    for (Vec2& v : p) v = v + Vec2{1000.0, -500.0};  // far from the origin
    const double t = angle(rng);
    const Vec2 n{std::cos(t), std::sin(t)};
    const double d = dot(n, Vec2{1000.0, -500.0}) + u(rng);
    const double kept = vof::clip_halfplane_area(p, n, d);
    const double removed = vof::clip_halfplane_area(p, -1.0 * n, -d);
    const double whole = vof::signed_area(p);
    ASSERT_GE(kept, -1e-13);
    ASSERT_GE(removed, -1e-13);
    ASSERT_NEAR(kept + removed, whole, 1e-12 * whole) << k;
  }
}

TEST(HalfplaneClip, NonConvexPolygonFallsIntoTwoPieces) {
  // y <= 2 cuts both prongs of the U: one piece (the base joins them).
  vof::PolygonSet one = vof::clip_halfplane(u_shape, {0, 1}, 2.0);
  ASSERT_EQ(one.size(), 1);
  EXPECT_EQ(vof::signed_area(one.polygon(0)), 5.0);
  // y >= 2 keeps the tops of the two prongs: two separate unit-by-one pieces.
  vof::PolygonSet two = vof::clip_halfplane(u_shape, {0, -1}, -2.0);
  ASSERT_EQ(two.size(), 2);
  EXPECT_EQ(vof::signed_area(two.polygon(0)), 1.0);
  EXPECT_EQ(vof::signed_area(two.polygon(1)), 1.0);
  for (const Vec2& v : two.vertices) EXPECT_GE(v.y, 2.0);
  EXPECT_EQ(vof::clip_halfplane_area(u_shape, {0, -1}, -2.0), 2.0);
  // Clockwise input gives clockwise pieces.
  const std::vector<Vec2> clockwise(u_shape.rbegin(), u_shape.rend());
  vof::PolygonSet cw = vof::clip_halfplane(clockwise, {0, -1}, -2.0);
  ASSERT_EQ(cw.size(), 2);
  EXPECT_EQ(vof::signed_area(cw.polygon(0)), -1.0);
  EXPECT_EQ(vof::signed_area(cw.polygon(1)), -1.0);
}

// A comb whose teeth are cut: the line passes exactly through the vertices
// at the bottom of the gaps, the degenerate case for piece splitting.
TEST(HalfplaneClip, CombCutThroughVerticesGivesOnePiecePerTooth) {
  std::vector<Vec2> comb{{0, 0}, {7, 0}, {7, 3}};
  for (int tooth = 3; tooth >= 1; --tooth) {
    const double x = 2.0 * tooth;
    comb.insert(comb.end(), {{x, 3}, {x, 1}, {x - 1, 1}, {x - 1, 3}});
  }
  comb.push_back({0, 3});
  ASSERT_EQ(vof::signed_area(comb), 21.0 - 3 * 2.0);
  const vof::PolygonSet at_gap_bottom = vof::clip_halfplane(comb, {0, -1}, -1.0);
  EXPECT_EQ(at_gap_bottom.size(), 4);
  const vof::PolygonSet above = vof::clip_halfplane(comb, {0, -1}, -2.0);
  ASSERT_EQ(above.size(), 4);
  double total = 0;
  for (std::int64_t k = 0; k < above.size(); ++k) total += vof::signed_area(above.polygon(k));
  EXPECT_EQ(total, 4.0);
}

TEST(HalfplaneClip, PiecesAgreeWithAreaOnRandomStars) {
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> u(-0.8, 0.8), angle(0, 2 * std::numbers::pi);
  for (int k = 0; k < 5000; ++k) {
    const std::vector<Vec2> p = random_star(rng, 5 + k % 20);
    const double t = angle(rng);
    const Vec2 n{std::cos(t), std::sin(t)};
    const double d = u(rng);
    const vof::PolygonSet pieces = vof::clip_halfplane(p, n, d);
    double total = 0.0;
    for (std::int64_t i = 0; i < pieces.size(); ++i) {
      const double a = vof::signed_area(pieces.polygon(i));
      ASSERT_GT(a, 0.0);
      total += a;
    }
    for (const Vec2& v : pieces.vertices) ASSERT_LE(dot(n, v) - d, 1e-14);
    ASSERT_NEAR(total, vof::clip_halfplane_area(p, n, d), 1e-14) << k;
  }
}

TEST(HalfplaneClip, CApiCapacitiesAndErrors) {
  const double u[16] = {0, 0, 3, 0, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3};
  const double n[2] = {0, -1}, zero[2] = {0, 0};
  int64_t pieces = -1, vertices = -1;
  ASSERT_EQ(vof_clip_halfplane(8, u, n, -2.0, 0, 0, nullptr, nullptr, &pieces, &vertices), VOF_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(pieces, 2);
  EXPECT_EQ(vertices, 8);
  std::vector<int64_t> offsets(3, -7);
  std::vector<double> xy(16, -7.0);
  ASSERT_EQ(vof_clip_halfplane(8, u, n, -2.0, 2, 7, offsets.data(), xy.data(), &pieces, &vertices),
            VOF_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(offsets[0], -7) << "nothing written when too small";
  ASSERT_EQ(vof_clip_halfplane(8, u, n, -2.0, 2, 8, offsets.data(), xy.data(), &pieces, &vertices), VOF_SUCCESS);
  EXPECT_EQ(offsets[0], 0);
  EXPECT_EQ(offsets[1], 4);
  EXPECT_EQ(offsets[2], 8);
  double area = 0;
  ASSERT_EQ(vof_clip_halfplane_area(8, u, n, -2.0, &area), VOF_SUCCESS);
  EXPECT_EQ(area, 2.0);
  EXPECT_EQ(vof_clip_halfplane_area(8, u, zero, -2.0, &area), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_clip_halfplane_area(8, u, n, NAN, &area), VOF_ERROR_NOT_FINITE);
  // an empty result needs no buffers
  ASSERT_EQ(vof_clip_halfplane(8, u, n, -10.0, 0, 0, nullptr, nullptr, &pieces, &vertices), VOF_SUCCESS);
  EXPECT_EQ(pieces, 0);
  // large polygons take the allocating path
  std::vector<double> circle;
  for (int i = 0; i < 100; ++i) {
    circle.push_back(std::cos(2 * M_PI * i / 100));
    circle.push_back(std::sin(2 * M_PI * i / 100));
  }
  const double right[2] = {-1, 0};
  ASSERT_EQ(vof_clip_halfplane_area(100, circle.data(), right, 0.0, &area), VOF_SUCCESS);
  EXPECT_NEAR(area, 0.5 * 50 * std::sin(2 * M_PI / 100), 1e-14);
}
