// General polygon clipping: intersection, union and difference of two
// arbitrary polygons (non-convex, self-intersecting; even-odd rule) after
// Greiner & Hormann (1998) with the degenerate-case extension of Kim & Kim
// (2006). Sect. 5.2, "Clipped Polygon Collection".
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/vec2.hpp"
#include "vof/vof.h"

namespace vof {

enum class BooleanOp {
  intersection = VOF_BOOLEAN_INTERSECTION,
  union_ = VOF_BOOLEAN_UNION,
  difference = VOF_BOOLEAN_DIFFERENCE,
};

/// A list of simple polygons in CSR layout: polygon k has vertices
/// vertices[offsets[k]] .. vertices[offsets[k+1]-1]. Outer boundaries are
/// counter-clockwise, holes clockwise.
struct PolygonSet {
  std::vector<Vec2> vertices;
  std::vector<std::int64_t> offsets{0};

  std::int64_t size() const { return static_cast<std::int64_t>(offsets.size()) - 1; }
  std::span<const Vec2> polygon(std::int64_t k) const {
    return {vertices.data() + offsets[k], static_cast<std::size_t>(offsets[k + 1] - offsets[k])};
  }
};

/// Area of the region a PolygonSet describes: the sum of the signed areas of
/// its polygons (holes, being clockwise, count negative).
double total_area(const PolygonSet& set);

/// The region A op B as simple polygons whose signed areas sum to its area.
/// The intersection of two strictly convex polygons takes a fast path
/// (boolean/convex_intersection.hpp); everything else the general one.
/// Throws vof::Error(VOF_ERROR_INTERNAL) if the traced boundary failed to
/// close, which the exact classification rules out (it would be a bug).
PolygonSet polygon_boolean(BooleanOp op, std::span<const Vec2> a, std::span<const Vec2> b);

/// The same result by the general Greiner-Hormann / Kim-Kim algorithm alone,
/// for every input (exposed so that tests and benchmarks reach that path).
PolygonSet polygon_boolean_general(BooleanOp op, std::span<const Vec2> a, std::span<const Vec2> b);

}  // namespace vof
