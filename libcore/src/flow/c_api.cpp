// c_api.cpp: the C entry points of the flow module, forwarding to the C++ components.
#include "amb/core/component.hpp"
#include "amb/flow/block_flow.hpp"
#include "amb/flow/template_tracker.hpp"
#include "amb/flow/wave_detector.hpp"

extern "C" {

// ---- block_flow ----

int amb_block_flow_check_config(const amb_block_flow_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::BlockFlow>(config, text, text_bytes);
}
size_t amb_block_flow_bytes_required(const amb_block_flow_config *config) {
    return amb::component_bytes_required<amb_block_flow>(config);
}
int amb_block_flow_init(void *memory, size_t bytes, const amb_block_flow_config *config, amb_block_flow **out) {
    return amb::create_component<amb_block_flow>(memory, bytes, config, out);
}
const char *amb_block_flow_last_error(const amb_block_flow *flow) { return flow ? flow->last_error() : "flow is NULL"; }

int amb_block_flow_push(amb_block_flow *flow, const amb_grey_image *frame) {
    if (!flow || !frame) return AMB_E_INVALID_ARGUMENT;
    return flow->push(*frame);
}
void amb_block_flow_restart(amb_block_flow *flow) {
    if (flow) flow->restart();
}
int amb_block_flow_has_motion(const amb_block_flow *flow) { return flow && flow->has_motion(); }
int32_t amb_block_flow_blocks_x(const amb_block_flow *flow) { return flow ? flow->blocks_x() : 0; }
int32_t amb_block_flow_blocks_y(const amb_block_flow *flow) { return flow ? flow->blocks_y() : 0; }
amb_flow_kernel amb_block_flow_kernel(const amb_block_flow *flow) { return flow ? flow->kernel() : AMB_FLOW_KERNEL_AUTO; }
const amb_block_motion *amb_block_flow_motions(const amb_block_flow *flow) { return flow ? flow->motions() : nullptr; }

// ---- wave ----

int amb_wave_check_config(const amb_wave_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::WaveDetector>(config, text, text_bytes);
}
size_t amb_wave_bytes_required(const amb_wave_config *config) { return amb::component_bytes_required<amb_wave>(config); }
int amb_wave_init(void *memory, size_t bytes, const amb_wave_config *config, amb_wave **out) {
    return amb::create_component<amb_wave>(memory, bytes, config, out);
}
const char *amb_wave_last_error(const amb_wave *wave) { return wave ? wave->last_error() : "wave is NULL"; }

void amb_wave_begin(amb_wave *wave) {
    if (wave) wave->begin();
}
int amb_wave_add_motion(amb_wave *wave, const amb_block_motion *motions, int32_t count, double time_s) {
    if (!wave) return AMB_E_INVALID_ARGUMENT;
    return wave->add_motion(motions, count, time_s);
}
int32_t amb_wave_frames(const amb_wave *wave) { return wave ? wave->frames() : 0; }
int amb_wave_detect(amb_wave *wave, const amb_wave_signal *signal, amb_wave_detection *detection) {
    if (!wave || !signal || !detection) return AMB_E_INVALID_ARGUMENT;
    return wave->detect(*signal, *detection);
}
int amb_wave_component_at(const amb_wave *wave, int32_t index, amb_wave_component *component) {
    if (!wave || !component) return AMB_E_INVALID_ARGUMENT;
    return wave->component_at(index, *component);
}
const float *amb_wave_ncc_x(const amb_wave *wave) { return wave ? wave->ncc_x() : nullptr; }
const float *amb_wave_ncc_y(const amb_wave *wave) { return wave ? wave->ncc_y() : nullptr; }
const int32_t *amb_wave_best_delay_x(const amb_wave *wave) { return wave ? wave->best_delay_x() : nullptr; }
const int32_t *amb_wave_best_delay_y(const amb_wave *wave) { return wave ? wave->best_delay_y() : nullptr; }
const int32_t *amb_wave_labels(const amb_wave *wave) { return wave ? wave->labels() : nullptr; }
int amb_wave_ncc_curve(amb_wave *wave, const amb_wave_signal *signal, int32_t block, float *ncc_x, float *ncc_y) {
    if (!wave || !signal) return AMB_E_INVALID_ARGUMENT;
    return wave->ncc_curve(*signal, block, ncc_x, ncc_y);
}

// ---- template_tracker ----

int amb_template_tracker_check_config(const amb_template_tracker_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::TemplateTracker>(config, text, text_bytes);
}
size_t amb_template_tracker_bytes_required(const amb_template_tracker_config *config) {
    return amb::component_bytes_required<amb_template_tracker>(config);
}
int amb_template_tracker_init(void *memory, size_t bytes, const amb_template_tracker_config *config,
                              amb_template_tracker **out) {
    return amb::create_component<amb_template_tracker>(memory, bytes, config, out);
}
const char *amb_template_tracker_last_error(const amb_template_tracker *tracker) {
    return tracker ? tracker->last_error() : "tracker is NULL";
}
int amb_template_tracker_set(amb_template_tracker *tracker, const amb_grey_image *image, amb_pixel_box box,
                             const uint8_t *mask, int32_t mask_stride) {
    if (!tracker || !image) return AMB_E_INVALID_ARGUMENT;
    return tracker->set(*image, box, mask, mask_stride);
}
int amb_template_tracker_find(amb_template_tracker *tracker, const amb_grey_image *image, int32_t guess_x,
                              int32_t guess_y, amb_template_match *match) {
    if (!tracker || !image || !match) return AMB_E_INVALID_ARGUMENT;
    return tracker->find(*image, guess_x, guess_y, *match);
}

}  // extern "C"
