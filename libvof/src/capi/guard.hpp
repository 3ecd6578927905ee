// The C boundary: every extern "C" function body runs inside vof::capi::guard,
// which turns exceptions into a status and a thread-local message, so that no
// exception ever crosses into a C or Fortran caller.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "common/error.hpp"
#include "common/limits.hpp"
#include "geometry/vec2.hpp"
#include "vof/vof.h"

namespace vof::capi {

/// Sets the thread-local last-error message (returned by
/// vof_last_error_message) and returns the status unchanged.
vof_status set_last_error(vof_status status, const char* message) noexcept;

/// Empties the thread-local message (the success path: no allocation).
void clear_last_error() noexcept;

/// The thread-local message itself.
const char* last_error_message_text() noexcept;

/// Maps the exception in flight to a status and message; call only from a
/// catch block.
vof_status handle_exception() noexcept;

/// Runs body() (which returns nothing and reports failure by throwing
/// vof::Error) and returns VOF_SUCCESS, or the status of the failure.
template <class Body>
vof_status guard(Body&& body) noexcept {
  try {
    body();
    clear_last_error();
    return VOF_SUCCESS;
  } catch (...) {
    return handle_exception();
  }
}

/// The integer a C caller passed for an enumeration, read without loading it
/// as the C++ enumeration type: a value outside the enumerators (any int is
/// possible from C) would make that load undefined behaviour.
template <class Enum>
std::underlying_type_t<Enum> enum_value(const Enum& value) noexcept {
  std::underlying_type_t<Enum> raw;
  std::memcpy(&raw, &value, sizeof raw);
  return raw;
}

/// Throws VOF_ERROR_NULL_POINTER naming the argument if p is NULL.
void require_pointer(const void* p, const char* name);

/// Counts above this cannot be the length of an array (at 64 bytes per
/// entry they exceed the address space): larger ones are an invalid
/// argument, not an allocation failure.
constexpr std::int64_t max_count = PTRDIFF_MAX / 64;

/// Throws VOF_ERROR_INVALID_ARGUMENT unless minimum <= n <= max_count.
void require_count(std::int64_t n, std::int64_t minimum, const char* name);
/// Throws VOF_ERROR_INVALID_ARGUMENT if the capacity n of a caller's array
/// is negative (any size above is the caller's).
void require_capacity(std::int64_t n, const char* name);

/// Throws VOF_ERROR_NOT_FINITE naming the first vertex of xy that is NaN or
/// infinite (the slow path of read_points_into).
[[noreturn]] void throw_not_finite_vertex(std::int64_t n, const double* xy, const char* name);

/// Throws VOF_ERROR_INVALID_ARGUMENT naming the first vertex of xy with a
/// coordinate outside the range of common/limits.hpp.
[[noreturn]] void throw_out_of_range_vertex(std::int64_t n, const double* xy, const char* name);

/// Copies n interleaved points into out[0..n-1], throwing
/// VOF_ERROR_NOT_FINITE (naming the argument and the vertex) on NaN or
/// infinity and VOF_ERROR_INVALID_ARGUMENT outside the coordinate range
/// (common/limits.hpp: 0 or 1e-50 <= |x| <= 1e50). Inline and
/// branch-free on the success path: it sits in front of every hot geometry
/// kernel.
inline void read_points_into(std::int64_t n, const double* xy, const char* name, Vec2* out) {
  require_pointer(xy, name);
  double finite_probe = 0.0;  // x * 0 is NaN exactly when x is NaN or infinite
  double magnitude = 0.0;
  int tiny = 0;  // coordinates with 0 < |x| < min_coordinate
  for (std::int64_t i = 0; i < n; ++i) {
    out[i] = {xy[2 * i], xy[2 * i + 1]};
    finite_probe += xy[2 * i] * 0.0 + xy[2 * i + 1] * 0.0;
    const double ax = std::abs(xy[2 * i]), ay = std::abs(xy[2 * i + 1]);
    magnitude = std::max(magnitude, std::max(ax, ay));
    tiny |= static_cast<int>(ax < min_coordinate && ax > 0.0) | static_cast<int>(ay < min_coordinate && ay > 0.0);
  }
  if (finite_probe != 0.0) throw_not_finite_vertex(n, xy, name);
  if (magnitude > max_coordinate || tiny != 0) throw_out_of_range_vertex(n, xy, name);
}

/// Copies n interleaved points, throwing VOF_ERROR_NOT_FINITE (naming the
/// argument and the vertex) on NaN or infinity.
std::vector<Vec2> read_points(std::int64_t n, const double* xy, const char* name);

/// Reads one point {x, y}, throwing VOF_ERROR_NOT_FINITE on NaN or infinity
/// and VOF_ERROR_INVALID_ARGUMENT beyond max_coordinate.
Vec2 read_point(const double* xy, const char* name);

}  // namespace vof::capi
