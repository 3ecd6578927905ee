#include "geometry/disk_area.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace vof {
namespace {

// Signed area of the circular sector between the directions of u and v.
double sector_area(Vec2 u, Vec2 v, double radius) {
  return 0.5 * radius * radius * std::atan2(cross(u, v), dot(u, v));
}

// Signed area of triangle (0, a, b) ∩ disk(0, r), with a, b relative to the
// centre: the chord of ab inside the disk is a straight piece, the parts of
// ab outside it are replaced by arcs (sectors).
double triangle_disk_area(Vec2 a, Vec2 b, double radius) {
  const Vec2 ab = b - a;
  const double qa = dot(ab, ab);
  if (qa == 0.0) return 0.0;
  const double qb = dot(a, ab);                      // half the linear coefficient
  const double qc = dot(a, a) - radius * radius;
  const double discriminant = qb * qb - qa * qc;     // quarter of the usual one
  if (discriminant <= 0.0) return sector_area(a, b, radius);  // the line misses the open disk
  // Roots of qa t^2 + 2 qb t + qc = 0 without cancellation.
  const double q = -(qb + std::copysign(std::sqrt(discriminant), qb));
  double t_enter = q / qa, t_leave = qc / q;  // q != 0 since the discriminant is positive
  if (t_enter > t_leave) std::swap(t_enter, t_leave);
  const double t0 = std::max(t_enter, 0.0), t1 = std::min(t_leave, 1.0);
  if (t0 >= t1) return sector_area(a, b, radius);  // the chord lies beyond the segment
  const Vec2 p0 = lerp(a, b, t0), p1 = lerp(a, b, t1);
  return sector_area(a, p0, radius) + 0.5 * cross(p0, p1) + sector_area(p1, b, radius);
}

}  // namespace

double polygon_disk_area(std::span<const Vec2> polygon, Vec2 center, double radius) {
  const std::size_t m = polygon.size();
  if (m < 3 || !(radius > 0.0)) return 0.0;
  double area = 0.0;
  for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
    area += triangle_disk_area(polygon[j] - center, polygon[i] - center, radius);
  }
  return area;
}

double polygon_ellipse_area(std::span<const Vec2> polygon, const Ellipse& ellipse) {
  const double c = std::cos(ellipse.rotation), s = std::sin(ellipse.rotation);
  std::vector<Vec2> mapped(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 r = polygon[i] - ellipse.center;
    mapped[i] = {(c * r.x + s * r.y) / ellipse.semi_axis_a, (-s * r.x + c * r.y) / ellipse.semi_axis_b};
  }
  return ellipse.semi_axis_a * ellipse.semi_axis_b * polygon_disk_area(mapped, {0.0, 0.0}, 1.0);
}

}  // namespace vof
