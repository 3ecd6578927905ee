/*
 * mixture.h -- the stable C API of libmixture: three-scale mixture rules and
 * constitutive models of bulk solid, bulk fluid, saturated granular material
 * and void (Aubram, Savidis & Rackwitz 2015, Sect. 3-4).
 *
 * Version 0.1 is the skeleton of the API: status codes, messages and
 * versions. Material handles and the element-mixture call come in 0.2.
 *
 * CONVENTIONS (as in libvof's vof.h)
 *  - Every function returns a mixture_status; MIXTURE_SUCCESS (0) is success.
 *  - No function aborts, throws, prints, or keeps global mutable state.
 *  - SI units throughout.
 */
#ifndef MIXTURE_MIXTURE_H
#define MIXTURE_MIXTURE_H

#include <stdint.h>

#include "mixture/mixture_export.h"
#include "mixture/mixture_version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. Values are pinned: they are never renumbered or reused. */
#define MIXTURE_STATUS_LIST(X)                                                \
  X(MIXTURE_SUCCESS, 0, "success")                                            \
  X(MIXTURE_ERROR_NULL_POINTER, 1, "a required pointer argument is NULL")    \
  X(MIXTURE_ERROR_INVALID_ARGUMENT, 2,                                        \
    "an argument is outside its documented range")                            \
  X(MIXTURE_ERROR_NOT_FINITE, 3, "an input value is NaN or infinite")        \
  X(MIXTURE_ERROR_INVALID_PARAMETER, 4,                                       \
    "a material parameter is missing, unknown or out of range")               \
  X(MIXTURE_ERROR_NOT_CONVERGED, 5,                                           \
    "a constitutive integration did not converge")                            \
  X(MIXTURE_ERROR_OUT_OF_MEMORY, 6, "memory allocation failed")              \
  X(MIXTURE_ERROR_INTERNAL, 7, "internal error in libmixture (please report it)")

/** @brief Status returned by every libmixture function (int-sized). */
typedef enum mixture_status {
#define MIXTURE_STATUS_ENUMERATOR_(name, value, text) name = value,
  MIXTURE_STATUS_LIST(MIXTURE_STATUS_ENUMERATOR_)
#undef MIXTURE_STATUS_ENUMERATOR_
  MIXTURE_STATUS_FORCE_INT32_ = 0x7fffffff
} mixture_status;

/** @brief Static, never-NULL description of a status code. */
MIXTURE_API const char *mixture_status_string(mixture_status status);

/** @brief Run-time version, encoded as MIXTURE_VERSION_NUMBER is. */
MIXTURE_API uint32_t mixture_version_number(void);
/** @brief Run-time version as "MAJOR.MINOR.PATCH" (static text). */
MIXTURE_API const char *mixture_version_string(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* MIXTURE_MIXTURE_H */
