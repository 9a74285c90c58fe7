/*
 * optim.h: the optimisers the models need, in fixed memory.
 *
 * DIRECT-L (Gablonsky and Kelley 2001), the locally biased form of DIRECT (Jones et al. 1993), minimises
 * a function over a box without derivatives. The box is scaled to the unit cube; DIRECT keeps a set of
 * hyper-rectangles, each with the function's value at its centre. Every iteration picks the
 * "potentially optimal" rectangles: those on the lower right convex hull of the points (size, value),
 * where the size of a rectangle is half its longest side (Gablonsky's measure) and, being DIRECT-L, only
 * one rectangle (the oldest) of each size with the same value is taken. A picked rectangle is trisected
 * along every one of its longest sides, in increasing order of the best value sampled one third of a
 * side away along that side, so that the best samples end in the largest rectangles. The box tracker
 * (Sec. 6.4.2.3) searches its interframe motion with it; the thesis used NLopt's DIRECT-L.
 *
 * Every rectangle needs room in the handle, so the search is bounded by max_rectangles as well as by
 * the evaluations it may spend: a division that would need more rectangles than are left stops the
 * search with AMB_E_CAPACITY and the best point found so far.
 */
#ifndef AMB_OPTIM_H
#define AMB_OPTIM_H

#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The function to minimise: x holds dimensions values inside the box; user is the caller's pointer. A
 * value that is not finite is refused (the search stops with AMB_E_INVALID_ARGUMENT). */
typedef double (*amb_objective)(const double *x, int32_t dimensions, void *user);

/* ---- DIRECT-L ------------------------------------------------------------------------------ */

/* The most dimensions a DIRECT-L handle can be configured for. */
#define AMB_DIRECT_MAX_DIMENSIONS 32

/* Room for the rectangles of searches of up to max_dimensions dimensions. */
typedef struct amb_direct amb_direct;

typedef struct amb_direct_config {
    int32_t max_dimensions; /* 1 .. AMB_DIRECT_MAX_DIMENSIONS */
    int32_t max_rectangles; /* capacity: every evaluation but the first makes one rectangle */
} amb_direct_config;

/* When a search stops. The first criterion met ends it. */
typedef struct amb_direct_options {
    int32_t max_evaluations; /* > 0: the search stops after this many evaluations */
    double stop_value;       /* the search stops as soon as a value <= stop_value is found (-INFINITY: off) */
    double min_side;         /* the search stops after an iteration that leaves the rectangle of the best
                                value with all its sides <= min_side (a fraction of the box's side, in
                                [0, 1); 0: off): the best point is then known to that resolution */
    double epsilon;          /* Jones's epsilon: a rectangle is potentially optimal only if it may improve
                                on the best value by epsilon |best| (>= 0; NLopt's DIRECT-L uses 0, Jones
                                et al. 1e-4) */
} amb_direct_options;

typedef enum amb_direct_stop {
    AMB_DIRECT_STOPPED_EVALUATIONS = 0, /* max_evaluations spent */
    AMB_DIRECT_STOPPED_VALUE = 1,       /* a value <= stop_value found */
    AMB_DIRECT_STOPPED_SIDE = 2,        /* the best value's rectangle is smaller than min_side, or every
                                           rectangle is as small as DIRECT can make it */
    AMB_DIRECT_STOPPED_CAPACITY = 3     /* no room for the next division (the call returns AMB_E_CAPACITY) */
} amb_direct_stop;

typedef struct amb_direct_result {
    double best_value;   /* the smallest value found */
    int32_t evaluations; /* function evaluations made */
    int32_t iterations;  /* iterations (rounds of division) begun */
    int32_t rectangles;  /* rectangles at the end */
    int32_t stopped_by;  /* an amb_direct_stop */
} amb_direct_result;

/* AMB_OK when the configuration is usable; otherwise a status and, in text (if not NULL), what is wrong. */
int amb_direct_check_config(const amb_direct_config *config, char *text, size_t text_bytes);
/* Bytes of memory the component needs; 0 for a configuration that amb_direct_check_config refuses. */
size_t amb_direct_bytes_required(const amb_direct_config *config);
/* Lays the component out in memory (AMB_ALIGNMENT-aligned, at least bytes_required long). */
int amb_direct_init(void *memory, size_t bytes, const amb_direct_config *config, amb_direct **out);
const char *amb_direct_last_error(const amb_direct *direct);

/* Minimises objective over the box lower[i] <= x[i] <= upper[i] (lower < upper, finite) of dimensions
 * dimensions (at most max_dimensions). x_best (dimensions values) receives the best point found and
 * result what the search did. AMB_E_CAPACITY (stopped_by AMB_DIRECT_STOPPED_CAPACITY) still fills both
 * with the best point found before the rectangles ran out; AMB_E_INVALID_ARGUMENT does so when the
 * objective returned a value that is not finite, and leaves them alone for bad arguments. */
int amb_direct_minimise(amb_direct *direct, amb_objective objective, void *user, int32_t dimensions,
                        const double *lower, const double *upper, const amb_direct_options *options,
                        double *x_best, amb_direct_result *result);

#ifdef __cplusplus
}
#endif

#endif /* AMB_OPTIM_H */
