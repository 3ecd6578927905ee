#include "geometry/boolean/convex_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/boolean/exact_crossing.hpp"
#include "geometry/boolean/polygon_output.hpp"
#include "geometry/predicates.hpp"

namespace vof::boolean {
namespace {

// Which half of the circle of directions d points to: [0, pi) or [pi, 2 pi).
bool in_upper_half(Vec2 d) { return d.y > 0.0 || (d.y == 0.0 && d.x > 0.0); }

// The crossing of the edge s -> e with the clip line c0 -> c1 (the signs of
// s and e are strictly opposite). Where the rounded side values are too
// inaccurate (an edge nearly parallel to the line), the parameter comes from
// exact cross products instead.
Vec2 crossing(Vec2 s, Vec2 e, Vec2 c0, Vec2 c1) {
  const Vec2 dc = c1 - c0, us = s - c0, ue = e - c0;
  const double ds = cross(dc, us), de = cross(dc, ue);
  const double rounding = 4 * std::numeric_limits<double>::epsilon() * (std::abs(dc.x) + std::abs(dc.y)) *
                          std::max({std::abs(us.x), std::abs(us.y), std::abs(ue.x), std::abs(ue.y)});
  const double t = rounding <= 1e-12 * (std::abs(ds) + std::abs(de)) ? ds / (ds - de)
                                                                       : crossing_parameter(s, e, c0, c1);
  return lerp(s, e, std::clamp(t, 0.0, 1.0));
}

}  // namespace

int strictly_convex_orientation(std::span<const Vec2> p) {
  const std::size_t n = p.size();
  if (n < 3) return 0;
  int orientation = 0, half_changes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 u = p[i], v = p[(i + 1) % n], w = p[(i + 2) % n];
    const int turn = orient2d(u, v, w);
    if (turn == 0 || (orientation != 0 && turn != orientation)) return 0;
    orientation = turn;
    // Turning in one sense, the edge direction sweeps the circle once exactly
    // when it changes half twice (a pentagram sweeps it twice).
    if (in_upper_half(v - u) != in_upper_half(w - v)) ++half_changes;
  }
  return half_changes == 2 ? orientation : 0;
}

PolygonSet intersect_convex(std::span<const Vec2> a, int orientation_a, std::span<const Vec2> b,
                            int orientation_b) {
  const std::size_t na = a.size(), nb = b.size();
  std::vector<Vec2> current(a.begin(), a.end()), next;
  if (orientation_a < 0) std::reverse(current.begin(), current.end());
  current.reserve(na + nb);
  next.reserve(na + nb);
  std::vector<int> side;
  for (std::size_t j = 0; j < nb && current.size() >= 3; ++j) {
    // Clip line c0 -> c1, an edge of B taken counter-clockwise: keep its left.
    const Vec2 c0 = orientation_b > 0 ? b[j] : b[nb - 1 - j];
    const Vec2 c1 = orientation_b > 0 ? b[(j + 1) % nb] : b[(2 * nb - 2 - j) % nb];
    const std::size_t m = current.size();
    side.resize(m);
    bool all_kept = true;
    for (std::size_t k = 0; k < m; ++k) {
      side[k] = orient2d(c0, c1, current[k]);
      all_kept = all_kept && side[k] >= 0;
    }
    if (all_kept) continue;
    next.clear();
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t l = k + 1 < m ? k + 1 : 0;
      const Vec2 s = current[k], e = current[l];
      if (side[k] >= 0) next.push_back(s);
      if (side[k] * side[l] < 0) next.push_back(crossing(s, e, c0, c1));
    }
    current.swap(next);
  }
  PolygonSet result;
  result.vertices = std::move(current);
  close_polygon(result);
  return result;
}

}  // namespace vof::boolean
