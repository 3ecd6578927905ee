// Status strings, last-error message and version queries of the C API.
#include "capi/guard.hpp"
#include "vof/vof.h"

extern "C" {

// A C caller may pass any int as the status (see capi::enum_value).
const char* vof_status_string(vof_status status) {
  switch (vof::capi::enum_value(status)) {
#define VOF_STATUS_CASE_(name, value, text) \
  case name:                                \
    return text;
    VOF_STATUS_LIST(VOF_STATUS_CASE_)
#undef VOF_STATUS_CASE_
    default:
      return "unknown status code";
  }
}

uint32_t vof_version_number(void) { return VOF_VERSION_NUMBER; }

const char* vof_version_string(void) { return VOF_VERSION_STRING; }

}  // extern "C"
