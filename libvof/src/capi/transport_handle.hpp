// The opaque vof_transport of the C API: the total transport volumes of one
// remap step and, after vof_transport_materials, the material transport.
#pragma once

#include <memory>

#include "capi/guard.hpp"
#include "remap/material_transport.hpp"
#include "remap/transport.hpp"
#include "vof/vof.h"

struct vof_transport {
  vof::Transport transport;
  vof::MaterialTransport materials;
  bool valid = true;  ///< false after a failed vof_transport_update
  /// The meshes `transport` refers to, kept alive (capi/mesh_handle.hpp).
  std::shared_ptr<const vof::Mesh> before, after;
};

namespace vof::capi {

/// The handle itself; throws VOF_ERROR_NULL_POINTER for NULL and
/// VOF_ERROR_INVALID_ARGUMENT if its last vof_transport_update failed.
inline vof_transport& transport_of(vof_transport* handle) {
  require_pointer(handle, "transport");
  if (!handle->valid) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT,
                "argument 'transport' holds no step: its last vof_transport_update failed");
  }
  return *handle;
}
inline const vof_transport& transport_of(const vof_transport* handle) {
  return transport_of(const_cast<vof_transport*>(handle));
}

/// The material transport of a handle; throws VOF_ERROR_INVALID_ARGUMENT if
/// vof_transport_materials has not succeeded on it.
inline const MaterialTransport& materials_of(const vof_transport& handle) {
  if (handle.materials.n_materials == 0) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT,
                "no material transport in 'transport': call vof_transport_materials first");
  }
  return handle.materials;
}

}  // namespace vof::capi
