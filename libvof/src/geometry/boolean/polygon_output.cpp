#include "geometry/boolean/polygon_output.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/predicates.hpp"

namespace vof::boolean {

bool within_rounding(Vec2 p, Vec2 q) {
  constexpr double tolerance = 8 * std::numeric_limits<double>::epsilon();
  const double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(q.x), std::abs(q.y)});
  return std::abs(p.x - q.x) <= tolerance * scale && std::abs(p.y - q.y) <= tolerance * scale;
}

namespace {

// A polygon whose width (twice its area over its perimeter) is within the
// rounding error of its coordinates: a sliver of nearly collinear edges that
// double coordinates cannot represent as a simple polygon.
bool is_sliver(std::span<const Vec2> p) {
  double twice_area = 0.0, perimeter = 0.0, scale = 0.0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    twice_area += cross(p[j], p[i]);
    perimeter += std::hypot(p[i].x - p[j].x, p[i].y - p[j].y);
    scale = std::max({scale, std::abs(p[i].x), std::abs(p[i].y)});
  }
  return std::abs(twice_area) <= perimeter * 16 * std::numeric_limits<double>::epsilon() * scale;
}

}  // namespace

void close_polygon(PolygonSet& result) {
  std::vector<Vec2>& v = result.vertices;
  const auto first = static_cast<std::size_t>(result.offsets.back());
  // Drop vertices within rounding of the previous one, and the middle vertex
  // of every exactly collinear triple: along the loop, keeping what is left a
  // chain of proper turns ...
  std::size_t kept = first;
  for (std::size_t k = first; k < v.size(); ++k) {
    if (kept > first && within_rounding(v[kept - 1], v[k])) continue;
    v[kept++] = v[k];
    while (kept - first >= 3 && orient2d(v[kept - 3], v[kept - 2], v[kept - 1]) == 0) {
      v[kept - 2] = v[kept - 1];
      --kept;
    }
  }
  // ... and across the closing edge.
  for (bool changed = true; changed && kept - first >= 3;) {
    changed = false;
    if (within_rounding(v[kept - 1], v[first]) || orient2d(v[kept - 2], v[kept - 1], v[first]) == 0) {
      --kept;
      changed = true;
    } else if (orient2d(v[kept - 1], v[first], v[first + 1]) == 0) {
      for (std::size_t k = first; k + 1 < kept; ++k) v[k] = v[k + 1];
      --kept;
      changed = true;
    }
  }
  v.resize(kept - first >= 3 && !is_sliver(std::span<const Vec2>(v.data() + first, kept - first)) ? kept : first);
  if (v.size() > first) result.offsets.push_back(static_cast<std::int64_t>(v.size()));
}

}  // namespace vof::boolean
