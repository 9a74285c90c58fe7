/* cloud.h: depth image to point cloud (Sec. 4.2.3). */
#ifndef AMB_CLOUD_H
#define AMB_CLOUD_H

#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- cloud: depth image to a point cloud (Sec. 4.2.3) ---------------------------------------- */

/* A back-projector with room for a fixed number of points. */
typedef struct amb_cloud amb_cloud;

typedef struct amb_cloud_config {
    int32_t max_points;     /* capacity; a frame with more valid pixels than this is AMB_E_CAPACITY */
    amb_intrinsics camera;  /* the depth camera */
    double min_depth_m;     /* readings nearer than this are ignored (the Kinect: 0.4 m) */
    double max_depth_m;     /* readings farther than this are ignored (the Kinect: 4.0 m) */
} amb_cloud_config;

/* AMB_OK when the configuration is usable; otherwise a status and, in text (if not NULL), what is wrong. */
int amb_cloud_check_config(const amb_cloud_config *config, char *text, size_t text_bytes);
/* Bytes of memory the component needs; 0 for a configuration that amb_cloud_check_config refuses. */
size_t amb_cloud_bytes_required(const amb_cloud_config *config);
/* Lays the component out in memory (AMB_ALIGNMENT-aligned, at least bytes_required long). */
int amb_cloud_init(void *memory, size_t bytes, const amb_cloud_config *config, amb_cloud **out);
const char *amb_cloud_last_error(const amb_cloud *cloud);

/* Back-projects every valid pixel: p = ((u - cx) z / fx, (v - cy) z / fy, z). On AMB_E_CAPACITY the
 * previous cloud is kept. */
int amb_cloud_from_depth(amb_cloud *cloud, const amb_depth_image *depth);
/* Number of points of the last successful amb_cloud_from_depth. */
int32_t amb_cloud_size(const amb_cloud *cloud);
/* The points as x, y, z triples (metres, camera frame), amb_cloud_size() of them. The pointer stays valid
 * for the life of the handle; its contents change with the next amb_cloud_from_depth. */
const float *amb_cloud_points(const amb_cloud *cloud);
/* The pixel index (v * width + u) each point came from. */
const int32_t *amb_cloud_pixels(const amb_cloud *cloud);

#ifdef __cplusplus
}
#endif

#endif /* AMB_CLOUD_H */
