// Exact geometric predicates (see the tolerance policy in vof.h).
//
// orient2d decides the sign of det[b - a, c - a] exactly: a floating-point
// filter answers the common case; when the filter cannot certify the sign the
// determinant is evaluated exactly as a floating-point expansion (Shewchuk,
// "Adaptive precision floating-point arithmetic and fast robust geometric
// predicates", 1997). Every classification in libvof is built on it.
#pragma once

#include "geometry/vec2.hpp"

namespace vof {

/// +1 if a, b, c turn counter-clockwise, -1 if clockwise, 0 if collinear.
int orient2d(Vec2 a, Vec2 b, Vec2 c);

/// Exact sign of dot(b - a, c - a): where c projects on the line a->b
/// relative to a (used to order collinear points without rounding).
int dot_sign(Vec2 a, Vec2 b, Vec2 c);

/// Exact sign of cross(a1 - a0, b1 - b0): 0 iff the directions are parallel.
int cross_sign(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

/// Exact test: is the point p on the closed segment [a, b]? (a == b allowed.)
bool on_segment(Vec2 p, Vec2 a, Vec2 b);

}  // namespace vof
