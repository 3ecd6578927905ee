// Exact area of a polygon intersected with a disk or an ellipse: the exact
// volume fractions of circular and elliptical material regions used for
// initial conditions and as exact references (Sect. 5.3, eq. 68).
#pragma once

#include <span>

#include "geometry/vec2.hpp"

namespace vof {

/// Signed area of polygon ∩ disk(center, radius), signed like the polygon.
/// Exact up to rounding: straight pieces by eq. (61), arcs by circular sectors.
/// A polygon whose vertices all lie in the disk gives exactly its own area
/// (signed_area, eq. (61)), one whose edges all stay out of the disk gives
/// exactly 0 (or w pi r^2 if it winds w times about the disk); the test is
/// conservative (a margin of a few hundred ulps of the lengths involved
/// sends the undecided ones through the segment formula).
double polygon_disk_area(std::span<const Vec2> polygon, Vec2 center, double radius);

struct Ellipse {
  Vec2 center;
  double semi_axis_a = 1.0;  ///< along the direction at angle `rotation`
  double semi_axis_b = 1.0;  ///< perpendicular to it
  double rotation = 0.0;     ///< radians, counter-clockwise from the x axis
};

/// Signed area of polygon ∩ ellipse: the affine map taking the ellipse to the
/// unit disk maps the polygon to a polygon and scales areas by 1 / (a b).
/// Exactly the polygon's own area or 0 where the mapped polygon lies in or
/// out of the unit disk, as for polygon_disk_area. Throws vof::Error
/// (VOF_ERROR_INVALID_ARGUMENT) if a vertex maps beyond max_coordinate
/// (semi-axes too small for the polygon's coordinates).
double polygon_ellipse_area(std::span<const Vec2> polygon, const Ellipse& ellipse);

}  // namespace vof
