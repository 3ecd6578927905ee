#include "capi/polygon_set_output.hpp"

#include "common/limits.hpp"

#include <string>

#include "capi/guard.hpp"

namespace vof::capi {

void write_polygon_set(const PolygonSet& set, std::int64_t polygon_capacity, std::int64_t vertex_capacity,
                       std::int64_t* offsets, double* xy, std::int64_t* n_polygons, std::int64_t* n_vertices) {
  const std::int64_t polygons = set.size();
  const auto vertices = static_cast<std::int64_t>(set.vertices.size());
  *n_polygons = polygons;
  *n_vertices = vertices;
  if (polygons > polygon_capacity || vertices > vertex_capacity) {
    throw Error(VOF_ERROR_BUFFER_TOO_SMALL, "result has " + std::to_string(polygons) + " polygon(s) with " +
                                                std::to_string(vertices) + " vertices; capacities are " +
                                                std::to_string(polygon_capacity) + " and " +
                                                std::to_string(vertex_capacity));
  }
  if (offsets == nullptr && polygons == 0) return;  // an empty result needs no buffer
  require_pointer(offsets, "offsets");
  if (vertices > 0) require_pointer(xy, "xy");
  for (std::int64_t k = 0; k <= polygons; ++k) offsets[k] = set.offsets[static_cast<std::size_t>(k)];
  for (std::int64_t i = 0; i < vertices; ++i) {
    xy[2 * i] = output_coordinate(set.vertices[static_cast<std::size_t>(i)].x);
    xy[2 * i + 1] = output_coordinate(set.vertices[static_cast<std::size_t>(i)].y);
  }
}

}  // namespace vof::capi
