#include "geometry/disk_area.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "common/limits.hpp"

#include "geometry/polygon_area.hpp"
#include "geometry/predicates.hpp"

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

// Allowance for the rounding of the classification below, relative to the
// lengths involved: the relative coordinates, the closest point and its
// distance lose a few ulps each (well below 16 epsilon together), so a
// classification made with this margin holds for the exact polygon.
constexpr double classification_margin = 64.0 * std::numeric_limits<double>::epsilon();

// How a polygon (vertices relative to the centre) lies against disk(0, r).
struct DiskOverlap {
  enum Kind { cut, contained, apart } kind = cut;
  int winding = 0;  ///< apart: winding number of the polygon about the centre
};

// Conservative classification: `contained` if every vertex lies in the disk
// (then the polygon, inside the convex hull of its vertices, lies in the
// convex disk), `apart` if every edge's closest point to the centre lies
// beyond r (then the disk does not meet the boundary and lies wholly inside
// or outside, by the winding number), `cut` otherwise, and wherever the
// rounding margin leaves the answer open.
DiskOverlap classify(std::span<const Vec2> relative, double r) {
  bool contained = true, apart = true;
  int winding = 0;
  const Vec2 origin{0.0, 0.0};
  for (std::size_t i = 0, j = relative.size() - 1; i < relative.size(); j = i++) {
    const Vec2 a = relative[j], b = relative[i];
    const double length_a = std::sqrt(dot(a, a)), length_b = std::sqrt(dot(b, b));
    if (!(length_a <= r - classification_margin * (length_a + r))) contained = false;
    if (apart) {
      const Vec2 ab = b - a;
      const double qa = dot(ab, ab);
      const double t = qa > 0.0 ? std::clamp(-dot(a, ab) / qa, 0.0, 1.0) : 0.0;
      const Vec2 closest = a + t * ab;
      const double distance = std::sqrt(dot(closest, closest));
      if (!(distance - classification_margin * (length_a + length_b + r) > r)) apart = false;
    }
    // Winding number (exact: orientation predicate, exact comparisons).
    if (a.y <= 0.0) {
      if (b.y > 0.0 && orient2d(a, b, origin) > 0) ++winding;
    } else if (b.y <= 0.0 && orient2d(a, b, origin) < 0) {
      --winding;
    }
  }
  if (contained) return {DiskOverlap::contained, 0};
  if (apart) return {DiskOverlap::apart, winding};
  return {DiskOverlap::cut, 0};
}

// Signed area of polygon ∩ disk(0, r) for the polygon given relative to the
// centre (original: the same polygon in its own coordinates, whose area is
// returned where it lies in the disk; scale: the area of the original per
// unit area of the relative polygon).
double relative_disk_area(std::span<const Vec2> relative, std::span<const Vec2> original, double r, double scale) {
  const DiskOverlap overlap = classify(relative, r);
  switch (overlap.kind) {
    case DiskOverlap::contained:
      return signed_area(original);
    case DiskOverlap::apart:
      return overlap.winding == 0 ? 0.0 : overlap.winding * std::numbers::pi * r * r * scale;
    case DiskOverlap::cut:
      break;
  }
  double area = 0.0;
  for (std::size_t i = 0, j = relative.size() - 1; i < relative.size(); j = i++) {
    area += triangle_disk_area(relative[j], relative[i], r);
  }
  return scale * area;
}

}  // namespace

double polygon_disk_area(std::span<const Vec2> polygon, Vec2 center, double radius) {
  const std::size_t m = polygon.size();
  if (m < 3 || !(radius > 0.0)) return 0.0;
  std::vector<Vec2> relative(m);
  for (std::size_t i = 0; i < m; ++i) relative[i] = polygon[i] - center;
  return relative_disk_area(relative, polygon, radius, 1.0);
}

double polygon_ellipse_area(std::span<const Vec2> polygon, const Ellipse& ellipse) {
  if (polygon.size() < 3) return 0.0;
  const double c = std::cos(ellipse.rotation), s = std::sin(ellipse.rotation);
  std::vector<Vec2> mapped(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 r = polygon[i] - ellipse.center;
    mapped[i] = {(c * r.x + s * r.y) / ellipse.semi_axis_a, (-s * r.x + c * r.y) / ellipse.semi_axis_b};
    // The disk areas take fourth powers of these: beyond max_coordinate
    // semi-axes they overflow (a semi-axis of 1e-80 against a unit square
    // gave NaN), and the polygon could not place its edges on the scale of
    // the ellipse anyway.
    if (!(std::abs(mapped[i].x) <= max_coordinate) || !(std::abs(mapped[i].y) <= max_coordinate)) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "the ellipse's semi-axes (%.3g, %.3g) are too small for the polygon: its vertex %zu lies more "
                    "than %s semi-axes from the centre",
                    ellipse.semi_axis_a, ellipse.semi_axis_b, i, max_coordinate_text);
      throw Error(VOF_ERROR_INVALID_ARGUMENT, text);
    }
  }
  return relative_disk_area(mapped, polygon, 1.0, ellipse.semi_axis_a * ellipse.semi_axis_b);
}

}  // namespace vof
