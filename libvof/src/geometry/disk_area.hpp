// Exact area of a polygon intersected with a disk or an ellipse: the exact
// volume fractions of circular and elliptical material regions used for
// initial conditions and as exact references (Sect. 5.3, eq. 68).
#pragma once

#include <span>

#include "geometry/vec2.hpp"

namespace vof {

/// Signed area of polygon ∩ disk(center, radius), signed like the polygon.
/// Exact up to rounding: straight pieces by eq. (61), arcs by circular sectors.
double polygon_disk_area(std::span<const Vec2> polygon, Vec2 center, double radius);

struct Ellipse {
  Vec2 center;
  double semi_axis_a = 1.0;  ///< along the direction at angle `rotation`
  double semi_axis_b = 1.0;  ///< perpendicular to it
  double rotation = 0.0;     ///< radians, counter-clockwise from the x axis
};

/// Signed area of polygon ∩ ellipse: the affine map taking the ellipse to the
/// unit disk maps the polygon to a polygon and scales areas by 1 / (a b).
double polygon_ellipse_area(std::span<const Vec2> polygon, const Ellipse& ellipse);

}  // namespace vof
