// Internal error type of libvof: C++ code throws vof::Error, the C boundary
// (src/capi/guard.hpp) turns it into a status and a thread-local message.
#pragma once

#include <stdexcept>
#include <string>

#include "vof/vof.h"

namespace vof {

class Error : public std::runtime_error {
 public:
  Error(vof_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  vof_status status() const noexcept { return status_; }

 private:
  vof_status status_;
};

}  // namespace vof
