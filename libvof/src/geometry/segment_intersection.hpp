// Segment-segment intersection with full classification (Sect. 5.2).
// The classification is exact (predicates.hpp); the points are constructed
// in double precision.
#pragma once

#include "geometry/vec2.hpp"
#include "vof/vof.h"

namespace vof {

enum class SegmentRelation {
  disjoint = VOF_SEGMENTS_DISJOINT,
  parallel_disjoint = VOF_SEGMENTS_PARALLEL_DISJOINT,
  collinear_disjoint = VOF_SEGMENTS_COLLINEAR_DISJOINT,
  crossing = VOF_SEGMENTS_CROSSING,
  touching = VOF_SEGMENTS_TOUCHING,
  overlapping = VOF_SEGMENTS_OVERLAPPING,
};

struct SegmentIntersection {
  SegmentRelation relation = SegmentRelation::disjoint;
  int n_points = 0;     ///< 0, 1 or 2
  Vec2 point[2];        ///< common point(s); overlap ends ordered along p
  double alpha[2]{};    ///< parameter of point[k] along p: p0 + alpha (p1 - p0)
  double beta[2]{};     ///< parameter of point[k] along q: q0 + beta (q1 - q0)
};

/// Intersection of the closed segments [p0, p1] and [q0, q1]. A zero-length
/// segment is treated as a point (its parameter is 0).
SegmentIntersection intersect_segments(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1);

}  // namespace vof
