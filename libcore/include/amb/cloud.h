/* cloud.h: a Kinect frame to an oriented point cloud (Sec. 4.2.3).
 *
 * Each frame goes through the steps of Sec. 4.2.3 in order:
 *   1. back-projection of every depth reading inside the depth range, p = ((u - cx) z / fx, (v - cy) z / fy, z);
 *   2. an optional 3D box that keeps only the hand (built from the 2D hand box, moved with the tracked pose);
 *   3. erosion of pixels near depth discontinuities and holes (the depth map treated as a grey image);
 *   4. a normal per point: the area-weighted average of the normals of its four neighbouring polygons
 *      of the depth map (optionally smoothed first), oriented towards the camera.
 * The cloud stays organised: every point remembers its pixel, and every pixel the point it holds, which is
 * what projective association (Sec. 4.2.3.1) needs.
 */
#ifndef AMB_CLOUD_H
#define AMB_CLOUD_H

#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- views and small types ------------------------------------------------------------------- */

/* A colour image registered to the depth image, r g b bytes per pixel. */
typedef struct amb_rgb_image {
    const uint8_t *rgb;
    int32_t width, height;
    int32_t stride; /* bytes between the starts of two rows */
} amb_rgb_image;

/* A rectangle of pixels, bounds included. */
typedef struct amb_pixel_rect {
    int32_t u_min, v_min, u_max, v_max;
} amb_pixel_rect;

/* A 3D box: the points p with |(T_cam_box^-1 p)_k| <= half_size_m[k] for k = x, y, z. */
typedef struct amb_cloud_box {
    double T_cam_box[16];  /* row-major rigid transform of the box frame into the camera frame */
    double half_size_m[3]; /* half the box's extent along each axis of its frame */
} amb_cloud_box;

/* Points with normals as parallel arrays of x, y, z triples (a surfel model is one). */
typedef struct amb_oriented_points {
    const float *positions; /* 3 * count, metres */
    const float *normals;   /* 3 * count, unit vectors */
    int32_t count;
} amb_oriented_points;

/* ---- the 3D hand box (Sec. 4.2.3) ------------------------------------------------------------ */

/* The box around the hand from its 2D box in the image: the hand's nearest surface is at near_depth_m and
 * its depth is assumed to be no larger than the diagonal of the 2D box at that depth, so the box is the
 * smallest camera-aligned box holding the part of the rectangle's viewing frustum between near_depth_m
 * and near_depth_m + diagonal. */
int amb_cloud_box_from_rect(const amb_intrinsics *camera, const amb_pixel_rect *rect, double near_depth_m,
                            amb_cloud_box *box);

/* ---- cloud: a depth frame to an oriented point cloud ----------------------------------------- */

/* Room for a fixed number of points and the per-pixel buffers of one camera. */
typedef struct amb_cloud amb_cloud;

typedef struct amb_cloud_config {
    int32_t max_points;      /* capacity; a frame with more points than this is AMB_E_CAPACITY */
    amb_intrinsics camera;   /* the depth camera */
    double min_depth_m;      /* readings nearer than this are ignored (the Kinect: 0.4 m) */
    double max_depth_m;      /* readings farther than this are ignored (the Kinect: 4.0 m) */
    double max_depth_step_m; /* neighbours whose depths differ by more belong to different surfaces; they
                                share no polygon and both are at a discontinuity (0: no discontinuities) */
    int32_t erosion_radius_px; /* a point is kept only when every pixel within this many pixels (a square)
                                  holds a reading and lies at no discontinuity (0: only the point's own
                                  pixel must be free of discontinuities) */
    int32_t normal_smoothing_px; /* beyond the thesis: before the normals are taken, the depth is averaged
                                    over the square of this radius (readings free of discontinuities only),
                                    which steadies them against the camera's noise; at most
                                    erosion_radius_px + 1 so that no average reaches across a discontinuity
                                    (0: the thesis's normals of the raw depth) */
} amb_cloud_config;

