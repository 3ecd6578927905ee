/* A C caller may pass any int where the C API takes a vof_status: the
 * status string of a value outside the enumeration is "unknown status
 * code", without undefined behaviour in the library (UBSan in the
 * sanitizer job). */
#include <stdio.h>
#include <string.h>

#include "vof/vof.h"

static int expect(const char* got, const char* want, int code) {
  if (strcmp(got, want) == 0) return 0;
  fprintf(stderr, "vof_status_string(%d) = \"%s\", expected \"%s\"\n", code, got, want);
  return 1;
}

int main(void) {
  const int codes[] = {-1, 99, 2147483647, -2147483647 - 1};
  int failures = 0;
  for (unsigned i = 0; i < sizeof codes / sizeof codes[0]; ++i)
    failures += expect(vof_status_string((vof_status)codes[i]), "unknown status code", codes[i]);
  failures += expect(vof_status_string(VOF_SUCCESS), "success", 0);
  return failures == 0 ? 0 : 1;
}
