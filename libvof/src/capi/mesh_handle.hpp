// The opaque vof_mesh of the C API: a vof::Mesh, shared by every C API file
// that takes a mesh. The mesh is owned jointly by its handle and by the
// transports made from it (vof_transport_create keeps both meshes alive),
// so a caller may destroy the handles of a step's meshes before its
// transport.
#pragma once

#include <memory>
#include <utility>

#include "capi/guard.hpp"
#include "topology/mesh.hpp"
#include "vof/vof.h"

struct vof_mesh {
  std::shared_ptr<const vof::Mesh> owner;
  const vof::Mesh& mesh;  ///< *owner
};

namespace vof::capi {

/// A new handle owning `mesh`.
inline std::unique_ptr<vof_mesh> make_mesh_handle(Mesh&& mesh) {
  auto owner = std::make_shared<const Mesh>(std::move(mesh));
  const Mesh& reference = *owner;
  return std::unique_ptr<vof_mesh>(new vof_mesh{std::move(owner), reference});
}

/// The mesh of a handle; throws VOF_ERROR_NULL_POINTER for NULL.
inline const Mesh& mesh_of(const vof_mesh* handle) {
  require_pointer(handle, "mesh");
  return handle->mesh;
}

}  // namespace vof::capi
