// Clipping of a polygon by the half-plane { x : n . x - d <= 0 }, the material
// side of the interface line in Hesse normal form, eq. (62).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/polygon_boolean.hpp"
#include "geometry/vec2.hpp"

namespace vof {

/// Area of polygon ∩ half-plane, allocation-free (Sutherland-Hodgman on the
/// fly: the degenerate bridges along the line add no area, so the result is
/// exact for non-convex polygons too). Signed like the polygon.
double clip_halfplane_area(std::span<const Vec2> polygon, Vec2 normal, double d);

/// polygon ∩ half-plane as separate pieces (simple input polygon), each with
/// the orientation of the input.
PolygonSet clip_halfplane(std::span<const Vec2> polygon, Vec2 normal, double d);

}  // namespace vof
