// c_api.cpp: the C entry points of the box module, forwarding to amb::BoxModel and amb::BoxTracker.
#include "amb/box/box_model.hpp"
#include "amb/box/box_tracker.hpp"
#include "amb/cloud/rigid_transform.hpp"
#include "amb/core/component.hpp"

extern "C" {

int amb_box_model_check_config(const amb_box_model_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::BoxModel>(config, text, text_bytes);
}
size_t amb_box_model_bytes_required(const amb_box_model_config *config) {
    return amb::component_bytes_required<amb_box_model>(config);
}
int amb_box_model_init(void *memory, size_t bytes, const amb_box_model_config *config, amb_box_model **out) {
    return amb::create_component<amb_box_model>(memory, bytes, config, out);
}
const char *amb_box_model_last_error(const amb_box_model *model) { return model ? model->last_error() : "model is NULL"; }

int amb_box_model_set_outline(amb_box_model *model, const double *points_xy, int32_t count, double centre_xy[2]) {
    if (!model) return AMB_E_INVALID_ARGUMENT;
    return model->set_outline(points_xy, count, centre_xy);
}
int amb_box_model_set_hinges(amb_box_model *model, const int32_t *pairs, int32_t count) {
    if (!model) return AMB_E_INVALID_ARGUMENT;
    return model->set_hinges(pairs, count);
}

int32_t amb_box_model_edge_point_count(const amb_box_model *model) { return model ? model->edge_point_count() : 0; }
int32_t amb_box_model_hinge_count(const amb_box_model *model) { return model ? model->hinge_count() : 0; }
int32_t amb_box_model_interior_sample_count(const amb_box_model *model) {
    return model ? model->interior_sample_count() : 0;
}
const double *amb_box_model_edge_points(const amb_box_model *model) { return model ? model->edge_points() : nullptr; }
const double *amb_box_model_edge_normals(const amb_box_model *model) { return model ? model->edge_normals() : nullptr; }
const int32_t *amb_box_model_edge_point_faces(const amb_box_model *model) {
    return model ? model->edge_point_faces() : nullptr;
}
const int32_t *amb_box_model_hinges(const amb_box_model *model) { return model ? model->hinges() : nullptr; }

int amb_box_model_face_transforms(const amb_box_model *model, const double *hinge_angles_rad, double *T_box_faces) {
    if (!model || !T_box_faces || (model->hinge_count() > 0 && !hinge_angles_rad)) return AMB_E_INVALID_ARGUMENT;
    Eigen::Matrix4d transforms[amb::BoxModel::kMaxFaces];
    model->face_transforms(hinge_angles_rad, transforms);
    for (int32_t f = 0; f < model->face_count(); ++f) amb::transform_to_row_major(transforms[f], T_box_faces + 16 * f);
    return AMB_OK;
}

int amb_box_tracker_check_config(const amb_box_tracker_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::BoxTracker>(config, text, text_bytes);
}
size_t amb_box_tracker_bytes_required(const amb_box_tracker_config *config) {
    return amb::component_bytes_required<amb_box_tracker>(config);
}
int amb_box_tracker_init(void *memory, size_t bytes, const amb_box_tracker_config *config, amb_box_tracker **out) {
    return amb::create_component<amb_box_tracker>(memory, bytes, config, out);
}
const char *amb_box_tracker_last_error(const amb_box_tracker *tracker) {
    return tracker ? tracker->last_error() : "tracker is NULL";
}

void amb_box_tracker_clear_colour(amb_box_tracker *tracker) {
    if (tracker) tracker->clear_colour();
}
int amb_box_tracker_learn_colour(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                                 const amb_box_state *state) {
    if (!tracker || !model || !frame || !state) return AMB_E_INVALID_ARGUMENT;
    return tracker->learn_colour(*model, *frame, *state);
}
const double *amb_box_tracker_colour_histogram(const amb_box_tracker *tracker) {
    return tracker ? tracker->colour_histogram() : nullptr;
}

int amb_box_tracker_fitness(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                            const amb_box_state *state, amb_box_fitness *fitness) {
    if (!tracker || !model || !frame || !state || !fitness) return AMB_E_INVALID_ARGUMENT;
    return tracker->fitness(*model, *frame, *state, *fitness);
}

int amb_box_tracker_track(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                          amb_box_state *state, const amb_box_track_options *options, amb_box_track_result *result) {
    if (!tracker || !model || !frame || !state || !options || !result) return AMB_E_INVALID_ARGUMENT;
    return tracker->track(*model, *frame, *state, *options, *result);
}

int amb_box_tracker_motion_fitness(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                                   const amb_box_state *state, const amb_box_track_options *options, const double *x,
                                   int32_t dimensions, amb_box_fitness *fitness) {
    if (!tracker || !model || !frame || !state || !options || !fitness) return AMB_E_INVALID_ARGUMENT;
    return tracker->motion_fitness(*model, *frame, *state, *options, x, dimensions, *fitness);
}

int amb_box_tracker_initialise(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                               amb_box_state *state, const amb_box_search_options *search,
                               const amb_box_track_options *refine, amb_box_track_result *result) {
    if (!tracker || !model || !frame || !state || !search || !refine || !result) return AMB_E_INVALID_ARGUMENT;
    return tracker->initialise(*model, *frame, *state, *search, *refine, *result);
}

int amb_box_tracker_edge_matches(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_frame *frame,
                                 const amb_box_state *state, amb_box_edge_match *matches, int32_t capacity) {
    if (!tracker || !model || !frame || !state) return AMB_E_INVALID_ARGUMENT;
    return tracker->edge_matches(*model, *frame, *state, matches, capacity);
}

int amb_box_tracker_colour_samples(amb_box_tracker *tracker, const amb_box_model *model, const amb_box_state *state,
                                   double *interior_uv, int32_t interior_capacity, int32_t *interior_count,
                                   double *exterior_uv, int32_t exterior_capacity, int32_t *exterior_count) {
    if (!tracker || !model || !state || !interior_count || !exterior_count) return AMB_E_INVALID_ARGUMENT;
    return tracker->colour_samples(*model, *state, interior_uv, interior_capacity, *interior_count, exterior_uv,
                                   exterior_capacity, *exterior_count);
}

}  // extern "C"
