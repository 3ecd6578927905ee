// Fast path of polygon_boolean for the case a VOF solver needs most often:
// the intersection of two strictly convex polygons (a material polygon and a
// mesh element or transport volume), by clipping one polygon against the edge
// lines of the other in turn (Sutherland & Hodgman 1974). Every side decision
// is an exact orient2d; only the crossing points are rounded.
#pragma once

#include <span>

#include "geometry/polygon_boolean.hpp"
#include "geometry/vec2.hpp"

namespace vof::boolean {

/// +1 if p is strictly convex and counter-clockwise (every turn strictly to
/// the left, turning once around), -1 if the same holds clockwise, else 0.
int strictly_convex_orientation(std::span<const Vec2> p);

/// A n B for strictly convex polygons of the given orientations (+1 or -1):
/// one counter-clockwise convex polygon, or none if the interiors are
/// disjoint.
PolygonSet intersect_convex(std::span<const Vec2> a, int orientation_a, std::span<const Vec2> b,
                            int orientation_b);

}  // namespace vof::boolean
