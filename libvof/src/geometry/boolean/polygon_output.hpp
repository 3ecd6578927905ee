// Completing an output polygon of a Boolean operation: vertices at which the
// boundary runs straight on, or which lie within the rounding error of
// constructed points from the previous vertex, are dropped, and a polygon
// left with fewer than three vertices, or thinner than that rounding error
// (a sliver between nearly collinear edges), is discarded.
#pragma once

#include "geometry/polygon_boolean.hpp"

namespace vof::boolean {

/// Are p and q closer than the rounding error of constructed points? Two
/// distinct crossings that close would form folds of that size in the output.
bool within_rounding(Vec2 p, Vec2 q);

/// Closes the polygon formed by the vertices appended to result.vertices since
/// the last offset. The polygon must not turn back on itself except where it
/// degenerates completely (then it is discarded).
void close_polygon(PolygonSet& result);

}  // namespace vof::boolean
