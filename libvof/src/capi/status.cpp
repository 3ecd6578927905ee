// Status strings, last-error message and version queries of the C API.
#include "capi/guard.hpp"
#include "vof/vof.h"

extern "C" {

const char* vof_status_string(vof_status status) {
  switch (status) {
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
