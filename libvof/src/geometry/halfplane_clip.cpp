// Clipping by the half-plane { x : n . x - d <= 0 } (Sect. 5.2, "Clipped
// Polygon Collection", with a half-plane as the subject).
#include "geometry/halfplane_clip.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

#include "geometry/polygon_area.hpp"

namespace vof {

// Sutherland-Hodgman against one line, accumulating eq. (61) on the fly.
// Coordinates are taken relative to the first vertex so that elements far
// from the origin keep their relative accuracy.
double clip_halfplane_area(std::span<const Vec2> polygon, Vec2 normal, double d) {
  const std::size_t m = polygon.size();
  if (m < 3) return 0.0;
  const Vec2 origin = polygon[0];
  const double d_local = d - dot(normal, origin);

  double twice_area = 0.0;
  Vec2 first{}, previous{};
  bool started = false;
  auto emit = [&](Vec2 v) {
    if (started) {
      twice_area += cross(previous, v);
    } else {
      first = v;
      started = true;
    }
    previous = v;
  };

  Vec2 a = polygon[m - 1] - origin;
  double s_a = dot(normal, a) - d_local;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 b = polygon[i] - origin;
    const double s_b = dot(normal, b) - d_local;
    if ((s_a <= 0.0) != (s_b <= 0.0)) emit(lerp(a, b, s_a / (s_a - s_b)));
    if (s_b <= 0.0) emit(b);
    a = b;
    s_a = s_b;
  }
  if (started) twice_area += cross(previous, first);
  return 0.5 * twice_area;
}

namespace {

// A run of the clipped boundary between two points on the clip line.
struct Chain {
  std::vector<Vec2> vertices;  // from its entry point to its exit point
  double entry_key = 0.0;      // position of the ends along the cap direction
  double exit_key = 0.0;
  std::size_t next = 0;        // chain whose entry the cap from our exit reaches
};

struct ClippedVertex {
  Vec2 point;
  bool on_line;
};

// Sutherland-Hodgman output with consecutive duplicates removed, each vertex
// flagged if it lies on the clip line.
std::vector<ClippedVertex> sutherland_hodgman(std::span<const Vec2> polygon, Vec2 normal, double d) {
  std::vector<ClippedVertex> out;
  auto emit = [&](Vec2 v, bool on_line) {
    if (out.empty() || !(out.back().point == v)) out.push_back({v, on_line});
    else out.back().on_line = out.back().on_line || on_line;
  };
  const std::size_t m = polygon.size();
  Vec2 a = polygon[m - 1];
  double s_a = dot(normal, a) - d;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 b = polygon[i];
    const double s_b = dot(normal, b) - d;
    if ((s_a <= 0.0) != (s_b <= 0.0)) emit(lerp(a, b, s_a / (s_a - s_b)), true);
    if (s_b <= 0.0) emit(b, s_b == 0.0);
    a = b;
    s_a = s_b;
  }
  while (out.size() > 1 && out.front().point == out.back().point) {
    out.front().on_line = out.front().on_line || out.back().on_line;
    out.pop_back();
  }
  return out;
}

void append_piece(PolygonSet& pieces, const std::vector<Vec2>& piece) {
  if (piece.size() < 3 || signed_area(piece) == 0.0) return;
  pieces.vertices.insert(pieces.vertices.end(), piece.begin(), piece.end());
  pieces.offsets.push_back(static_cast<std::int64_t>(pieces.vertices.size()));
}

}  // namespace

// The Sutherland-Hodgman polygon of a non-convex input may run back and forth
// along the clip line, joining separate pieces by zero-width bridges. The
// bridges are cut out, leaving chains of the boundary that start and end on
// the line; each chain's exit is then capped to the nearest chain entry ahead
// of it along the line in the direction that keeps the region on the side of
// the input's orientation, and the pieces are traced.
PolygonSet clip_halfplane(std::span<const Vec2> polygon, Vec2 normal, double d) {
  PolygonSet pieces;
  if (polygon.size() < 3) return pieces;
  const std::vector<ClippedVertex> clipped = sutherland_hodgman(polygon, normal, d);
  const std::size_t k = clipped.size();
  if (k < 3) return pieces;

  // An edge between two on-line vertices lies on the line: cut it.
  std::size_t first_cut = k;
  for (std::size_t i = 0; i < k; ++i) {
    if (clipped[i].on_line && clipped[(i + 1) % k].on_line) {
      first_cut = i;
      break;
    }
  }
  if (first_cut == k) {  // no bridge: one piece
    std::vector<Vec2> piece;
    for (const ClippedVertex& v : clipped) piece.push_back(v.point);
    append_piece(pieces, piece);
    return pieces;
  }

  const double orientation = signed_area(polygon) >= 0.0 ? 1.0 : -1.0;
  const Vec2 cap_direction = orientation * Vec2{-normal.y, normal.x};
  std::vector<Chain> chains;
  for (std::size_t step = 1; step <= k; ++step) {
    const std::size_t i = (first_cut + step) % k;  // a chain starts after a cut
    if (step == 1 || (clipped[(i + k - 1) % k].on_line && clipped[i].on_line)) {
      chains.emplace_back();
    }
    chains.back().vertices.push_back(clipped[i].point);
  }
  // Single-vertex chains are points where the boundary only touches the line.
  std::erase_if(chains, [](const Chain& c) { return c.vertices.size() < 2; });
  for (Chain& c : chains) {
    c.entry_key = dot(cap_direction, c.vertices.front());
    c.exit_key = dot(cap_direction, c.vertices.back());
  }
  for (Chain& c : chains) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < chains.size(); ++j) {
      const double ahead = chains[j].entry_key - c.exit_key;
      if (ahead >= 0.0 && ahead < best) {
        best = ahead;
        c.next = j;
      }
    }
  }
  std::vector<bool> used(chains.size(), false);
  for (std::size_t start = 0; start < chains.size(); ++start) {
    if (used[start]) continue;
    std::vector<Vec2> piece;
    for (std::size_t c = start; !used[c]; c = chains[c].next) {
      used[c] = true;
      piece.insert(piece.end(), chains[c].vertices.begin(), chains[c].vertices.end());
    }
    append_piece(pieces, piece);
  }
  return pieces;
}

}  // namespace vof
