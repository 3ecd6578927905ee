#include "capi/guard.hpp"

#include <exception>
#include <new>
#include <string>

#include "common/error.hpp"

namespace mixture::capi {
namespace {

// One message per thread: the library keeps no shared mutable state.
thread_local std::string last_error_message;

}  // namespace

void clear_last_error() noexcept { last_error_message.clear(); }

const char* last_error_message_text() noexcept { return last_error_message.c_str(); }

mixture_status set_last_error(mixture_status status, const char* message) noexcept {
  try {
    last_error_message.assign(message);
  } catch (...) {
    last_error_message.clear();  // keeps the status; only the text is lost
  }
  return status;
}

mixture_status handle_exception() noexcept {
  try {
    throw;
  } catch (const Error& e) {
    return set_last_error(e.status(), e.what());
  } catch (const std::bad_alloc&) {
    return set_last_error(MIXTURE_ERROR_OUT_OF_MEMORY, "libmixture: out of memory");
  } catch (const std::exception& e) {
    return set_last_error(MIXTURE_ERROR_INTERNAL, e.what());
  } catch (...) {
    return set_last_error(MIXTURE_ERROR_INTERNAL, "libmixture: unknown exception");
  }
}

void require_pointer(const void* p, const char* name) {
  if (p == nullptr) throw Error(MIXTURE_ERROR_NULL_POINTER, std::string("argument '") + name + "' is NULL");
}

void require_material_count(std::int32_t n, const char* name) {
  if (n < 1) {
    throw Error(MIXTURE_ERROR_INVALID_ARGUMENT,
                std::string("argument '") + name + "' is " + std::to_string(n) + ", must be at least 1");
  }
}

std::span<const double> read_array(std::int32_t n, std::int32_t per_material, const double* values, const char* name) {
  require_pointer(values, name);
  return {values, static_cast<std::size_t>(n) * static_cast<std::size_t>(per_material)};
}

}  // namespace mixture::capi

extern "C" const char* mixture_last_error_message(void) { return mixture::capi::last_error_message_text(); }
