// c_api.cpp: the C entry points of the surfel module.
#include "amb/core/component.hpp"
#include "amb/surfel/surfel_model.hpp"

extern "C" {

int amb_surfel_model_check_config(const amb_surfel_model_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::SurfelModel>(config, text, text_bytes);
}

size_t amb_surfel_model_bytes_required(const amb_surfel_model_config *config) {
    return amb::component_bytes_required<amb_surfel_model>(config);
}

int amb_surfel_model_init(void *memory, size_t bytes, const amb_surfel_model_config *config, amb_surfel_model **out) {
    return amb::create_component<amb_surfel_model>(memory, bytes, config, out);
}

const char *amb_surfel_model_last_error(const amb_surfel_model *model) {
    return model ? model->last_error() : "surfel model is NULL";
}

int amb_surfel_model_start(amb_surfel_model *model, const amb_cloud *cloud, const double T_cam_model[16],
                           amb_surfel_merge_stats *stats) {
    if (!model || !cloud || !T_cam_model) return AMB_E_INVALID_ARGUMENT;
    amb_surfel_merge_stats local;
    return model->start(*cloud, amb::transform_from_row_major(T_cam_model), stats ? *stats : local);
}

int amb_surfel_model_merge(amb_surfel_model *model, const amb_cloud *cloud, const double T_cam_model[16],
                           amb_surfel_merge_stats *stats) {
    if (!model || !cloud || !T_cam_model) return AMB_E_INVALID_ARGUMENT;
    amb_surfel_merge_stats local;
    return model->merge(*cloud, amb::transform_from_row_major(T_cam_model), stats ? *stats : local);
}

int amb_surfel_model_mark_places(amb_surfel_model *model, const double T_cam_model[16]) {
    if (!model || !T_cam_model) return AMB_E_INVALID_ARGUMENT;
    return model->mark_places(amb::transform_from_row_major(T_cam_model));
}

int amb_surfel_model_observe_left_behind(amb_surfel_model *model, const amb_depth_image *depth, const double T_cam_now[16],
                                         double tolerance_m) {
    if (!model || !depth || !depth->depth_mm || !T_cam_now) return AMB_E_INVALID_ARGUMENT;
    return model->observe_left_behind(*depth, amb::transform_from_row_major(T_cam_now), tolerance_m);
}

int amb_surfel_model_remove_left_behind(amb_surfel_model *model, int32_t *removed) {
    if (!model) return AMB_E_INVALID_ARGUMENT;
    const int32_t count = model->remove_left_behind();
    if (removed) *removed = count;
    return AMB_OK;
}

int amb_surfel_model_set(amb_surfel_model *model, int32_t count, const float *positions, const float *normals,
                         const float *radii, const uint8_t *colours, const int32_t *confirmations) {
    if (!model) return AMB_E_INVALID_ARGUMENT;
    return model->set(count, positions, normals, radii, colours, confirmations);
}

int32_t amb_surfel_model_count(const amb_surfel_model *model) { return model ? model->count() : 0; }
const float *amb_surfel_model_positions(const amb_surfel_model *model) { return model ? model->positions() : nullptr; }
const float *amb_surfel_model_normals(const amb_surfel_model *model) { return model ? model->normals() : nullptr; }
const float *amb_surfel_model_radii(const amb_surfel_model *model) { return model ? model->radii() : nullptr; }
const uint8_t *amb_surfel_model_colours(const amb_surfel_model *model) { return model ? model->colours() : nullptr; }
const int32_t *amb_surfel_model_confirmations(const amb_surfel_model *model) {
    return model ? model->confirmations() : nullptr;
}
amb_oriented_points amb_surfel_model_points(const amb_surfel_model *model) {
    return model ? model->points() : amb_oriented_points{nullptr, nullptr, 0};
}

}  // extern "C"
