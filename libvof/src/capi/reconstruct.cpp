// C API of interface reconstruction: interface positioning (Sect. 5.3).
#include "capi/guard.hpp"
#include "capi/small_polygon.hpp"
#include "reconstruct/line_constant.hpp"

using vof::Vec2;
namespace capi = vof::capi;

extern "C" {

// Positioning runs once per mixed element and step: the small-polygon path
// keeps it allocation-free.
vof_status vof_line_constant(int64_t n, const double* xy, const double normal[2], double fraction, double* d) {
  return capi::guard([&] {
    capi::require_pointer(d, "d");
    const Vec2 nrm = capi::read_point(normal, "normal");
    capi::with_polygon(n, xy, "xy",
                       [&](std::span<const Vec2> polygon) { *d = vof::line_constant(polygon, nrm, fraction); });
  });
}

}  // extern "C"
