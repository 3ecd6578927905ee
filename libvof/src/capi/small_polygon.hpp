// Reading a caller's polygon at the C boundary: validated (n >= 3, finite
// coordinates) and, for small polygons, copied onto the stack so that the
// hot geometry kernels behind the C API do not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "capi/guard.hpp"
#include "geometry/vec2.hpp"

namespace vof::capi {

/// Polygons of up to this many vertices are read onto the stack.
inline constexpr std::int64_t small_polygon_size = 32;

/// Runs kernel(std::span<const Vec2>) on the n validated vertices of xy.
template <class Kernel>
void with_polygon(std::int64_t n, const double* xy, const char* name, Kernel&& kernel) {
  require_count(n, 3, "n");
  if (n <= small_polygon_size) {
    // Uninitialised stack storage: only the n vertices read are written.
    union SmallPolygon {
      SmallPolygon() {}
      Vec2 vertex[small_polygon_size];
    } storage;
    read_points_into(n, xy, name, storage.vertex);
    kernel(std::span<const Vec2>(storage.vertex, static_cast<std::size_t>(n)));
  } else {
    const std::vector<Vec2> vertices = read_points(n, xy, name);
    kernel(std::span<const Vec2>(vertices));
  }
}

}  // namespace vof::capi
