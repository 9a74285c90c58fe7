/* icp.h: aligning a model with a depth frame by ICP (Sec. 4.2.3.1, Sec. 5.1.5).
 *
 * Two layers. The step functions solve one ICP step for pairs that are already matched: Eq. 5.2
 * (point-to-point, closed form) and Eq. 4.9 (point-to-plane, with the rotation linearised as in Low 2004).
 * They serve any matcher, e.g. a kd-tree for unorganised clouds.
 *
 * The projective ICP component matches by projection (Rusinkiewicz and Levoy 2001): every model point is
 * moved into the camera frame by the current estimate, kept when its normal faces the camera, projected to
 * a pixel and matched to the frame's point at that pixel; when several model points land on one pixel a
 * z-buffer lets the nearest win. That costs O(M) for M model points. Pairs too far apart or whose normals
 * disagree are outliers. Each iteration re-matches (after a step within ten times the thresholds below, it
 * keeps the matches and only re-projects them) and takes one point-to-plane step. It has converged
 * (over all model points, after an optional coarse phase on a subset) when a step turns the model by less
 * than converged_rotation_rad and moves its centroid by less than
 * converged_translation_m, or when two successive steps cancel to within those thresholds (the estimate
 * alternating between two sets of inliers); otherwise it stops at max_iterations. Too few inliers, or
 * inliers that leave a motion unconstrained, means lost.
 */
#ifndef AMB_ICP_H
#define AMB_ICP_H

#include "amb/cloud.h"
#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- one step for matched pairs --------------------------------------------------------------- */

/* Eq. 5.2: the rigid transform T minimising sum_i |T source_i - target_i|^2 over count >= 3 pairs of x, y, z
 * triples, written row-major to T_target_source. AMB_E_INVALID_ARGUMENT for fewer than 3 pairs or points
 * that are all collinear. */
int amb_icp_point_to_point_step(const float *source, const float *target, int32_t count,
                                double T_target_source[16]);

/* Eq. 4.9: the rigid transform T minimising sum_i ((T source_i - target_i) . normal_i)^2 with the rotation
 * linearised about the pairs' centroid (Low 2004), written row-major to T_target_source. One Gauss-Newton
 * step: iterate with fresh matches. AMB_E_INVALID_ARGUMENT for fewer than 6 pairs or pairs that leave a
 * motion unconstrained (e.g. all on one plane). */
int amb_icp_point_to_plane_step(const float *source, const float *target, const float *target_normals,
                                int32_t count, double T_target_source[16]);

/* ---- projective-association ICP --------------------------------------------------------------- */

typedef struct amb_icp amb_icp;

typedef struct amb_icp_config {
    int32_t max_points;           /* the largest frame it aligns with (one z-buffer entry per point) */
    amb_intrinsics camera;        /* the frames' camera */
    int32_t max_iterations;       /* iterations of match + step before giving up (e.g. 30) */
    double max_distance_m;        /* pairs farther apart than this are outliers (e.g. 0.02) */
    double max_normal_angle_rad;  /* pairs whose normals differ by more than this are outliers (e.g. 0.79) */
    double converged_rotation_rad; /* converged when a step rotates less than this ... (e.g. 1e-4) */
    double converged_translation_m; /* ... and moves the model's centroid less than this (e.g. 2e-5) */
    int32_t min_inliers;          /* lost with fewer inliers than this (at least 6) */
    double min_inlier_fraction;   /* lost when fewer than this fraction of the frame's points are inliers
                                     (0 to 1): the model no longer explains what the frame shows */
    /* Beyond the thesis (0, 0, 1 give the thesis's method; 1, 1, 4 are measured more precise and faster by
     * amb eval tracking and amb bench icp): */
    int32_t subpixel_matching;    /* 1: match a model point to the frame interpolated bilinearly at its exact
                                     projection (when the four pixels around it hold points) instead of the
                                     point of the nearest pixel */
    int32_t model_normals;        /* 1: measure the point-to-plane distance to the model point's tangent plane
                                     instead of the frame point's (whose normal is the noisier) */
    int32_t coarse_stride;        /* > 1: the first iterations match only every coarse_stride-th model point,
                                     until a step falls within 10 times the convergence thresholds; then all of
                                     them, to convergence (1: all points throughout) */
    double fine_max_distance_m;   /* > 0: once a step falls within 10 times the convergence thresholds (where
                                     the coarse phase ends), pairs farther apart than this are outliers, so
                                     that surfaces beside the model that the first gate let in (a wrist
                                     next to the hand) stop pulling once it is aligned; at most
                                     max_distance_m (0: max_distance_m throughout) */
} amb_icp_config;

typedef struct amb_icp_result {
    double T_cam_model[16]; /* row-major: the model's pose in the camera frame (the guess when lost) */
    double residual_m;      /* RMS point-to-plane distance of the inliers at the last matching */
    int32_t inliers;        /* pairs kept at the last matching (scaled by coarse_stride in the coarse phase) */
    int32_t visible;        /* model points that faced the camera and projected into the image (likewise) */
    int32_t iterations;     /* match + step rounds made */
    int32_t converged;      /* 1 when the convergence criteria were met */
    int32_t lost;           /* 1 when the frame no longer shows the model */
} amb_icp_result;

int amb_icp_check_config(const amb_icp_config *config, char *text, size_t text_bytes);
size_t amb_icp_bytes_required(const amb_icp_config *config);
int amb_icp_init(void *memory, size_t bytes, const amb_icp_config *config, amb_icp **out);
const char *amb_icp_last_error(const amb_icp *icp);

/* Aligns the model (points and normals in the model's frame) with the frame's cloud, starting from
 * T_guess (row-major T_cam_model). AMB_OK when converged; AMB_E_NOT_CONVERGED at the iteration limit (the
 * result holds the last estimate); AMB_E_LOST when too few inliers remain or the matches leave a motion
 * unconstrained (the result holds the guess). result is filled in every case but bad arguments. */
int amb_icp_align(amb_icp *icp, const amb_oriented_points *model, const amb_cloud *frame, const double T_guess[16],
                  amb_icp_result *result);

#ifdef __cplusplus
}
#endif

#endif /* AMB_ICP_H */
