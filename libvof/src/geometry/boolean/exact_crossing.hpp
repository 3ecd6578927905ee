// Exact predicates beyond orient2d that the clipping of degenerate input
// needs. Crossing points are rounded when they are constructed, so two
// crossings computed from different pairs of edges (three or more edges
// through one point, which occurs where a polygon's own self-intersection
// lies on an edge of the other), or the order of nearly coincident crossings
// along an edge, cannot be decided from coordinates; orient2d_of_crossing
// decides them exactly, and crossing_parameter constructs the crossing of
// nearly parallel edges accurately.
#pragma once

#include "geometry/vec2.hpp"

namespace vof::boolean {

/// Exact sign of orient2d(c0, c1, X) where X is the intersection point of the
/// lines through a0, a1 and through b0, b1, which must not be parallel.
int orient2d_of_crossing(Vec2 c0, Vec2 c1, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

/// The parameter t of the crossing point a0 + t (a1 - a0) of the lines
/// through a0, a1 and through b0, b1 (not parallel), as the quotient of its
/// exact numerator and denominator: accurate to a few units in the last place
/// however nearly parallel the lines are (the plain double formula loses all
/// accuracy then).
double crossing_parameter(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

}  // namespace vof::boolean
