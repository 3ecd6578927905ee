// Status strings and version queries of the libmixture C API.
#include "mixture/mixture.h"

extern "C" {

const char* mixture_status_string(mixture_status status) {
  switch (status) {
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
