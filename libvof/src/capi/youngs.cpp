// C API of Youngs' interface reconstruction (Sect. 5.3).
#include <cstdint>
#include <vector>

#include "capi/guard.hpp"
#include "capi/mesh_handle.hpp"
#include "capi/reconstruction_io.hpp"
#include "reconstruct/youngs_cartesian.hpp"
#include "reconstruct/youngs_mesh.hpp"

namespace capi = vof::capi;

extern "C" {

vof_status vof_reconstruct_youngs_cartesian(int64_t nx, int64_t ny, double dx, double dy, const double origin[2],
                                            const double* fractions, double* normals, double* line_constants,
                                            double* segments, double* side_fractions) {
  return capi::guard([&] {
    const capi::CartesianInput in = capi::read_cartesian_input(
        nx, ny, dx, dy, origin, fractions,
        {{normals, "normals"}, {line_constants, "line_constants"}, {segments, "segments"},
         {side_fractions, "side_fractions"}});
    // Every element first, then the outputs (untouched on failure).
    std::vector<vof::YoungsInterface> result(static_cast<std::size_t>(nx * ny));
    for (int64_t j = 0; j < ny; ++j) {
      for (int64_t i = 0; i < nx; ++i) {
        result[static_cast<std::size_t>(i + nx * j)] = vof::youngs_cartesian_element(in.block, in.fractions, i, j);
      }
    }
    for (int64_t e = 0; e < nx * ny; ++e) {
      const vof::YoungsInterface& r = result[static_cast<std::size_t>(e)];
      capi::write_interface(e, {r.normal, r.line_constant, r.p0, r.p1}, normals, line_constants, segments);
      side_fractions[4 * e] = r.side.bottom;
      side_fractions[4 * e + 1] = r.side.right;
      side_fractions[4 * e + 2] = r.side.top;
      side_fractions[4 * e + 3] = r.side.left;
    }
  });
}

vof_status vof_reconstruct_youngs(const vof_mesh* mesh, const double* fractions, double* normals,
                                  double* line_constants, double* segments) {
  return capi::guard([&] {
    const vof::Mesh& m = capi::mesh_of(mesh);
    const auto f = capi::read_mesh_fractions(
        m, fractions, {{normals, "normals"}, {line_constants, "line_constants"}, {segments, "segments"}});
    vof::YoungsScratch scratch;
    std::vector<vof::MeshInterface> result(f.size());
    for (std::size_t e = 0; e < f.size(); ++e) {
      result[e] = vof::youngs_mesh_element(m, f, static_cast<int64_t>(e), scratch);
    }
    capi::write_interfaces(result, normals, line_constants, segments);
  });
}

}  // extern "C"
