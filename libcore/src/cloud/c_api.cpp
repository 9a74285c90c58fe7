// c_api.cpp: the C entry points of the cloud module, forwarding to amb::DepthCloud.
#include "amb/cloud/depth_cloud.hpp"
#include "amb/core/component.hpp"

extern "C" {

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

int amb_cloud_from_depth(amb_cloud *cloud, const amb_depth_image *depth) {
    if (!cloud || !depth) return AMB_E_INVALID_ARGUMENT;
    return cloud->from_depth(*depth);
}

int32_t amb_cloud_size(const amb_cloud *cloud) { return cloud ? cloud->size() : 0; }
const float *amb_cloud_points(const amb_cloud *cloud) { return cloud ? cloud->points() : nullptr; }
const int32_t *amb_cloud_pixels(const amb_cloud *cloud) { return cloud ? cloud->pixels() : nullptr; }

}  // extern "C"
