// Messages of mesh validation: every number is given in the caller's index
// base, so that a Fortran caller reads its own element and node numbers.
#pragma once

#include <cstdint>
#include <string>

#include "common/error.hpp"

namespace vof::mesh_errors {

/// "element 7" (in index base).
inline std::string element_label(std::int64_t e, int index_base) {
  return "element " + std::to_string(e + index_base);
}

/// A local node/edge, node or element number shifted to the index base.
inline std::string numbered(std::int64_t i, int index_base) { return std::to_string(i + index_base); }

[[noreturn]] inline void throw_invalid_mesh(const std::string& what) {
  throw Error(VOF_ERROR_INVALID_MESH, "invalid mesh: " + what);
}

}  // namespace vof::mesh_errors
