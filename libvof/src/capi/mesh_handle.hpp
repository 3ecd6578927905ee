// The opaque vof_mesh of the C API: a vof::Mesh, shared by every C API file
// that takes a mesh.
#pragma once

#include "capi/guard.hpp"
#include "topology/mesh.hpp"
#include "vof/vof.h"

struct vof_mesh {
  vof::Mesh mesh;
};

namespace vof::capi {

/// The mesh of a handle; throws VOF_ERROR_NULL_POINTER for NULL.
inline const Mesh& mesh_of(const vof_mesh* handle) {
  require_pointer(handle, "mesh");
  return handle->mesh;
}

}  // namespace vof::capi
