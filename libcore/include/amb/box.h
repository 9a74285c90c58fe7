/*
 * box.h: articulated models of flat-pack cardboard boxes and their edge + colour tracker (Sec. 6.4).
 *
 * The model (Sec. 6.4.1). A box is its outline: an ordered contour of N edge points e_i in the plane z = 0
 * of the box frame, clockwise about +z seen from above (from +z), centred on their mean, each with a unit
 * normal pointing out of the box. A hinge is an ordered pair of edge points (e_j, e_k), j < k, whose
 * segment lies inside the outline; hinges do not cross. The L hinges cut the box into L + 1 faces: face 0,
 * the root, holds the contour around e_N -> e_1 and its frame is the box frame; face h + 1 is the part cut
 * off by hinge h on the side of e_j, e_j+1, ..., e_k, with its frame at e_j, x along the hinge towards
 * e_k and z parallel to the root's z. A face's transform follows from the hinge angles: the faces form a
 * tree (a hinge nested inside another hangs from that one's face) and a face turns by its hinge angle
 * about its frame's x axis relative to its parent, so a positive angle lifts it towards +z. Edge points
 * on a hinge belong to the face on the parent's side (they stay on the hinge line either way).
 *
 * The state (Eq. 6.1) b = (E, theta): E = T_cam_box, the box frame in the camera frame, and the hinge
 * angles. The fitness (Eq. 6.5) of a state in a frame, boxfit = (1 - lambda) edgefit + lambda colourfit:
 *   - edgefit (Eq. 6.6): the edge points are projected (Eq. 6.2-6.4) with their normals; along each
 *     projected normal the nearest edge pixel within D_i (the projection of search_distance_m, 2.5 cm in
 *     the thesis, at that point) is sought, and the point scores |(1 - d_i / D_i) n'_i . o_i| with d_i the
 *     distance to it and o_i the unit image gradient there; edgefit is the mean over the V points that
 *     project into the image (a point finding no edge pixel scores 0). n'_i is the normal of the projected
 *     outline (perpendicular to the image of its tangent), the search runs along it.
 *   - colourfit (Eq. 6.7-6.9): hue-saturation histograms I of sample points inside the faces and E of
 *     points just outside the outline (exterior_sample_distance_m out along each normal) are compared with
 *     the box's histogram B by the normalised Hellinger distance d: (1 - d(B, I) + eta d(B, E)) / (1 + eta).
 *     It is 0 when no interior sample projects into the image; an empty histogram is at distance 1.
 *
 * Tracking (Eq. 6.10-6.14): from b_t, b_t+1 maximises boxfit over E_t+1 = E_t exp(sum alpha_i G_i) and
 * theta_t+1 = theta_t + dtheta, searched with DIRECT-L over a small box around (0, 0). The generators G_1..3
 * translate along and G_4..6 rotate about the box frame's x, y, z. The planar mode (Sec. 6.4.4.4) searches
 * alpha_1, alpha_2, alpha_6 (motion in the box's plane) and the angle of one hinge only.
 *
 * Initialisation (Sec. 6.4.3): with the hinge angles and the orientation roughly known, an exhaustive
 * search over x, y, z and the rotation about the camera axis on an image pyramid (each level half the
 * size of the one below), every state with fitness >= min_fitness at one level searched again around at
 * the next finer one, then one round of tracking.
 *
 * The caller prepares each frame (libcore knows no image processing library): an edge map (e.g. Canny),
 * the image gradient (e.g. Sobel) and hue-saturation bytes (OpenCV's 8-bit HSV: hue in [0, 180)).
 */
#ifndef AMB_BOX_H
#define AMB_BOX_H

#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most hinges a model may have. */
#define AMB_BOX_MAX_HINGES 16

/* ---- the model (Sec. 6.4.1) ------------------------------------------------------------------ */

typedef struct amb_box_model amb_box_model;

typedef struct amb_box_model_config {
    int32_t max_edge_points;           /* capacity of the outline */
    int32_t max_hinges;                /* 0 .. AMB_BOX_MAX_HINGES */
    int32_t max_interior_samples;      /* colour samples inside the faces: a square grid as fine as fits */
    double exterior_sample_distance_m; /* colour samples outside: this far out along each edge normal (> 0) */
} amb_box_model_config;

int amb_box_model_check_config(const amb_box_model_config *config, char *text, size_t text_bytes);
size_t amb_box_model_bytes_required(const amb_box_model_config *config);
int amb_box_model_init(void *memory, size_t bytes, const amb_box_model_config *config, amb_box_model **out);
const char *amb_box_model_last_error(const amb_box_model *model);

