// Writing a PolygonSet into the caller's CSR buffers with the capacity rule
// of vof.h: required sizes always reported; nothing written if too small.
#pragma once

#include <cstdint>

#include "geometry/polygon_boolean.hpp"

namespace vof::capi {

/// Reports sizes in *n_polygons / *n_vertices and writes 0-based offsets
/// (n_polygons + 1 entries) and interleaved coordinates; throws
/// VOF_ERROR_BUFFER_TOO_SMALL (after reporting the sizes) or
/// VOF_ERROR_NULL_POINTER for a missing buffer of non-zero size.
void write_polygon_set(const PolygonSet& set, std::int64_t polygon_capacity, std::int64_t vertex_capacity,
                       std::int64_t* offsets, double* xy, std::int64_t* n_polygons, std::int64_t* n_vertices);

}  // namespace vof::capi
