// Every classification branch of the segment-segment intersection (Sect. 5.2).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/segment_intersection.hpp"
#include "vof/vof.h"

using vof::SegmentRelation;
using vof::Vec2;

namespace {
vof::SegmentIntersection meet(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) { return vof::intersect_segments(p0, p1, q0, q1); }
}  // namespace

TEST(SegmentIntersection, ProperCrossing) {
  const auto r = meet({0, 0}, {4, 4}, {0, 4}, {4, 0});
  EXPECT_EQ(r.relation, SegmentRelation::crossing);
  ASSERT_EQ(r.n_points, 1);
  EXPECT_EQ(r.point[0], (Vec2{2, 2}));
  EXPECT_EQ(r.alpha[0], 0.5);
  EXPECT_EQ(r.beta[0], 0.5);
}

TEST(SegmentIntersection, TouchingAtEndpointOfOneOrBoth) {
  auto r = meet({0, 0}, {4, 0}, {2, 0}, {2, 3});  // T-junction
  EXPECT_EQ(r.relation, SegmentRelation::touching);
  EXPECT_EQ(r.point[0], (Vec2{2, 0}));
  EXPECT_EQ(r.alpha[0], 0.5);
  EXPECT_EQ(r.beta[0], 0.0);
  r = meet({0, 0}, {1, 1}, {1, 1}, {2, 0});  // shared endpoint
  EXPECT_EQ(r.relation, SegmentRelation::touching);
  EXPECT_EQ(r.point[0], (Vec2{1, 1}));
  EXPECT_EQ(r.alpha[0], 1.0);
  EXPECT_EQ(r.beta[0], 0.0);
  r = meet({0, 0}, {2, 2}, {2, 2}, {3, 3});  // collinear, sharing one endpoint
  EXPECT_EQ(r.relation, SegmentRelation::touching);
  EXPECT_EQ(r.point[0], (Vec2{2, 2}));
}

TEST(SegmentIntersection, CollinearOverlapReturnsTheOverlapOrderedAlongP) {
  auto r = meet({0, 0}, {4, 2}, {6, 3}, {2, 1});
  EXPECT_EQ(r.relation, SegmentRelation::overlapping);
  ASSERT_EQ(r.n_points, 2);
  EXPECT_EQ(r.point[0], (Vec2{2, 1}));
  EXPECT_EQ(r.point[1], (Vec2{4, 2}));
  EXPECT_EQ(r.alpha[0], 0.5);
  EXPECT_EQ(r.alpha[1], 1.0);
  EXPECT_EQ(r.beta[0], 1.0);
  EXPECT_EQ(r.beta[1], 0.5);
  r = meet({0, 5}, {0, 1}, {0, 2}, {0, 3});  // vertical, q inside p
  EXPECT_EQ(r.relation, SegmentRelation::overlapping);
  EXPECT_EQ(r.point[0], (Vec2{0, 3}));
  EXPECT_EQ(r.point[1], (Vec2{0, 2}));
  r = meet({0, 0}, {1, 1}, {0, 0}, {1, 1});  // identical
  EXPECT_EQ(r.relation, SegmentRelation::overlapping);
}

TEST(SegmentIntersection, ParallelAndCollinearDisjoint) {
  EXPECT_EQ(meet({0, 0}, {2, 1}, {0, 1}, {2, 2}).relation, SegmentRelation::parallel_disjoint);
  EXPECT_EQ(meet({0, 0}, {1, 1}, {2, 2}, {3, 3}).relation, SegmentRelation::collinear_disjoint);
  const auto r = meet({0, 0}, {1, 0}, {2, 1}, {2, -1});  // lines cross outside p
  EXPECT_EQ(r.relation, SegmentRelation::disjoint);
  EXPECT_EQ(r.n_points, 0);
}

TEST(SegmentIntersection, ZeroLengthSegments) {
  auto r = meet({1, 1}, {1, 1}, {0, 0}, {2, 2});
  EXPECT_EQ(r.relation, SegmentRelation::touching);
  EXPECT_EQ(r.point[0], (Vec2{1, 1}));
  EXPECT_EQ(r.beta[0], 0.5);
  EXPECT_EQ(meet({1, 1.5}, {1, 1.5}, {0, 0}, {2, 2}).relation, SegmentRelation::disjoint);
  EXPECT_EQ(meet({0, 0}, {2, 0}, {2, 0}, {2, 0}).relation, SegmentRelation::touching);
  EXPECT_EQ(meet({3, 3}, {3, 3}, {3, 3}, {3, 3}).relation, SegmentRelation::touching);
  EXPECT_EQ(meet({3, 3}, {3, 3}, {3, 4}, {3, 4}).relation, SegmentRelation::disjoint);
}

// Classification by exact predicates: an endpoint one ulp off the other
// segment is not touching, one exactly on it is.
TEST(SegmentIntersection, NearDegenerateIsDecidedExactly) {
  const double ulp = std::ldexp(1.0, -52);
  EXPECT_EQ(meet({0, 0}, {3, 3}, {1, 1}, {1, 5}).relation, SegmentRelation::touching);
  EXPECT_EQ(meet({0, 0}, {3, 3}, {1, 1 + ulp}, {1, 5}).relation, SegmentRelation::disjoint);
  EXPECT_EQ(meet({0, 0}, {3, 3}, {1, 1 - ulp}, {1, 5}).relation, SegmentRelation::crossing);
  // x == y exactly for all four points: collinear in exact arithmetic.
  const auto r = meet({0.1, 0.1}, {0.7, 0.7}, {0.3, 0.3}, {0.9, 0.9});
  EXPECT_EQ(r.relation, SegmentRelation::overlapping);
  EXPECT_EQ(r.point[0], (Vec2{0.3, 0.3}));
  EXPECT_EQ(r.point[1], (Vec2{0.7, 0.7}));
}

TEST(SegmentIntersection, CApi) {
  const double p0[2] = {0, 0}, p1[2] = {4, 4}, q0[2] = {0, 4}, q1[2] = {4, 0};
  vof_segment_relation rel = VOF_SEGMENTS_DISJOINT;
  double pts[4] = {0, 0, 0, 0};
  int32_t n = -1;
  ASSERT_EQ(vof_segment_intersect(p0, p1, q0, q1, &rel, pts, &n), VOF_SUCCESS);
  EXPECT_EQ(rel, VOF_SEGMENTS_CROSSING);
  EXPECT_EQ(n, 1);
  EXPECT_EQ(pts[0], 2.0);
  EXPECT_EQ(pts[1], 2.0);
  EXPECT_EQ(vof_segment_intersect(p0, p1, q0, nullptr, &rel, pts, &n), VOF_ERROR_NULL_POINTER);
  const double inf[2] = {INFINITY, 0};
  EXPECT_EQ(vof_segment_intersect(p0, p1, q0, inf, &rel, pts, &n), VOF_ERROR_NOT_FINITE);
}
