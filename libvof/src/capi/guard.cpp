#include "capi/guard.hpp"

#include <cmath>
#include <cstdio>
#include <new>

namespace vof::capi {
namespace {

// One message per thread: the library keeps no shared mutable state.
thread_local std::string last_error_message;

}  // namespace

void clear_last_error() noexcept { last_error_message.clear(); }

const char* last_error_message_text() noexcept { return last_error_message.c_str(); }

vof_status set_last_error(vof_status status, const char* message) noexcept {
  try {
    last_error_message.assign(message);
  } catch (...) {
    last_error_message.clear();  // keeps the status; only the text is lost
  }
  return status;
}

vof_status handle_exception() noexcept {
  try {
    throw;
  } catch (const Error& e) {
    return set_last_error(e.status(), e.what());
  } catch (const std::bad_alloc&) {
    return set_last_error(VOF_ERROR_OUT_OF_MEMORY, "libvof: out of memory");
  } catch (const std::exception& e) {
    return set_last_error(VOF_ERROR_INTERNAL, e.what());
  } catch (...) {
    return set_last_error(VOF_ERROR_INTERNAL, "libvof: unknown exception");
  }
}

void require_pointer(const void* p, const char* name) {
  if (p == nullptr) throw Error(VOF_ERROR_NULL_POINTER, std::string("argument '") + name + "' is NULL");
}

void require_count(std::int64_t n, std::int64_t minimum, const char* name) {
  if (n < minimum) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "' is " +
                                                std::to_string(n) + ", must be at least " +
                                                std::to_string(minimum));
  }
  if (n > max_count) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "' is " + std::to_string(n) +
                                                ", more entries than any array can hold (at most " +
                                                std::to_string(max_count) + ")");
  }
}

void require_capacity(std::int64_t n, const char* name) {
  if (n < 0) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT,
                std::string("argument '") + name + "' is " + std::to_string(n) + ", must be at least 0");
  }
}

namespace {

// "1e+154" for a magnitude in a message.
std::string magnitude_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", std::abs(x));
  return text;
}

std::string beyond_range(double x) {
  return " has a coordinate of magnitude " + magnitude_text(x) + ", " + coordinate_range_reason(x);
}

}  // namespace

Vec2 read_point(const double* xy, const char* name) {
  require_pointer(xy, name);
  if (!std::isfinite(xy[0]) || !std::isfinite(xy[1])) {
    throw Error(VOF_ERROR_NOT_FINITE, std::string("argument '") + name + "' has a NaN or infinite coordinate");
  }
  for (int c = 0; c < 2; ++c) {
    if (!within_coordinate_range(xy[c])) throw Error(VOF_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "'" + beyond_range(xy[c]));
  }
  return {xy[0], xy[1]};
}

void throw_out_of_range_vertex(std::int64_t n, const double* xy, const char* name) {
  for (std::int64_t i = 0; i < 2 * n; ++i) {
    if (!within_coordinate_range(xy[i])) {
      throw Error(VOF_ERROR_INVALID_ARGUMENT,
                  std::string("argument '") + name + "': vertex " + std::to_string(i / 2) + beyond_range(xy[i]));
    }
  }
  throw Error(VOF_ERROR_INTERNAL, std::string("argument '") + name + "': range check disagrees");
}

void throw_not_finite_vertex(std::int64_t n, const double* xy, const char* name) {
  for (std::int64_t i = 0; i < n; ++i) {
    if (!std::isfinite(xy[2 * i]) || !std::isfinite(xy[2 * i + 1])) {
      throw Error(VOF_ERROR_NOT_FINITE, std::string("argument '") + name + "': vertex " + std::to_string(i) +
                                            " has a NaN or infinite coordinate");
    }
  }
  throw Error(VOF_ERROR_INTERNAL, std::string("argument '") + name + "': finiteness check disagrees");
}

std::vector<Vec2> read_points(std::int64_t n, const double* xy, const char* name) {
  std::vector<Vec2> points(static_cast<std::size_t>(n));
  read_points_into(n, xy, name, points.data());
  return points;
}

}  // namespace vof::capi

extern "C" const char* vof_last_error_message(void) {
  return vof::capi::last_error_message_text();
}
