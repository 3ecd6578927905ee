// C API of the geometry kernel: predicates, area and moments (eq. 61),
// segment intersection, point in polygon, half-plane clipping.
#include <cmath>
#include <string>

#include "capi/guard.hpp"
#include "capi/polygon_set_output.hpp"
#include "capi/small_polygon.hpp"
#include "geometry/halfplane_clip.hpp"
#include "geometry/point_in_polygon.hpp"
#include "geometry/polygon_area.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_intersection.hpp"

using vof::Error;
using vof::Vec2;
namespace capi = vof::capi;

namespace {

Vec2 read_normal(const double normal[2]) {
  const Vec2 n = capi::read_point(normal, "normal");
  if (n.x == 0.0 && n.y == 0.0) throw Error(VOF_ERROR_INVALID_ARGUMENT, "argument 'normal' is the zero vector");
  return n;
}

void require_finite(double v, const char* name) {
  if (!std::isfinite(v)) throw Error(VOF_ERROR_NOT_FINITE, std::string("argument '") + name + "' is NaN or infinite");
}

}  // namespace

extern "C" {

vof_status vof_orient2d(const double a[2], const double b[2], const double c[2], int32_t* orientation) {
  return capi::guard([&] {
    capi::require_pointer(orientation, "orientation");
    *orientation = vof::orient2d(capi::read_point(a, "a"), capi::read_point(b, "b"), capi::read_point(c, "c"));
  });
}

vof_status vof_polygon_area(int64_t n, const double* xy, vof_area_formula formula, double* area) {
  return capi::guard([&] {
    capi::require_pointer(area, "area");
    const auto chosen = capi::enum_value(formula);
    if (chosen != VOF_AREA_CROSS_PRODUCT && chosen != VOF_AREA_REDUCED) {
      throw Error(VOF_ERROR_INVALID_ARGUMENT,
                  "argument 'formula' is " + std::to_string(chosen) + ", not a vof_area_formula");
    }
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> p) {
      *area = chosen == VOF_AREA_REDUCED ? vof::signed_area_reduced(p) : vof::signed_area(p);
    });
  });
}

vof_status vof_polygon_moments(int64_t n, const double* xy, double* area, double first_moment[2]) {
  return capi::guard([&] {
    capi::require_pointer(area, "area");
    capi::require_pointer(first_moment, "first_moment");
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> p) {
      const vof::PolygonMoments m = vof::polygon_moments(p);
      *area = m.area;
      first_moment[0] = m.first_moment.x;
      first_moment[1] = m.first_moment.y;
    });
  });
}

vof_status vof_polygon_centroid(int64_t n, const double* xy, double centroid[2]) {
  return capi::guard([&] {
    capi::require_pointer(centroid, "centroid");
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> p) {
      const vof::PolygonMoments m = vof::polygon_moments(p);
      if (m.area == 0.0) throw Error(VOF_ERROR_DEGENERATE_GEOMETRY, "polygon has zero signed area: no centroid");
      centroid[0] = m.first_moment.x / m.area;
      centroid[1] = m.first_moment.y / m.area;
    });
  });
}

vof_status vof_segment_intersect(const double p0[2], const double p1[2], const double q0[2], const double q1[2],
                                 vof_segment_relation* relation, double points[4], int32_t* n_points) {
  return capi::guard([&] {
    capi::require_pointer(relation, "relation");
    capi::require_pointer(points, "points");
    capi::require_pointer(n_points, "n_points");
    const vof::SegmentIntersection r =
        vof::intersect_segments(capi::read_point(p0, "p0"), capi::read_point(p1, "p1"),
                                capi::read_point(q0, "q0"), capi::read_point(q1, "q1"));
    *relation = static_cast<vof_segment_relation>(r.relation);
    *n_points = r.n_points;
    for (int k = 0; k < r.n_points; ++k) {
      points[2 * k] = r.point[k].x;
      points[2 * k + 1] = r.point[k].y;
    }
  });
}

vof_status vof_point_in_polygon_crossing(const double p[2], int64_t n, const double* xy, vof_location* location) {
  return capi::guard([&] {
    capi::require_pointer(location, "location");
    const Vec2 point = capi::read_point(p, "p");
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> poly) { *location = vof::locate_by_crossing(point, poly); });
  });
}

vof_status vof_point_in_polygon_winding(const double p[2], int64_t n, const double* xy, int32_t* winding_number,
                                        vof_location* location) {
  return capi::guard([&] {
    capi::require_pointer(winding_number, "winding_number");
    capi::require_pointer(location, "location");
    const Vec2 point = capi::read_point(p, "p");
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> poly) {
      const vof::WindingResult r = vof::locate_by_winding(point, poly);
      *winding_number = r.winding_number;
      *location = r.location;
    });
  });
}

vof_status vof_clip_halfplane_area(int64_t n, const double* xy, const double normal[2], double d, double* area) {
  return capi::guard([&] {
    capi::require_pointer(area, "area");
    const Vec2 nrm = read_normal(normal);
    require_finite(d, "d");
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> p) { *area = vof::clip_halfplane_area(p, nrm, d); });
  });
}

vof_status vof_clip_halfplane(int64_t n, const double* xy, const double normal[2], double d, int64_t piece_capacity,
                              int64_t vertex_capacity, int64_t* piece_offsets, double* piece_xy, int64_t* n_pieces,
                              int64_t* n_vertices) {
  return capi::guard([&] {
    capi::require_pointer(n_pieces, "n_pieces");
    capi::require_pointer(n_vertices, "n_vertices");
    capi::require_capacity(piece_capacity, "piece_capacity");
    capi::require_capacity(vertex_capacity, "vertex_capacity");
    const Vec2 nrm = read_normal(normal);
    require_finite(d, "d");
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> p) {
      capi::write_polygon_set(vof::clip_halfplane(p, nrm, d), piece_capacity, vertex_capacity, piece_offsets,
                              piece_xy, n_pieces, n_vertices);
    });
  });
}

}  // extern "C"
