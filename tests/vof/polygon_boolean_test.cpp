// General polygon clipping (Greiner & Hormann with Kim & Kim's degenerate
// cases), Sect. 5.2: exact results for the generic case and for every class
// of degeneracy, and the C API contract of vof.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <vector>

#include "geometry/boolean/convex_intersection.hpp"
#include "geometry/boolean/exact_crossing.hpp"
#include "geometry/polygon_area.hpp"
#include "geometry/polygon_boolean.hpp"
#include "vof/vof.h"

using vof::BooleanOp;
using vof::Vec2;
using Polygon = std::vector<Vec2>;

namespace vof {
void PrintTo(const Vec2& v, std::ostream* out) { *out << "(" << v.x << ", " << v.y << ")"; }
}  // namespace vof

namespace {

const Polygon square_0_2{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
const Polygon square_1_3{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
const Polygon u_shape{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
// Self-intersecting: two triangles meeting at the crossing (1, 1).
const Polygon bow_tie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};

Polygon reversed(Polygon p) {
  std::reverse(p.begin(), p.end());
  return p;
}

Polygon shifted(Polygon p, double dx, double dy) {
  for (Vec2& v : p) v = {v.x + dx, v.y + dy};
  return p;
}

bool lexicographic_less(Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); }

// The polygon started at its lexicographically smallest vertex (orientation
// and cyclic order unchanged), so results compare independently of where a
// loop was started.
Polygon canonical(Polygon p) {
  std::rotate(p.begin(), std::min_element(p.begin(), p.end(), lexicographic_less), p.end());
  return p;
}

// A result as canonical polygons, sorted by first vertex.
std::vector<Polygon> canonical_set(const vof::PolygonSet& set) {
  std::vector<Polygon> result;
  for (std::int64_t k = 0; k < set.size(); ++k) {
    const auto p = set.polygon(k);
    result.push_back(canonical(Polygon(p.begin(), p.end())));
  }
  std::sort(result.begin(), result.end(),
            [](const Polygon& p, const Polygon& q) { return lexicographic_less(p.front(), q.front()); });
  return result;
}

// A op B as canonical polygons. An intersection is also computed by the
// general path alone, which must agree with the convex fast path.
std::vector<Polygon> polygons(BooleanOp op, const Polygon& a, const Polygon& b) {
  const std::vector<Polygon> result = canonical_set(vof::polygon_boolean(op, a, b));
  if (op == BooleanOp::intersection) {
    EXPECT_EQ(canonical_set(vof::polygon_boolean_general(op, a, b)), result) << "general path";
  }
  return result;
}

double area(BooleanOp op, const Polygon& a, const Polygon& b) {
  const vof::PolygonSet set = vof::polygon_boolean(op, a, b);
  double sum = 0.0;
  for (std::int64_t k = 0; k < set.size(); ++k) sum += vof::signed_area(set.polygon(k));
  return sum;
}

using Result = std::vector<Polygon>;
constexpr BooleanOp intersection = BooleanOp::intersection;
constexpr BooleanOp union_ = BooleanOp::union_;
constexpr BooleanOp difference = BooleanOp::difference;

}  // namespace

// GH's generic case: proper crossings only.
TEST(PolygonBoolean, OverlappingSquares) {
  EXPECT_EQ(polygons(intersection, square_0_2, square_1_3), (Result{{{1, 1}, {2, 1}, {2, 2}, {1, 2}}}));
  EXPECT_EQ(polygons(union_, square_0_2, square_1_3),
            (Result{{{0, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 3}, {1, 3}, {1, 2}, {0, 2}}}));
  EXPECT_EQ(polygons(difference, square_0_2, square_1_3), (Result{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}));
  EXPECT_EQ(polygons(difference, square_1_3, square_0_2), (Result{{{1, 2}, {2, 2}, {2, 1}, {3, 1}, {3, 3}, {1, 3}}}));
}

TEST(PolygonBoolean, ClockwiseInputGivesCounterClockwiseOutput) {
  for (const BooleanOp op : {intersection, union_, difference}) {
    EXPECT_EQ(polygons(op, reversed(square_0_2), reversed(square_1_3)), polygons(op, square_0_2, square_1_3));
    EXPECT_EQ(polygons(op, square_0_2, reversed(square_1_3)), polygons(op, square_0_2, square_1_3));
  }
}

TEST(PolygonBoolean, NonConvexSplitsIntoSeveralPolygons) {
  const Polygon bar{{-1, 2}, {4, 2}, {4, 4}, {-1, 4}};  // cuts both arms of the U
  EXPECT_EQ(polygons(intersection, u_shape, bar),
            (Result{{{0, 2}, {1, 2}, {1, 3}, {0, 3}}, {{2, 2}, {3, 2}, {3, 3}, {2, 3}}}));
  EXPECT_EQ(area(union_, u_shape, bar), 7.0 + 10.0 - 2.0);
  EXPECT_EQ(polygons(difference, u_shape, bar), (Result{{{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}));
  // the bar minus the arms of the U: one polygon with three teeth
  EXPECT_EQ(polygons(difference, bar, u_shape),
            (Result{{{-1, 2}, {0, 2}, {0, 3}, {1, 3}, {1, 2}, {2, 2}, {2, 3}, {3, 3}, {3, 2}, {4, 2}, {4, 4}, {-1, 4}}}));
  EXPECT_EQ(area(difference, bar, u_shape), 10.0 - 2.0);
}

// Kim & Kim: a vertex of B on an edge of A, B outside (the polygons touch).
TEST(PolygonBoolean, VertexOnEdgeFromOutside) {
  const Polygon b{{2, 1}, {4, 0}, {4, 2}};
  EXPECT_EQ(polygons(intersection, square_0_2, b), Result{});
  EXPECT_EQ(polygons(union_, square_0_2, b), (Result{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{2, 1}, {4, 0}, {4, 2}}}));
  EXPECT_EQ(polygons(difference, square_0_2, b), Result{square_0_2});
}

// A vertex of B on an edge of A, B inside: the difference is A with a hole
// that touches the outer boundary at a point, given as two simple polygons.
TEST(PolygonBoolean, VertexOnEdgeFromInsideGivesTouchingHole) {
  const Polygon b{{2, 1}, {1, 1.5}, {1, 0.5}};
  EXPECT_EQ(polygons(intersection, square_0_2, b), (Result{{{1, 0.5}, {2, 1}, {1, 1.5}}}));
  EXPECT_EQ(polygons(union_, square_0_2, b), Result{square_0_2});
  const Result d = polygons(difference, square_0_2, b);
  EXPECT_EQ(d, (Result{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{1, 0.5}, {1, 1.5}, {2, 1}}}));
  EXPECT_EQ(vof::signed_area(d[1]), -0.5) << "the hole is clockwise";
  EXPECT_EQ(area(difference, square_0_2, b), 3.5);
}

// A vertex of A on an edge of B where A passes from outside to inside, and
// B's vertices on A's edges (the diamond circumscribes the square).
TEST(PolygonBoolean, VerticesOnEdgesOfCircumscribedDiamond) {
  const Polygon diamond{{1, -1}, {3, 1}, {1, 3}, {-1, 1}};
  EXPECT_EQ(polygons(intersection, square_0_2, diamond), Result{square_0_2});
  EXPECT_EQ(polygons(union_, square_0_2, diamond), Result{canonical(diamond)});
  EXPECT_EQ(polygons(difference, square_0_2, diamond), Result{});
  // four corner triangles, touching each other at the square's corners
  EXPECT_EQ(polygons(difference, diamond, square_0_2), (Result{{{-1, 1}, {0, 0}, {0, 2}},
                                                               {{0, 0}, {1, -1}, {2, 0}},
                                                               {{0, 2}, {2, 2}, {1, 3}},
                                                               {{2, 0}, {3, 1}, {2, 2}}}));
  const Polygon tilted{{1, 0}, {3, 1}, {1, 2}, {-1, 1}};  // vertices (1,0), (1,2) on the square's edges
  EXPECT_EQ(area(intersection, square_0_2, tilted), 3.0);
  EXPECT_EQ(area(union_, square_0_2, tilted), 5.0);
  EXPECT_EQ(area(difference, square_0_2, tilted), 1.0);
}

// Shared and partially overlapping edges (Kim & Kim's "on" edges).
TEST(PolygonBoolean, SharedEdges) {
  const Polygon unit{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Polygon right = shifted(unit, 1, 0);
  EXPECT_EQ(polygons(intersection, unit, right), Result{});
  EXPECT_EQ(polygons(union_, unit, right), (Result{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}));
  EXPECT_EQ(polygons(difference, unit, right), Result{unit});

  const Polygon half_up = shifted(unit, 1, 0.5);  // shares half of an edge
  EXPECT_EQ(polygons(intersection, unit, half_up), Result{});
  EXPECT_EQ(polygons(union_, unit, half_up),
            (Result{{{0, 0}, {1, 0}, {1, 0.5}, {2, 0.5}, {2, 1.5}, {1, 1.5}, {1, 1}, {0, 1}}}));
  EXPECT_EQ(polygons(difference, unit, half_up), Result{unit});

  const Polygon bottom_half{{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}};  // three edges on A's boundary
  EXPECT_EQ(polygons(intersection, unit, bottom_half), Result{bottom_half});
  EXPECT_EQ(polygons(union_, unit, bottom_half), Result{unit});
  EXPECT_EQ(polygons(difference, unit, bottom_half), (Result{{{0, 0.5}, {1, 0.5}, {1, 1}, {0, 1}}}));
}

TEST(PolygonBoolean, IdenticalPolygons) {
  for (const Polygon& b : {u_shape, reversed(u_shape), canonical(shifted(shifted(u_shape, 1, 0), -1, 0))}) {
    EXPECT_EQ(polygons(intersection, u_shape, b), Result{u_shape});
    EXPECT_EQ(polygons(union_, u_shape, b), Result{u_shape});
    EXPECT_EQ(polygons(difference, u_shape, b), Result{});
  }
  Polygon started_elsewhere = u_shape;
  std::rotate(started_elsewhere.begin(), started_elsewhere.begin() + 3, started_elsewhere.end());
  EXPECT_EQ(polygons(intersection, u_shape, started_elsewhere), Result{u_shape});
}

TEST(PolygonBoolean, TouchingAtOneVertex) {
  const Polygon corner = shifted(square_0_2, 2, 2);
  EXPECT_EQ(polygons(intersection, square_0_2, corner), Result{});
  EXPECT_EQ(polygons(union_, square_0_2, corner), (Result{square_0_2, corner}));
  EXPECT_EQ(polygons(difference, square_0_2, corner), Result{square_0_2});
}

TEST(PolygonBoolean, DisjointPolygons) {
  const Polygon far = shifted(square_0_2, 5, 0);
  EXPECT_EQ(polygons(intersection, square_0_2, far), Result{});
  EXPECT_EQ(polygons(union_, square_0_2, far), (Result{square_0_2, far}));
  EXPECT_EQ(polygons(difference, square_0_2, far), Result{square_0_2});
}

TEST(PolygonBoolean, NestedPolygonsGiveAHole) {
  const Polygon outer{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const Polygon inner{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_EQ(polygons(intersection, outer, inner), Result{inner});
  EXPECT_EQ(polygons(union_, outer, inner), Result{outer});
  EXPECT_EQ(polygons(difference, outer, inner), (Result{outer, canonical(reversed(inner))}));
  EXPECT_EQ(area(difference, outer, inner), 12.0);
  EXPECT_EQ(polygons(difference, inner, outer), Result{});
}

TEST(PolygonBoolean, SelfIntersectingBowTieUsesEvenOddRule) {
  const Result lobes{{{0, 0}, {1, 1}, {0, 2}}, {{1, 1}, {2, 0}, {2, 2}}};
  EXPECT_EQ(polygons(intersection, bow_tie, square_0_2), lobes);
  EXPECT_EQ(polygons(union_, bow_tie, square_0_2), Result{square_0_2});
  EXPECT_EQ(polygons(difference, bow_tie, square_0_2), Result{});
  EXPECT_EQ(polygons(difference, square_0_2, bow_tie), (Result{{{0, 0}, {2, 0}, {1, 1}}, {{0, 2}, {1, 1}, {2, 2}}}));
  const Polygon left_half{{0, 0}, {1, 0}, {1, 2}, {0, 2}};
  EXPECT_EQ(polygons(intersection, bow_tie, left_half), (Result{{{0, 0}, {1, 1}, {0, 2}}}));
  EXPECT_EQ(polygons(union_, bow_tie, bow_tie), lobes);
}

// A polygon that runs around the same square twice bounds nothing under the
// even-odd rule; one that turns back along its own edge has a zero-area spike.
TEST(PolygonBoolean, EvenOddCancelsEdgesTraversedTwice) {
  Polygon twice = square_0_2;
  twice.insert(twice.end(), square_0_2.begin(), square_0_2.end());
  EXPECT_EQ(polygons(union_, twice, twice), Result{});
  EXPECT_EQ(polygons(union_, twice, square_1_3), Result{square_1_3});
  const Polygon with_spike{{0, 0}, {2, 0}, {3, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(polygons(intersection, with_spike, square_0_2), Result{square_0_2});
  EXPECT_EQ(polygons(union_, with_spike, square_0_2), Result{square_0_2}) << "the spike bounds nothing";
  EXPECT_EQ(polygons(difference, with_spike, shifted(square_0_2, 10, 0)), Result{square_0_2});
  const Polygon needle{{0, 0}, {3, 0}, {1, 0}};  // folds back at both ends
  EXPECT_EQ(polygons(union_, needle, square_1_3), Result{square_1_3});
  const Polygon segment{{0, 0}, {1, 1}, {2, 2}};  // zero area
  EXPECT_EQ(polygons(union_, segment, segment), Result{});
  EXPECT_EQ(polygons(difference, square_0_2, segment), Result{square_0_2});
}

// Three edges through one crossing point that has no exact double
// coordinates: A's self-intersection (5/6, 5/6) lies on an edge of B. The
// expected areas are CGAL's exact results (623/120, 2897/120, 77/120).
TEST(PolygonBoolean, ThreeEdgesThroughARoundedCrossing) {
  const Polygon a{{0, 0}, {3, 3}, {5, 0}, {0, 1}};
  const Polygon b{{0, 2}, {5, -5}, {6, 3}};
  EXPECT_EQ(vof::boolean::orient2d_of_crossing(b[0], b[1], a[0], a[1], a[2], a[3]), 0);
  // with its end raised, the line passes just above the crossing
  EXPECT_EQ(vof::boolean::orient2d_of_crossing({0, 2}, {5, -4.999999}, a[0], a[1], a[2], a[3]), -1);
  EXPECT_EQ(vof::boolean::orient2d_of_crossing({0, 2}, {5, -5.000001}, a[0], a[1], a[2], a[3]), 1);
  EXPECT_NEAR(area(intersection, a, b), 623.0 / 120.0, 1e-14);
  EXPECT_NEAR(area(union_, a, b), 2897.0 / 120.0, 1e-14);
  EXPECT_NEAR(area(difference, a, b), 77.0 / 120.0, 1e-14);
  EXPECT_EQ(polygons(difference, a, b).size(), 2u);
  EXPECT_EQ(polygons(intersection, a, b).size(), 1u);
}

// The convex fast path applies only to strictly convex polygons that turn
// around once; everything else takes the general path.
TEST(PolygonBoolean, StrictlyConvexOrientation) {
  using vof::boolean::strictly_convex_orientation;
  EXPECT_EQ(strictly_convex_orientation(square_0_2), 1);
  EXPECT_EQ(strictly_convex_orientation(reversed(square_0_2)), -1);
  EXPECT_EQ(strictly_convex_orientation(Polygon{{0, 0}, {1, 0}, {0, 1}}), 1);
  EXPECT_EQ(strictly_convex_orientation(u_shape), 0);
  EXPECT_EQ(strictly_convex_orientation(bow_tie), 0);
  const Polygon pentagram{{0, 0}, {2, 0}, {0.5, 1}, {1, -0.5}, {1.5, 1}};  // turns left, twice around
  EXPECT_EQ(strictly_convex_orientation(pentagram), 0);
  EXPECT_EQ(strictly_convex_orientation(Polygon{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}), 0) << "collinear vertex";
  EXPECT_EQ(strictly_convex_orientation(Polygon{{0, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}}), 0) << "repeated vertex";
  EXPECT_EQ(strictly_convex_orientation(Polygon{{0, 0}, {1, 1}, {2, 2}}), 0) << "zero area";
}

TEST(PolygonBoolean, PentagramIntersectionKeepsOnlyItsPoints) {
  // Even-odd: the inner pentagon (winding number 2) is outside, so the
  // intersection with a large square is the pentagram's area minus it.
  const Polygon pentagram{{0, 0}, {2, 0}, {0.5, 1}, {1, -0.5}, {1.5, 1}};
  const Polygon big{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  const double inside = area(intersection, pentagram, big);
  EXPECT_EQ(inside, area(intersection, big, pentagram));
  EXPECT_EQ(polygons(intersection, pentagram, big).size(), 5u);
  EXPECT_EQ(area(union_, pentagram, big), 100.0);
  EXPECT_NEAR(area(difference, big, pentagram), 100.0 - inside, 1e-13);
}

// Grid points scaled by 0.1, which doubles do not represent: edges that are
// collinear in decimal are nearly parallel in binary and cross at points the
// plain formula cannot place (its rounded denominator may even vanish), and
// vertices lie within rounding of edges. Expected areas: CGAL, exact.
TEST(PolygonBoolean, NearlyParallelEdgesOfANearlyDegenerateGrid) {
  const auto grid = [](std::initializer_list<Vec2> points) {  // 0.1 times integer points, as the oracle test
    Polygon p;
    for (const Vec2& v : points) p.push_back({0.1 * v.x, 0.1 * v.y});
    return p;
  };
  const Polygon a = grid({{6, 1}, {5, 6}, {4, 3}, {1, 6}, {3, 1}, {4, 6}, {6, 1}, {2, 5}, {2, 3}, {3, 0}});
  const Polygon b = grid({{6, 1}, {2, 5}, {2, 3}, {1, 0}, {1, 4}, {3, 4}});
  EXPECT_EQ(a[0].x, 0.60000000000000009);
  EXPECT_NEAR(area(intersection, a, b), 0.00050000000000000261, 1e-15);
  EXPECT_NEAR(area(union_, a, b), 0.1308636363636364, 1e-15);
  EXPECT_NEAR(area(difference, a, b), 0.10086363636363638, 1e-15);
}

// The convex fast path on the same kind of input: B is A shifted along A's
// first edge, so two edges are nearly collinear (CGAL: 0.0024999999999999996).
TEST(PolygonBoolean, ConvexFastPathWithNearlyCollinearEdges) {
  const Polygon a{{0, 0.1 * 2}, {0.1 * 2, 0}, {0.1 * 2, 0.1 * 1}};
  const Polygon b{{0.1 * 1, 0.1 * 1}, {0.1 * 3, 0.1 * -1}, {0.1 * 3, 0}};
  ASSERT_NE(vof::boolean::strictly_convex_orientation(a), 0);
  ASSERT_NE(vof::boolean::strictly_convex_orientation(b), 0);
  EXPECT_NEAR(area(intersection, a, b), 0.0024999999999999996, 1e-16);
}

// ------------------------------------------------------------------ C API

TEST(PolygonBooleanCApi, QueryAllocateAndFill) {
  const double a[8] = {0, 0, 2, 0, 2, 2, 0, 2};
  const double b[8] = {1, 1, 3, 1, 3, 3, 1, 3};
  int64_t n_polygons = -1, n_vertices = -1;
  ASSERT_EQ(vof_polygon_boolean(VOF_BOOLEAN_UNION, 4, a, 4, b, 0, 0, nullptr, nullptr, &n_polygons, &n_vertices),
            VOF_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n_polygons, 1);
  EXPECT_EQ(n_vertices, 8);
  EXPECT_STRNE(vof_last_error_message(), "");

  std::vector<int64_t> offsets(2, -7);
  std::vector<double> xy(16, -7.0);
  n_polygons = n_vertices = -1;
  ASSERT_EQ(vof_polygon_boolean(VOF_BOOLEAN_UNION, 4, a, 4, b, 1, 7, offsets.data(), xy.data(), &n_polygons,
                                &n_vertices),
            VOF_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n_vertices, 8) << "required sizes are always reported";
  EXPECT_EQ(offsets, (std::vector<int64_t>{-7, -7})) << "nothing written when too small";
  EXPECT_EQ(xy, std::vector<double>(16, -7.0));

  ASSERT_EQ(vof_polygon_boolean(VOF_BOOLEAN_UNION, 4, a, 4, b, 1, 8, offsets.data(), xy.data(), &n_polygons,
                                &n_vertices),
            VOF_SUCCESS);
  EXPECT_STREQ(vof_last_error_message(), "");
  EXPECT_EQ(offsets, (std::vector<int64_t>{0, 8}));
  std::vector<Vec2> ring;
  for (int i = 0; i < 8; ++i) ring.push_back({xy[2 * i], xy[2 * i + 1]});
  EXPECT_EQ(canonical(ring), (Polygon{{0, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 3}, {1, 3}, {1, 2}, {0, 2}}));

  double area = 0;
  ASSERT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_UNION, 4, a, 4, b, &area), VOF_SUCCESS);
  EXPECT_EQ(area, 7.0);
  ASSERT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, a, 4, b, &area), VOF_SUCCESS);
  EXPECT_EQ(area, 1.0);
  ASSERT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_DIFFERENCE, 4, a, 4, b, &area), VOF_SUCCESS);
  EXPECT_EQ(area, 3.0);
}

TEST(PolygonBooleanCApi, HoleAndSeveralPolygonsLayout) {
  const double outer[8] = {0, 0, 4, 0, 4, 4, 0, 4};
  const double inner[8] = {1, 1, 3, 1, 3, 3, 1, 3};
  int64_t n_polygons = -1, n_vertices = -1;
  std::vector<int64_t> offsets(3, -7);
  std::vector<double> xy(16, -7.0);
  ASSERT_EQ(vof_polygon_boolean(VOF_BOOLEAN_DIFFERENCE, 4, outer, 4, inner, 2, 8, offsets.data(), xy.data(),
                                &n_polygons, &n_vertices),
            VOF_SUCCESS);
  EXPECT_EQ(n_polygons, 2);
  EXPECT_EQ(offsets, (std::vector<int64_t>{0, 4, 8}));
  double signed_sum = 0;
  for (int k = 0; k < 2; ++k) {
    double polygon_area = 0;
    ASSERT_EQ(vof_polygon_area(4, xy.data() + 8 * k, VOF_AREA_CROSS_PRODUCT, &polygon_area), VOF_SUCCESS);
    EXPECT_EQ(std::abs(polygon_area), k == 0 ? 16.0 : 4.0);
    signed_sum += polygon_area;
  }
  EXPECT_EQ(signed_sum, 12.0) << "outer counter-clockwise, hole clockwise";
}

TEST(PolygonBooleanCApi, EmptyResultNeedsNoBuffers) {
  const double a[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  const double b[8] = {5, 5, 6, 5, 6, 6, 5, 6};
  int64_t n_polygons = -1, n_vertices = -1;
  ASSERT_EQ(vof_polygon_boolean(VOF_BOOLEAN_INTERSECTION, 4, a, 4, b, 0, 0, nullptr, nullptr, &n_polygons,
                                &n_vertices),
            VOF_SUCCESS);
  EXPECT_EQ(n_polygons, 0);
  EXPECT_EQ(n_vertices, 0);
  double area = -1;
  ASSERT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, a, 4, b, &area), VOF_SUCCESS);
  EXPECT_EQ(area, 0.0);
}

