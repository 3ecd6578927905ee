// Signed polygon area, eq. (61), and first moments.
#pragma once

#include <span>

#include "geometry/vec2.hpp"

namespace vof {

/// Eq. (61), first form: 1/2 sum (x_I y_{I+1} - x_{I+1} y_I).
double signed_area(std::span<const Vec2> polygon);

/// Eq. (61), second form: 1/2 sum x_I (y_{I+1} - y_{I-1}), M multiplications.
double signed_area_reduced(std::span<const Vec2> polygon);

struct PolygonMoments {
  double area = 0.0;   ///< signed area
  Vec2 first_moment;   ///< {int x dA, int y dA}, signed like the area
};

/// Area and first moments by the Green's theorem sums over the edges.
PolygonMoments polygon_moments(std::span<const Vec2> polygon);

}  // namespace vof
