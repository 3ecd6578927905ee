// Internal error type of libmixture: C++ code throws mixture::Error, the C
// boundary (src/capi/guard.hpp) turns it into a status and a thread-local
// message.
#pragma once

#include <stdexcept>
#include <string>

#include "mixture/mixture.h"

namespace mixture {

class Error : public std::runtime_error {
 public:
  Error(mixture_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  mixture_status status() const noexcept { return status_; }

 private:
  mixture_status status_;
};

}  // namespace mixture