TEST(PolygonBooleanCApi, RejectsInvalidArguments) {
  const double a[8] = {0, 0, 2, 0, 2, 2, 0, 2};
  const double nan_xy[8] = {0, 0, 2, std::numeric_limits<double>::quiet_NaN(), 2, 2, 0, 2};
  const double inf_xy[8] = {0, 0, 2, 0, std::numeric_limits<double>::infinity(), 2, 0, 2};
  int64_t offsets[2], n_polygons = -1, n_vertices = -1;
  double xy[16], area = -1;
  const auto boolean = [&](vof_boolean_op op, int64_t n_a, const double* a_xy, int64_t n_b, const double* b_xy,
                           int64_t polygon_capacity, int64_t vertex_capacity) {
    return vof_polygon_boolean(op, n_a, a_xy, n_b, b_xy, polygon_capacity, vertex_capacity, offsets, xy, &n_polygons,
                               &n_vertices);
  };
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 4, nullptr, 4, a, 1, 8), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 4, a, 4, nullptr, 1, 8), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 2, a, 4, a, 1, 8), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 4, a, -1, a, 1, 8), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 4, nan_xy, 4, a, 1, 8), VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 4, a, 4, inf_xy, 1, 8), VOF_ERROR_NOT_FINITE);
  // 3 is the one value that C++ code can form without undefined behaviour
  // that names no operation (the enumeration's range is 0..3)
  EXPECT_EQ(boolean(static_cast<vof_boolean_op>(3), 4, a, 4, a, 1, 8), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_STRNE(vof_last_error_message(), "");
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 4, a, 4, a, -1, 8), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(boolean(VOF_BOOLEAN_UNION, 4, a, 4, a, 1, -8), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_polygon_boolean(VOF_BOOLEAN_UNION, 4, a, 4, a, 1, 8, offsets, xy, nullptr, &n_vertices),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_polygon_boolean(VOF_BOOLEAN_UNION, 4, a, 4, a, 1, 8, offsets, xy, &n_polygons, nullptr),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_polygon_boolean(VOF_BOOLEAN_UNION, 4, a, 4, a, 1, 8, nullptr, xy, &n_polygons, &n_vertices),
            VOF_ERROR_NULL_POINTER)
      << "a non-empty result needs the offsets buffer";

  EXPECT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_UNION, 4, a, 4, a, nullptr), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_UNION, 4, nan_xy, 4, a, &area), VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(vof_polygon_boolean_area(static_cast<vof_boolean_op>(3), 4, a, 4, a, &area), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_UNION, 4, a, 0, a, &area), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(area, -1.0) << "outputs untouched on failure";
}
