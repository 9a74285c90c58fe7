// c_api.cpp: the C entry points of the cloud module, forwarding to amb::DepthCloud and the box functions.
#include "amb/cloud/cloud_box.hpp"
#include "amb/cloud/depth_cloud.hpp"
#include "amb/core/component.hpp"

extern "C" {

int amb_cloud_box_from_rect(const amb_intrinsics *camera, const amb_pixel_rect *rect, double near_depth_m,
                            amb_cloud_box *box) {
    if (!camera || !rect || !box) return AMB_E_INVALID_ARGUMENT;
    return amb::box_from_rect(*camera, *rect, near_depth_m, *box);
}

int amb_cloud_check_config(const amb_cloud_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::DepthCloud>(config, text, text_bytes);
}

size_t amb_cloud_bytes_required(const amb_cloud_config *config) {
    return amb::component_bytes_required<amb_cloud>(config);
}

int amb_cloud_init(void *memory, size_t bytes, const amb_cloud_config *config, amb_cloud **out) {
    return amb::create_component<amb_cloud>(memory, bytes, config, out);
}

const char *amb_cloud_last_error(const amb_cloud *cloud) { return cloud ? cloud->last_error() : "cloud is NULL"; }

int amb_cloud_from_frame(amb_cloud *cloud, const amb_depth_image *depth, const amb_rgb_image *rgb,
                         const amb_cloud_box *box) {
    if (!cloud || !depth) return AMB_E_INVALID_ARGUMENT;
    return cloud->from_frame(*depth, rgb, box);
}

int amb_cloud_from_depth(amb_cloud *cloud, const amb_depth_image *depth) {
    return amb_cloud_from_frame(cloud, depth, nullptr, nullptr);
}

int amb_cloud_depth_quantile(amb_cloud *cloud, const amb_depth_image *depth, const amb_pixel_rect *rect,
                             double fraction, double *depth_m) {
    if (!cloud || !depth || !rect || !depth_m) return AMB_E_INVALID_ARGUMENT;
    return cloud->depth_quantile(*depth, *rect, fraction, *depth_m);
}

int amb_cloud_keep_blocks(amb_cloud *cloud, const uint8_t *block_mask, int32_t blocks_x, int32_t blocks_y) {
    if (!cloud || !block_mask) return AMB_E_INVALID_ARGUMENT;
    return cloud->keep_blocks(block_mask, blocks_x, blocks_y);
}

int amb_cloud_drop_static(amb_cloud *cloud, const amb_depth_image *reference, const double T_ref_now[16],
                          double tolerance_m, int32_t *dropped) {
    if (!cloud || !reference || !T_ref_now) return AMB_E_INVALID_ARGUMENT;
    int32_t count = 0;
    const int status = cloud->drop_static(*reference, T_ref_now, tolerance_m, count);
    if (dropped) *dropped = count;
    return status;
}

int32_t amb_cloud_size(const amb_cloud *cloud) { return cloud ? cloud->size() : 0; }
const float *amb_cloud_points(const amb_cloud *cloud) { return cloud ? cloud->points() : nullptr; }
const float *amb_cloud_normals(const amb_cloud *cloud) { return cloud ? cloud->normals() : nullptr; }
const uint8_t *amb_cloud_colours(const amb_cloud *cloud) { return cloud ? cloud->colours() : nullptr; }
const int32_t *amb_cloud_pixels(const amb_cloud *cloud) { return cloud ? cloud->pixels() : nullptr; }
const int32_t *amb_cloud_point_at_pixel(const amb_cloud *cloud) { return cloud ? cloud->point_at_pixel() : nullptr; }
amb_oriented_points amb_cloud_oriented_points(const amb_cloud *cloud) {
    return cloud ? cloud->oriented_points() : amb_oriented_points{nullptr, nullptr, 0};
}

}  // extern "C"