/* Replaces the outline with count points (x, y pairs, metres), clockwise seen from above, a simple
 * polygon with no repeated neighbours. The points are moved so that their mean is the origin; centre_xy
 * (may be NULL) receives the mean that was subtracted. Removes every hinge. On failure nothing changes. */
int amb_box_model_set_outline(amb_box_model *model, const double *points_xy, int32_t count, double centre_xy[2]);
/* Replaces the hinges with count pairs of edge-point indices (j, k), j < k. On failure nothing changes. */
int amb_box_model_set_hinges(amb_box_model *model, const int32_t *pairs, int32_t count);

int32_t amb_box_model_edge_point_count(const amb_box_model *model);
int32_t amb_box_model_hinge_count(const amb_box_model *model);
int32_t amb_box_model_interior_sample_count(const amb_box_model *model);
/* The edge points and their outward normals in the box frame, flat (all hinge angles 0): x, y pairs. */
const double *amb_box_model_edge_points(const amb_box_model *model);
const double *amb_box_model_edge_normals(const amb_box_model *model);
/* The face (0 = root, h + 1 = hinge h's) of each edge point. */
const int32_t *amb_box_model_edge_point_faces(const amb_box_model *model);
/* The hinges as (j, k) pairs. */
const int32_t *amb_box_model_hinges(const amb_box_model *model);
/* T_box_face of every face (hinge_count + 1 row-major 4x4 transforms, 16 doubles each) for the given
 * hinge angles (hinge_count radians). */
int amb_box_model_face_transforms(const amb_box_model *model, const double *hinge_angles_rad, double *T_box_faces);

/* ---- frames and states ------------------------------------------------------------------------ */

/* The images of one frame, all width x height, row-major, rows stride pixels apart. */
typedef struct amb_box_frame {
    const uint8_t *edges;          /* non-zero at an edge pixel */
    const int16_t *gradient_x;     /* the image gradient, d/du and d/dv */
    const int16_t *gradient_y;
    const uint8_t *hue_saturation; /* two bytes per pixel: hue in [0, 180), saturation in [0, 255] */
    int32_t width, height;
    int32_t stride;                /* pixels from one row to the next (hue_saturation: 2 * stride bytes) */
} amb_box_frame;

/* Eq. 6.1: b = (E, theta). */
typedef struct amb_box_state {
    double T_cam_box[16];                         /* E, row-major */
    double hinge_angles_rad[AMB_BOX_MAX_HINGES];  /* theta: the first hinge_count are used */
} amb_box_state;

/* ---- the tracker (Sec. 6.4.2-6.4.3) ------------------------------------------------------------ */

typedef struct amb_box_tracker amb_box_tracker;

typedef struct amb_box_tracker_config {
    amb_intrinsics camera;         /* the rectified camera; frames must be its size */
    int32_t hue_bins;              /* histogram bins over hue [0, 180) ... */
    int32_t saturation_bins;       /* ... and over saturation [0, 256), each 1 .. 256 */
    double search_distance_m;      /* D_i in model space (thesis: 0.025) */
    int32_t subpixel_edges;        /* beyond the thesis: 1 places each edge found across its pixel by a
                                      parabola through the gradient magnitudes along the normal, so d_i
                                      varies smoothly; 0 measures d_i to the pixel's centre */
    double lambda;                 /* Eq. 6.5: the weight of colourfit, in [0, 1] (thesis: 0.3) */
    double eta;                    /* Eq. 6.7: the weight of the exterior term, >= 0 (thesis: 1.5) */
    int32_t max_evaluations;       /* the most a tracking step may spend (room for DIRECT-L's rectangles) */
    int32_t pyramid_levels;        /* levels of the initial search, 1 .. 6 (1: full resolution only) */
    int32_t max_candidates;        /* states the initial search carries from one level to the next */
} amb_box_tracker_config;

int amb_box_tracker_check_config(const amb_box_tracker_config *config, char *text, size_t text_bytes);
size_t amb_box_tracker_bytes_required(const amb_box_tracker_config *config);
int amb_box_tracker_init(void *memory, size_t bytes, const amb_box_tracker_config *config, amb_box_tracker **out);
const char *amb_box_tracker_last_error(const amb_box_tracker *tracker);

/* The box's colour histogram B: cleared, then built from the interior samples of the model in known
 * states (the thesis marked the box by hand in sample frames). */
void amb_box_tracker_clear_colour(amb_box_tracker *tracker);
int amb_box_tracker_learn_colour(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                                 const amb_box_state *state);
/* The hue-saturation histogram B, hue_bins * saturation_bins counts (hue major). */
const double *amb_box_tracker_colour_histogram(const amb_box_tracker *tracker);

