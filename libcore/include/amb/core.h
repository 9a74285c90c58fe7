/* core.h: version, status codes, alignment and the image views shared by every libcore module. */
#ifndef AMB_CORE_H
#define AMB_CORE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- version -------------------------------------------------------------------------------- */

#define AMB_VERSION_MAJOR 0
#define AMB_VERSION_MINOR 1
#define AMB_VERSION_PATCH 0

/* The library's version as (major << 16) | (minor << 8) | patch; compare with AMB_VERSION_* to detect a
 * header and a library that do not belong together. */
uint32_t amb_version(void);
/* The same version as "major.minor.patch". */
const char *amb_version_string(void);

/* ---- status codes --------------------------------------------------------------------------- */

typedef enum amb_status {
    AMB_OK = 0,
    AMB_E_INVALID_ARGUMENT = -1, /* a null pointer, an out-of-range parameter, a malformed config */
    AMB_E_CAPACITY = -2,         /* the input needs more room than the configuration provides */
    AMB_E_MEMORY_TOO_SMALL = -3, /* the memory handed to an init is smaller than bytes_required */
    AMB_E_MISALIGNED = -4,       /* the memory handed to an init is not AMB_ALIGNMENT-aligned */
    AMB_E_NOT_CONVERGED = -5,    /* an iterative method stopped at its iteration limit */
    AMB_E_LOST = -6,             /* a tracker lost its target */
    AMB_E_STATE = -7             /* the call is not valid in the component's current state */
} amb_status;

/* The name of a status code, e.g. "AMB_E_CAPACITY"; "AMB_E_UNKNOWN" for a value not listed above. */
const char *amb_status_name(int status);

/* Memory handed to an init must be aligned to this many bytes (a cache line, enough for AVX-512). */
#define AMB_ALIGNMENT 64

/* Longest error text a handle keeps, including the terminating zero. */
#define AMB_ERROR_TEXT_BYTES 160

/* ---- images and intrinsics (views of caller memory, never owned) ----------------------------- */

typedef struct amb_intrinsics {
    double fx, fy; /* focal lengths in pixels */
    double cx, cy; /* principal point in pixels; the centre of pixel (0, 0) is (0, 0) */
    int32_t width, height;
} amb_intrinsics;

typedef struct amb_depth_image {
    const uint16_t *depth_mm; /* row-major, 0 = no reading */
    int32_t width, height;
    int32_t stride; /* elements (not bytes) between the starts of two rows */
} amb_depth_image;

#ifdef __cplusplus
}
#endif

#endif /* AMB_CORE_H */
