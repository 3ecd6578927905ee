// C API of Youngs' interface reconstruction (Sect. 5.3).
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "capi/guard.hpp"
#include "capi/mesh_handle.hpp"
#include "reconstruct/youngs_cartesian.hpp"
#include "reconstruct/youngs_mesh.hpp"

using vof::Vec2;
namespace capi = vof::capi;

namespace {

// Throws unless every fraction is finite and in [0, 1]; `where` names entry e.
template <class Where>
void check_fractions(std::span<const double> fractions, Where&& where) {
  for (std::size_t e = 0; e < fractions.size(); ++e) {
    const double f = fractions[e];
    if (!std::isfinite(f)) {
      throw vof::Error(VOF_ERROR_NOT_FINITE, where(e) + " is NaN or infinite");
    }
    if (f < 0.0 || f > 1.0) {
      throw vof::Error(VOF_ERROR_INVALID_ARGUMENT, where(e) + " is " + std::to_string(f) + ", must be in [0, 1]");
    }
  }
}

void require_spacing(double h, const char* name) {
  if (!std::isfinite(h)) {
    throw vof::Error(VOF_ERROR_NOT_FINITE, std::string("argument '") + name + "' is NaN or infinite");
  }
  if (!(h > 0.0)) {
    throw vof::Error(VOF_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "' must be positive");
  }
}

// Element e's interface into the caller's arrays (layout in vof.h).
void write_interface(int64_t e, Vec2 normal, double line_constant, Vec2 p0, Vec2 p1, double* normals,
                     double* line_constants, double* segments) {
  normals[2 * e] = normal.x;
  normals[2 * e + 1] = normal.y;
  line_constants[e] = line_constant;
  segments[4 * e] = p0.x;
  segments[4 * e + 1] = p0.y;
  segments[4 * e + 2] = p1.x;
  segments[4 * e + 3] = p1.y;
}

}  // namespace

extern "C" {

vof_status vof_reconstruct_youngs_cartesian(int64_t nx, int64_t ny, double dx, double dy, const double origin[2],
                                            const double* fractions, double* normals, double* line_constants,
                                            double* segments, double* side_fractions) {
  return capi::guard([&] {
    capi::require_count(nx, 1, "nx");
    capi::require_count(ny, 1, "ny");
    if (nx > std::numeric_limits<int64_t>::max() / 4 / ny) {  // 4 nx ny segment entries
      throw vof::Error(VOF_ERROR_INVALID_ARGUMENT, "nx * ny is too large");
    }
    require_spacing(dx, "dx");
    require_spacing(dy, "dy");
    const vof::CartesianBlock block{nx, ny, dx, dy, capi::read_point(origin, "origin")};
    capi::require_pointer(fractions, "fractions");
    capi::require_pointer(normals, "normals");
    capi::require_pointer(line_constants, "line_constants");
    capi::require_pointer(segments, "segments");
    capi::require_pointer(side_fractions, "side_fractions");
    const std::span<const double> f(fractions, static_cast<std::size_t>(nx * ny));
    check_fractions(f, [nx](std::size_t e) {
      const auto k = static_cast<int64_t>(e);
      return "fractions[" + std::to_string(k) + "] (element i = " + std::to_string(k % nx) +
             ", j = " + std::to_string(k / nx) + ")";
    });
    for (int64_t j = 0; j < ny; ++j) {
      for (int64_t i = 0; i < nx; ++i) {
        const vof::YoungsInterface r = vof::youngs_cartesian_element(block, f, i, j);
        const int64_t e = i + nx * j;
        write_interface(e, r.normal, r.line_constant, r.p0, r.p1, normals, line_constants, segments);
        side_fractions[4 * e] = r.side.bottom;
        side_fractions[4 * e + 1] = r.side.right;
        side_fractions[4 * e + 2] = r.side.top;
        side_fractions[4 * e + 3] = r.side.left;
      }
    }
  });
}

vof_status vof_reconstruct_youngs(const vof_mesh* mesh, const double* fractions, double* normals,
                                  double* line_constants, double* segments) {
  return capi::guard([&] {
    const vof::Mesh& m = capi::mesh_of(mesh);
    capi::require_pointer(fractions, "fractions");
    capi::require_pointer(normals, "normals");
    capi::require_pointer(line_constants, "line_constants");
    capi::require_pointer(segments, "segments");
    const std::span<const double> f(fractions, static_cast<std::size_t>(m.n_elements()));
    check_fractions(f, [&m](std::size_t e) {
      return "fraction of element " + std::to_string(static_cast<int64_t>(e) + m.index_base());
    });
    // All elements first, so that a failure leaves the outputs untouched.
    vof::YoungsScratch scratch;
    std::vector<vof::MeshInterface> result(f.size());
    for (std::size_t e = 0; e < f.size(); ++e) {
      result[e] = vof::youngs_mesh_element(m, f, static_cast<int64_t>(e), scratch);
    }
    for (int64_t e = 0; e < m.n_elements(); ++e) {
      const vof::MeshInterface& r = result[static_cast<std::size_t>(e)];
      write_interface(e, r.normal, r.line_constant, r.p0, r.p1, normals, line_constants, segments);
    }
  });
}

}  // extern "C"