typedef struct amb_box_fitness {
    double box;                    /* Eq. 6.5 */
    double edge;                   /* Eq. 6.6 */
    double colour;                 /* Eq. 6.7 */
    int32_t edge_points_seen;      /* V: edge points projected into the image */
    int32_t interior_samples_seen; /* samples behind I and E */
    int32_t exterior_samples_seen;
} amb_box_fitness;

int amb_box_tracker_fitness(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                            const amb_box_state *state, amb_box_fitness *fitness);

typedef enum amb_box_track_mode {
    AMB_BOX_TRACK_FULL = 0,   /* alpha_1..6 and every hinge angle: 6 + L dimensions */
    AMB_BOX_TRACK_PLANAR = 1  /* alpha_1, alpha_2, alpha_6 and the angle of planar_hinge (or none) */
} amb_box_track_mode;

typedef struct amb_box_track_options {
    int32_t mode;                 /* an amb_box_track_mode */
    int32_t planar_hinge;         /* AMB_BOX_TRACK_PLANAR: the hinge searched, -1 for none */
    double max_translation_m;     /* the search box: +- this on each alpha_1..3 (> 0) */
    double max_rotation_rad;      /* +- this on each alpha_4..6 (> 0) */
    double max_hinge_change_rad;  /* +- this on each hinge angle searched (> 0) */
    int32_t max_evaluations;      /* 1 .. the config's max_evaluations; a PLANAR step ends sooner once its best
                                     state's DIRECT-L rectangle is 3^-4 of the search box on every side */
} amb_box_track_options;

typedef struct amb_box_track_result {
    amb_box_fitness fitness;      /* of the new state */
    int32_t evaluations;          /* of boxfit */
} amb_box_track_result;

/* One frame of tracking: state holds b_t on entry and b_t+1 on success (unchanged on failure). */
int amb_box_tracker_track(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                          amb_box_state *state, const amb_box_track_options *options, amb_box_track_result *result);

/* The fitness of the state one tracking step reaches from state with the search parameters x (the
 * step's objective, Eq. 6.10-6.14): x holds alpha_1..6 and the hinge changes (FULL) or alpha_1, alpha_2,
 * alpha_6 and the planar hinge's change (PLANAR), as many as the mode searches. */
int amb_box_tracker_motion_fitness(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                                   const amb_box_state *state, const amb_box_track_options *options, const double *x,
                                   int32_t dimensions, amb_box_fitness *fitness);

typedef struct amb_box_search_options {
    double half_range_xy_m;       /* the box origin is sought within +- this of the guess in camera x and y */
    double half_range_z_m;        /* ... and in depth (>= 0) */
    double half_range_rotation_rad; /* the orientation within +- this about the camera's z axis (>= 0) */
    double min_fitness;           /* c_min: states at least this fit are searched again one level finer */
    int32_t max_evaluations;      /* refuse a search that would need more than this */
} amb_box_search_options;

/* Sec. 6.4.3: state holds the guess on entry (orientation and hinge angles roughly right) and the found
 * state on success; refine is the round of tracking that ends it. AMB_E_LOST when nothing at the top of
 * the pyramid reaches min_fitness (state unchanged). result->evaluations counts the whole search. */
int amb_box_tracker_initialise(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                               amb_box_state *state, const amb_box_search_options *search,
                               const amb_box_track_options *refine, amb_box_track_result *result);

/* ---- what the fitness saw, for figures (Fig. 6.4, 6.5) ----------------------------------------- */

typedef struct amb_box_edge_match {
    int32_t visible;          /* projected into the image */
    int32_t found;            /* an edge pixel was found within search_px */
    double u, v;              /* the projected edge point */
    double normal_u, normal_v; /* its unit projected normal */
    double search_px;         /* D_i */
    double distance_px;       /* d_i: of the edge pixel's centre along the normal, signed (when found) */
    double edgel_u, edgel_v;  /* the edge pixel (when found) */
    double score;             /* the point's term of Eq. 6.6 */
} amb_box_edge_match;

/* One match per edge point (capacity >= edge point count). */
int amb_box_tracker_edge_matches(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                                 const amb_box_state *state, amb_box_edge_match *matches, int32_t capacity);
/* The projected colour samples, u, v pairs: interior ones (capacity >= interior sample count) and exterior
 * ones (capacity >= edge point count); the counts of those inside the image come back. */
int amb_box_tracker_colour_samples(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_state *state,
                                   double *interior_uv, int32_t interior_capacity, int32_t *interior_count,
                                   double *exterior_uv, int32_t exterior_capacity, int32_t *exterior_count);

#ifdef __cplusplus
}
#endif

#endif /* AMB_BOX_H */
