#include "geometry/polygon_area.hpp"

#include <cstddef>

namespace vof {

// Both forms of eq. (61) are translation invariant; they are evaluated in
// coordinates relative to the first vertex, which avoids the cancellation of
// large products for polygons far from the origin.

// Eq. (61), first form.
double signed_area(std::span<const Vec2> polygon) {
  const std::size_t m = polygon.size();
  if (m < 3) return 0.0;
  const Vec2 o = polygon[0];
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < m; ++i) twice_area += cross(polygon[i] - o, polygon[i + 1] - o);
  return 0.5 * twice_area;
}

// Eq. (61), second form: x_I (y_{I+1} - y_{I-1}), one multiplication per
// vertex; the y differences are already local, x is shifted by x_1.
double signed_area_reduced(std::span<const Vec2> polygon) {
  const std::size_t m = polygon.size();
  if (m < 3) return 0.0;
  const double x0 = polygon[0].x;
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < m; ++i) twice_area += (polygon[i].x - x0) * (polygon[i + 1].y - polygon[i - 1].y);
  twice_area += (polygon[m - 1].x - x0) * (polygon[0].y - polygon[m - 2].y);
  return 0.5 * twice_area;
}

// Green's theorem per edge (x_j, y_j) -> (x_i, y_i) with c = x_j y_i - x_i y_j:
//   A = 1/2 sum c,  Q_x = 1/6 sum (x_j + x_i) c,  Q_y = 1/6 sum (y_j + y_i) c.
// The sums run in coordinates relative to the first vertex o, which avoids
// cancellation far from the origin; then Q = Q_relative + A o.
PolygonMoments polygon_moments(std::span<const Vec2> polygon) {
  PolygonMoments moments;
  const std::size_t m = polygon.size();
  if (m < 3) return moments;
  const Vec2 o = polygon[0];
  double twice_area = 0.0, six_qx = 0.0, six_qy = 0.0;
  for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
    const Vec2 pj = polygon[j] - o, pi = polygon[i] - o;
    const double c = cross(pj, pi);
    twice_area += c;
    six_qx += (pj.x + pi.x) * c;
    six_qy += (pj.y + pi.y) * c;
  }
  moments.area = 0.5 * twice_area;
  moments.first_moment = {six_qx / 6.0 + moments.area * o.x, six_qy / 6.0 + moments.area * o.y};
  return moments;
}

}  // namespace vof
