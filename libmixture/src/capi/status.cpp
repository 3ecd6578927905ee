// Status strings and version queries of the libmixture C API.
#include <cstring>
#include <type_traits>

#include "mixture/mixture.h"

extern "C" {

const char* mixture_status_string(mixture_status status) {
  // A C caller may pass any int: read the bits, not the enumeration (a
  // load of an enum outside its enumerators is undefined behaviour in C++).
  std::underlying_type_t<mixture_status> code;
  std::memcpy(&code, &status, sizeof code);
  switch (code) {
#define MIXTURE_STATUS_CASE_(name, value, text) \
  case name:                                    \
    return text;
    MIXTURE_STATUS_LIST(MIXTURE_STATUS_CASE_)
#undef MIXTURE_STATUS_CASE_
    default:
      return "unknown status code";
  }
}

uint32_t mixture_version_number(void) { return MIXTURE_VERSION_NUMBER; }

const char* mixture_version_string(void) { return MIXTURE_VERSION_STRING; }

}  // extern "C"
