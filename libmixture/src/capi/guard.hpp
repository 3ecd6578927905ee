// The C boundary: every extern "C" function body runs inside
// mixture::capi::guard, which turns exceptions into a status and a
// thread-local message, so that no exception ever crosses into a C or
// Fortran caller.
#pragma once

#include <cstdint>
#include <span>

#include "mixture/mixture.h"

namespace mixture::capi {

/// Sets the thread-local last-error message (returned by
/// mixture_last_error_message) and returns the status unchanged.
mixture_status set_last_error(mixture_status status, const char* message) noexcept;

/// Empties the thread-local message (the success path).
void clear_last_error() noexcept;

/// The thread-local message itself.
const char* last_error_message_text() noexcept;

/// Maps the exception in flight to a status and message; call only from a
/// catch block.
mixture_status handle_exception() noexcept;

/// Runs body() (which reports failure by throwing mixture::Error) and
/// returns MIXTURE_SUCCESS, or the status of the failure.
template <class Body>
mixture_status guard(Body&& body) noexcept {
  try {
    body();
    clear_last_error();
    return MIXTURE_SUCCESS;
  } catch (...) {
    return handle_exception();
  }
}

/// Throws MIXTURE_ERROR_NULL_POINTER naming the argument if p is NULL.
void require_pointer(const void* p, const char* name);

/// Throws MIXTURE_ERROR_INVALID_ARGUMENT unless n >= 1.
void require_material_count(std::int32_t n, const char* name);

/// The caller array values[0 .. n*per_material-1] as a span, after checking
/// the pointer.
std::span<const double> read_array(std::int32_t n, std::int32_t per_material, const double* values, const char* name);

}  // namespace mixture::capi