/* AMB_OK when the configuration is usable; otherwise a status and, in text (if not NULL), what is wrong. */
int amb_cloud_check_config(const amb_cloud_config *config, char *text, size_t text_bytes);
/* Bytes of memory the component needs; 0 for a configuration that amb_cloud_check_config refuses. */
size_t amb_cloud_bytes_required(const amb_cloud_config *config);
/* Lays the component out in memory (AMB_ALIGNMENT-aligned, at least bytes_required long). */
int amb_cloud_init(void *memory, size_t bytes, const amb_cloud_config *config, amb_cloud **out);
const char *amb_cloud_last_error(const amb_cloud *cloud);

/* Replaces the cloud with the points of a frame, through steps 1-4 above. rgb (registered to depth, same
 * size) and box may be NULL: no colours (all zero) and no box. On failure the previous cloud is kept. */
int amb_cloud_from_frame(amb_cloud *cloud, const amb_depth_image *depth, const amb_rgb_image *rgb,
                         const amb_cloud_box *box);
/* amb_cloud_from_frame without colour or box. */
int amb_cloud_from_depth(amb_cloud *cloud, const amb_depth_image *depth);

/* The depth (metres) below which the given fraction of the readings inside rect lie, e.g. 0.05 for the
 * nearest surface robust to a few outliers. AMB_E_INVALID_ARGUMENT when rect holds no reading. */
int amb_cloud_depth_quantile(amb_cloud *cloud, const amb_depth_image *depth, const amb_pixel_rect *rect,
                             double fraction, double *depth_m);

/* Number of points of the last successful frame. */
int32_t amb_cloud_size(const amb_cloud *cloud);
/* The points as x, y, z triples (metres, camera frame), amb_cloud_size() of them, in raster order. The
 * pointers stay valid for the life of the handle; their contents change with the next frame. */
const float *amb_cloud_points(const amb_cloud *cloud);
/* Unit normals facing the camera, x, y, z per point; (0, 0, 0) for a point with no neighbouring polygon. */
const float *amb_cloud_normals(const amb_cloud *cloud);
/* r, g, b per point (zero when the frame had no colour image). */
const uint8_t *amb_cloud_colours(const amb_cloud *cloud);
/* The pixel index (v * width + u) each point came from. */
const int32_t *amb_cloud_pixels(const amb_cloud *cloud);
/* The index of the point at pixel v * width + u, or -1 where the frame kept no point. */
const int32_t *amb_cloud_point_at_pixel(const amb_cloud *cloud);
/* The points and normals as one view (for ICP and surfel fusion). */
amb_oriented_points amb_cloud_oriented_points(const amb_cloud *cloud);

/* ---- selecting points: by the image's blocks, and what a reference frame shows static ------------ */

/* Keeps the points whose pixel lies in a set block of block_mask (blocks_x x blocks_y blocks over the
 * image, row by row, non-zero: set), e.g. the blocks that moved with the hand's wave; the rest go, the
 * order kept. AMB_E_INVALID_ARGUMENT for a mask whose blocks do not tile the image. */
int amb_cloud_keep_blocks(amb_cloud *cloud, const uint8_t *block_mask, int32_t blocks_x, int32_t blocks_y);
/* Drops the points that an earlier frame of the same camera (reference) shows staying where they are while
 * the hand moved: T_ref_now (row-major) takes a point of this cloud to where it was in the reference had it
 * moved with the hand. A point goes when the reference has a surface within tolerance_m of the point's
 * depth at its own pixel and one more than 2 tolerance_m away from where T_ref_now puts it (the rule of
 * amb_surfel_model_observe_left_behind); a point that either reading cannot tell stays. dropped (may be
 * NULL): how many went. */
int amb_cloud_drop_static(amb_cloud *cloud, const amb_depth_image *reference, const double T_ref_now[16],
                          double tolerance_m, int32_t *dropped);

#ifdef __cplusplus
}
#endif

#endif /* AMB_CLOUD_H */
