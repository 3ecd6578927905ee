// C API of general polygon clipping (Greiner & Hormann with Kim & Kim's
// degenerate cases), Sect. 5.2 "Clipped Polygon Collection".
#include <cstdint>
#include <string>
#include <vector>

#include "capi/guard.hpp"
#include "capi/polygon_set_output.hpp"
#include "geometry/polygon_boolean.hpp"

using vof::Error;
using vof::Vec2;
namespace capi = vof::capi;

namespace {

// A C caller may pass any int as the operation (see capi::enum_value).
vof::BooleanOp read_op(const vof_boolean_op& op) {
  const auto value = capi::enum_value(op);
  switch (value) {
    case VOF_BOOLEAN_INTERSECTION:
    case VOF_BOOLEAN_UNION:
    case VOF_BOOLEAN_DIFFERENCE:
      return static_cast<vof::BooleanOp>(value);
    default:
      throw Error(VOF_ERROR_INVALID_ARGUMENT, "argument 'op' is " + std::to_string(value) + ", not a vof_boolean_op");
  }
}

// Validates the operands (n >= 3, finite coordinates) and returns A op B.
vof::PolygonSet boolean_of(const vof_boolean_op& op, int64_t n_a, const double* a_xy, int64_t n_b, const double* b_xy) {
  const vof::BooleanOp boolean_op = read_op(op);
  capi::require_count(n_a, 3, "n_a");
  capi::require_count(n_b, 3, "n_b");
  const std::vector<Vec2> a = capi::read_points(n_a, a_xy, "a_xy");
  const std::vector<Vec2> b = capi::read_points(n_b, b_xy, "b_xy");
  return vof::polygon_boolean(boolean_op, a, b);
}

}  // namespace

extern "C" {

vof_status vof_polygon_boolean(vof_boolean_op op, int64_t n_a, const double* a_xy, int64_t n_b, const double* b_xy,
                               int64_t polygon_capacity, int64_t vertex_capacity, int64_t* polygon_offsets,
                               double* polygon_xy, int64_t* n_polygons, int64_t* n_vertices) {
  return capi::guard([&] {
    capi::require_pointer(n_polygons, "n_polygons");
    capi::require_pointer(n_vertices, "n_vertices");
    capi::require_capacity(polygon_capacity, "polygon_capacity");
    capi::require_capacity(vertex_capacity, "vertex_capacity");
    capi::write_polygon_set(boolean_of(op, n_a, a_xy, n_b, b_xy), polygon_capacity, vertex_capacity,
                            polygon_offsets, polygon_xy, n_polygons, n_vertices);
  });
}

vof_status vof_polygon_boolean_area(vof_boolean_op op, int64_t n_a, const double* a_xy, int64_t n_b,
                                    const double* b_xy, double* area) {
  return capi::guard([&] {
    capi::require_pointer(area, "area");
    *area = vof::total_area(boolean_of(op, n_a, a_xy, n_b, b_xy));
  });
}

}  // extern "C"
