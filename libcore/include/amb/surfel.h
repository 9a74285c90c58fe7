/* surfel.h: the surfel model of the hand (Sec. 4.2.3.2).
 *
 * A surfel model is a fixed-capacity set of oriented discs, each with a position, a normal, a radius, a
 * colour and a confirmation count, held in the model's own frame. The first cloud becomes the model, one
 * surfel per point with the radius of Eq. 4.8 (a disc that covers one pixel where it was seen). Each later
 * cloud, once aligned (T_cam_model from ICP), is merged: model surfels are matched to the cloud's points by
 * projection (Sec. 4.2.3.1) and, with d = depth(surfel) - depth(point) in the camera frame,
 *   d < -d_max  the point is far behind the surfel: the surfel was wrong and is replaced by the point;
 *   d > +d_max  the point is far in front (an occluder, perhaps): nothing is done;
 *   |d| <= d_max the point observes the surfel again: position and normal become the running averages,
 *               the radius the smaller of the two, the colour the point's when its normal is closer to the
 *               camera axis than any view before, and the confirmation count grows by one;
 * and every point matched by no surfel adds a new surfel. Points without a normal are not used.
 *
 * Beyond the thesis (as ElasticFusion's fusion does): with max_normal_angle_rad set, a point within d_max
 * of its surfel whose normal is turned further than that from the surfel's is another surface (the side of
 * a finger seen at a grazing angle beside its front) and adds a new surfel instead of being averaged in.
 *
 * Beyond the thesis (as in Weise et al. 2009 and ElasticFusion): surfels that are not confirmed often enough
 * soon after their creation can be removed, which thins the duplicates that appear where new views do not
 * land exactly on old surfels. confirm_count = 0 keeps every surfel (the thesis).
 */
#ifndef AMB_SURFEL_H
#define AMB_SURFEL_H

#include "amb/cloud.h"
#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct amb_surfel_model amb_surfel_model;

typedef struct amb_surfel_model_config {
    int32_t capacity;       /* surfels; a merge that would need more is AMB_E_CAPACITY */
    int32_t max_points;     /* the largest cloud it merges */
    amb_intrinsics camera;  /* the clouds' camera */
    double d_max_m;         /* the depth threshold of the merge rules (the thesis: 0.01) */
    int32_t confirm_count;  /* a surfel confirmed fewer times than this (counting its creation) ... */
    int32_t confirm_merges; /* ... this many merges after its creation is removed (confirm_count 0: never) */
    double max_normal_angle_rad; /* a point's normal further from its surfel's is a new surfel (0: never, the thesis) */
} amb_surfel_model_config;

/* What one merge did. */
typedef struct amb_surfel_merge_stats {
    int32_t added;    /* points matched by no surfel, now new surfels */
    int32_t replaced; /* surfels far in front of their point, replaced by it */
    int32_t averaged; /* surfels observed again */
    int32_t ignored;  /* points far in front of their surfel */
    int32_t removed;  /* surfels removed as unconfirmed */
} amb_surfel_merge_stats;

int amb_surfel_model_check_config(const amb_surfel_model_config *config, char *text, size_t text_bytes);
size_t amb_surfel_model_bytes_required(const amb_surfel_model_config *config);
int amb_surfel_model_init(void *memory, size_t bytes, const amb_surfel_model_config *config, amb_surfel_model **out);
const char *amb_surfel_model_last_error(const amb_surfel_model *model);

/* Empties the model and makes a surfel of every point of cloud that has a normal (Eq. 4.8); T_cam_model
 * (row-major) places the model's frame in the camera frame of this cloud. stats may be NULL. */
int amb_surfel_model_start(amb_surfel_model *model, const amb_cloud *cloud, const double T_cam_model[16],
                           amb_surfel_merge_stats *stats);
/* Merges an aligned cloud by the rules above. On AMB_E_CAPACITY the model is unchanged. stats may be NULL. */
int amb_surfel_model_merge(amb_surfel_model *model, const amb_cloud *cloud, const double T_cam_model[16],
                           amb_surfel_merge_stats *stats);
/* Surfels that stay behind while the hand moves (a wrist cover, a housing, the background in the hand's box),
 * in two steps. Each surfel has a place in the camera frame: where it was seen when it was made, or where
 * mark_places last put it (the model at T_cam_model, e.g. before a joint between the hand and a wrist cover
 * turns; the counts clear). depth is a frame in which the model is tracked at T_cam_now: observe counts, per
 * surfel facing the camera at its place and now, the frame as showing it stayed (a surface within
 * tolerance_m of its depth at its place, none within 2 tolerance_m where the model now puts it) or followed
 * (the reverse). remove then removes the surfels with at least 2 frames showing they stayed and more than
 * twice as many as showing they followed, and clears the counts; removed (may be NULL): how many went. */
int amb_surfel_model_mark_places(amb_surfel_model *model, const double T_cam_model[16]);
int amb_surfel_model_observe_left_behind(amb_surfel_model *model, const amb_depth_image *depth, const double T_cam_now[16],
                                         double tolerance_m);
int amb_surfel_model_remove_left_behind(amb_surfel_model *model, int32_t *removed);
/* Replaces the model with count surfels given as arrays (e.g. read from a file); colours and
 * confirmations may be NULL (zero colour, one confirmation). Normals must be unit vectors. The surfels' places
 * are where the identity pose puts them (see mark_places). */
int amb_surfel_model_set(amb_surfel_model *model, int32_t count, const float *positions, const float *normals,
                         const float *radii, const uint8_t *colours, const int32_t *confirmations);

int32_t amb_surfel_model_count(const amb_surfel_model *model);
/* The surfels as parallel arrays in the model's frame, amb_surfel_model_count() long; valid for the life of
 * the handle, changed by start, merge and set. */
const float *amb_surfel_model_positions(const amb_surfel_model *model); /* x y z, metres */
const float *amb_surfel_model_normals(const amb_surfel_model *model);   /* x y z, unit */
const float *amb_surfel_model_radii(const amb_surfel_model *model);     /* metres */
const uint8_t *amb_surfel_model_colours(const amb_surfel_model *model); /* r g b */
const int32_t *amb_surfel_model_confirmations(const amb_surfel_model *model);
/* Positions and normals as one view, what amb_icp_align aligns. */
amb_oriented_points amb_surfel_model_points(const amb_surfel_model *model);

#ifdef __cplusplus
}
#endif

#endif /* AMB_SURFEL_H */
