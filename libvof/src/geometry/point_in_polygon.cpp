// Ray-crossing tests (Sect. 5.2, "Point-in-Polygon Test"): a ray from p in +x
// direction; the half-open rule a.y <= p.y < b.y counts a vertex on the ray
// once, and the side of p relative to the edge, decided by the exact
// orientation predicate, tells whether the edge crosses the ray right of p.
#include "geometry/point_in_polygon.hpp"

#include <cstddef>

#include "geometry/predicates.hpp"

namespace vof {
namespace {

struct RayCount {
  bool on_boundary = false;
  int crossings = 0;  // every crossing of the ray
  int winding = 0;    // upward crossings minus downward crossings
};

RayCount count_ray_crossings(Vec2 p, std::span<const Vec2> polygon) {
  RayCount count;
  const std::size_t m = polygon.size();
  for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
    const Vec2 a = polygon[j], b = polygon[i];
    if (on_segment(p, a, b)) {
      count.on_boundary = true;
      return count;
    }
    if (a.y <= p.y && p.y < b.y && orient2d(a, b, p) > 0) {
      ++count.crossings;
      ++count.winding;
    } else if (b.y <= p.y && p.y < a.y && orient2d(a, b, p) < 0) {
      ++count.crossings;
      --count.winding;
    }
  }
  return count;
}

}  // namespace

vof_location locate_by_crossing(Vec2 p, std::span<const Vec2> polygon) {
  const RayCount count = count_ray_crossings(p, polygon);
  if (count.on_boundary) return VOF_ON_BOUNDARY;
  return count.crossings % 2 == 1 ? VOF_INSIDE : VOF_OUTSIDE;
}

WindingResult locate_by_winding(Vec2 p, std::span<const Vec2> polygon) {
  const RayCount count = count_ray_crossings(p, polygon);
  if (count.on_boundary) return {0, VOF_ON_BOUNDARY};
  return {count.winding, count.winding != 0 ? VOF_INSIDE : VOF_OUTSIDE};
}

}  // namespace vof
