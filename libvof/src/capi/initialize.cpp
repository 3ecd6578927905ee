// C API of round-region areas and of the initial volume fractions, eq. (68).
#include <cmath>
#include <cstdio>
#include <string>

#include "capi/guard.hpp"
#include "capi/mesh_handle.hpp"
#include "capi/small_polygon.hpp"
#include "geometry/disk_area.hpp"
#include "initialize/implicit_fractions.hpp"
#include "initialize/volume_fractions.hpp"

using vof::Error;
using vof::Vec2;
namespace capi = vof::capi;

namespace {

double read_positive(double v, const char* name) {
  if (!std::isfinite(v)) throw Error(VOF_ERROR_NOT_FINITE, std::string("argument '") + name + "' is NaN or infinite");
  if (!(v >= vof::min_length && v <= vof::max_coordinate)) {
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", v);
    throw Error(VOF_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "' is " + value +
                                                ", must be in [" + vof::min_length_text + ", " +
                                                vof::max_coordinate_text + "] (lengths of the disk areas)");
  }
  return v;
}

vof::Ellipse read_ellipse(const double center[2], const double semi_axes[2], double rotation) {
  capi::require_pointer(semi_axes, "semi_axes");
  if (!std::isfinite(rotation)) throw Error(VOF_ERROR_NOT_FINITE, "argument 'rotation' is NaN or infinite");
  return {capi::read_point(center, "center"), read_positive(semi_axes[0], "semi_axes[0]"),
          read_positive(semi_axes[1], "semi_axes[1]"), rotation};
}

std::span<double> fractions_of(const vof::Mesh& mesh, double* fractions) {
  capi::require_pointer(fractions, "fractions");
  return {fractions, static_cast<std::size_t>(mesh.n_elements())};
}

}  // namespace

extern "C" {

vof_status vof_polygon_disk_area(int64_t n, const double* xy, const double center[2], double radius, double* area) {
  return capi::guard([&] {
    capi::require_pointer(area, "area");
    const Vec2 c = capi::read_point(center, "center");
    const double r = read_positive(radius, "radius");
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> p) { *area = vof::polygon_disk_area(p, c, r); });
  });
}

vof_status vof_polygon_ellipse_area(int64_t n, const double* xy, const double center[2], const double semi_axes[2],
                                    double rotation, double* area) {
  return capi::guard([&] {
    capi::require_pointer(area, "area");
    const vof::Ellipse ellipse = read_ellipse(center, semi_axes, rotation);
    capi::with_polygon(n, xy, "xy", [&](std::span<const Vec2> p) { *area = vof::polygon_ellipse_area(p, ellipse); });
  });
}

vof_status vof_mesh_volume_fractions_polygon(const vof_mesh* mesh, int64_t n, const double* region_xy,
                                             double* fractions) {
  return capi::guard([&] {
    const vof::Mesh& m = capi::mesh_of(mesh);
    const std::span<double> f = fractions_of(m, fractions);
    capi::require_count(n, 3, "n");
    const std::vector<Vec2> region = capi::read_points(n, region_xy, "region_xy");
    vof::volume_fractions_polygon(m, region, f);
  });
}

vof_status vof_mesh_volume_fractions_disk(const vof_mesh* mesh, const double center[2], double radius,
                                          double* fractions) {
  return capi::guard([&] {
    const vof::Mesh& m = capi::mesh_of(mesh);
    const std::span<double> f = fractions_of(m, fractions);
    vof::volume_fractions_disk(m, capi::read_point(center, "center"), read_positive(radius, "radius"), f);
  });
}

vof_status vof_mesh_volume_fractions_ellipse(const vof_mesh* mesh, const double center[2], const double semi_axes[2],
                                             double rotation, double* fractions) {
  return capi::guard([&] {
    const vof::Mesh& m = capi::mesh_of(mesh);
    const std::span<double> f = fractions_of(m, fractions);
    vof::volume_fractions_ellipse(m, read_ellipse(center, semi_axes, rotation), f);
  });
}

vof_status vof_mesh_volume_fractions_implicit(const vof_mesh* mesh, vof_level_set phi, void* user_data,
                                              double tolerance, double* fractions, double* error_estimate) {
  return capi::guard([&] {
    const vof::Mesh& m = capi::mesh_of(mesh);
    const std::span<double> f = fractions_of(m, fractions);
    capi::require_pointer(reinterpret_cast<const void*>(phi), "phi");
    capi::require_pointer(error_estimate, "error_estimate");
    if (!(tolerance > 0.0 && tolerance < 1.0)) {
      throw Error(VOF_ERROR_INVALID_ARGUMENT, "argument 'tolerance' is " + std::to_string(tolerance) +
                                                  ", must lie in (0, 1)");
    }
    vof::ImplicitFractionsControl control;
    control.tolerance = tolerance;
    // Results go to a scratch copy first: a failure leaves fractions untouched.
    std::vector<double> result(f.size());
    const double achieved = vof::volume_fractions_implicit(
        m, [&](Vec2 x) { return phi(x.x, x.y, user_data); }, control, result);
    std::copy(result.begin(), result.end(), f.begin());
    *error_estimate = achieved;
  });
}

}  // extern "C"
