#include "geometry/segment_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/predicates.hpp"

namespace vof {
namespace {

// Parameter t of a point x on the segment a -> b (x assumed on it); endpoints
// give exactly 0 and 1.
double parameter_on(Vec2 x, Vec2 a, Vec2 b) {
  if (x == a) return 0.0;
  if (x == b) return 1.0;
  const Vec2 ab = b - a;
  const double length2 = dot(ab, ab);
  return length2 > 0.0 ? dot(x - a, ab) / length2 : 0.0;
}

SegmentIntersection single_point(SegmentRelation relation, Vec2 x, Vec2 p0, Vec2 p1, Vec2 q0,
                                 Vec2 q1) {
  SegmentIntersection r;
  r.relation = relation;
  r.n_points = 1;
  r.point[0] = x;
  r.alpha[0] = parameter_on(x, p0, p1);
  r.beta[0] = parameter_on(x, q0, q1);
  return r;
}

// Point against segment: touching if the point lies on the closed segment.
SegmentIntersection point_against_segment(Vec2 point, Vec2 a, Vec2 b, bool point_is_p) {
  SegmentIntersection r;
  if (!on_segment(point, a, b)) return r;  // disjoint
  r.relation = SegmentRelation::touching;
  r.n_points = 1;
  r.point[0] = point;
  const double t = parameter_on(point, a, b);
  r.alpha[0] = point_is_p ? 0.0 : t;
  r.beta[0] = point_is_p ? t : 0.0;
  return r;
}

// Both segments on one line (p non-degenerate): order the four points by
// the coordinate along p's dominant axis, which orders collinear points
// exactly, and intersect the intervals.
SegmentIntersection collinear(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const Vec2 dp = p1 - p0;
  const bool along_x = std::abs(dp.x) >= std::abs(dp.y);
  const double direction = (along_x ? dp.x : dp.y) > 0.0 ? 1.0 : -1.0;
  auto key = [&](Vec2 v) { return direction * (along_x ? v.x : v.y); };

  Vec2 q_first = q0, q_last = q1;
  if (key(q_last) < key(q_first)) std::swap(q_first, q_last);
  const Vec2 lo = key(q_first) > key(p0) ? q_first : p0;
  const Vec2 hi = key(q_last) < key(p1) ? q_last : p1;

  SegmentIntersection r;
  if (key(lo) > key(hi)) {
    r.relation = SegmentRelation::collinear_disjoint;
    return r;
  }
  if (key(lo) == key(hi)) return single_point(SegmentRelation::touching, lo, p0, p1, q0, q1);
  r.relation = SegmentRelation::overlapping;
  r.n_points = 2;
  r.point[0] = lo;
  r.point[1] = hi;
  for (int k = 0; k < 2; ++k) {
    r.alpha[k] = parameter_on(r.point[k], p0, p1);
    r.beta[k] = parameter_on(r.point[k], q0, q1);
  }
  return r;
}

}  // namespace

SegmentIntersection intersect_segments(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const bool p_is_point = p0 == p1, q_is_point = q0 == q1;
  if (p_is_point && q_is_point) {
    SegmentIntersection r;
    if (p0 == q0) r = single_point(SegmentRelation::touching, p0, p0, p1, q0, q1);
    return r;
  }
  if (p_is_point) return point_against_segment(p0, q0, q1, true);
  if (q_is_point) return point_against_segment(q0, p0, p1, false);

  const int o_q0 = orient2d(p0, p1, q0), o_q1 = orient2d(p0, p1, q1);
  if (o_q0 == 0 && o_q1 == 0) return collinear(p0, p1, q0, q1);
  const int o_p0 = orient2d(q0, q1, p0), o_p1 = orient2d(q0, q1, p1);

  if (o_q0 * o_q1 > 0 || o_p0 * o_p1 > 0) {
    SegmentIntersection r;
    r.relation = cross_sign(p0, p1, q0, q1) == 0 ? SegmentRelation::parallel_disjoint
                                                   : SegmentRelation::disjoint;
    return r;
  }
  // The lines meet in one point, inside both closed segments. If an endpoint
  // is on the other line, that endpoint is the common point (exactly).
  if (o_q0 == 0) return single_point(SegmentRelation::touching, q0, p0, p1, q0, q1);
  if (o_q1 == 0) return single_point(SegmentRelation::touching, q1, p0, p1, q0, q1);
  if (o_p0 == 0) return single_point(SegmentRelation::touching, p0, p0, p1, q0, q1);
  if (o_p1 == 0) return single_point(SegmentRelation::touching, p1, p0, p1, q0, q1);

  SegmentIntersection r;
  r.relation = SegmentRelation::crossing;
  r.n_points = 1;
  const Vec2 dp = p1 - p0, dq = q1 - q0, w = q0 - p0;
  const double denominator = cross(dp, dq);
  // Proper crossing: both parameters lie strictly inside (0, 1); rounding can
  // only push them to the closed interval, so clamp there.
  r.alpha[0] = std::clamp(cross(w, dq) / denominator, 0.0, 1.0);
  r.beta[0] = std::clamp(cross(w, dp) / denominator, 0.0, 1.0);
  r.point[0] = lerp(p0, p1, r.alpha[0]);
  return r;
}

}  // namespace vof
