// c_api.cpp: the C entry points of the kinematics module, forwarding to amb::kin.
#include <cmath>

#include "amb/core/component.hpp"
#include "amb/kinematics/axis_fit.hpp"
#include "amb/kinematics/chain.hpp"
#include "amb/kinematics/screw.hpp"

using amb::ErrorText;
using namespace amb::kin;

namespace {

int report(int status, const ErrorText &why, char *text, size_t text_bytes) {
    why.copy_to(text, text_bytes);
    return status;
}

}  // namespace

extern "C" {

/* ---- screws ---- */

int amb_screw_to_transform(const amb_screw *screw, double transform[16], char *why_text, size_t why_bytes) {
    ErrorText why;
    if (!screw || !transform)
        return report(why.fail(AMB_E_INVALID_ARGUMENT, "screw or transform is NULL"), why, why_text, why_bytes);
    if (check_unit(load_vec3(screw->direction), "screw direction", why) != AMB_OK)
        return report(AMB_E_INVALID_ARGUMENT, why, why_text, why_bytes);
    if (!load_vec3(screw->point).allFinite() || !std::isfinite(screw->angle_rad) ||
        !std::isfinite(screw->displacement_m))
        return report(why.fail(AMB_E_INVALID_ARGUMENT, "screw point, angle or displacement is not finite"), why,
                      why_text, why_bytes);
    transform_to_row_major(screw_transform(load_vec3(screw->direction), load_vec3(screw->point), screw->angle_rad,
                                    screw->displacement_m),
                    transform);
    return report(AMB_OK, why, why_text, why_bytes);
}

int amb_screw_from_transform(const double transform[16], const double reference_point[3], double min_angle_rad,
                             amb_screw *screw, char *why_text, size_t why_bytes) {
    ErrorText why;
    if (!transform || !screw)
        return report(why.fail(AMB_E_INVALID_ARGUMENT, "transform or screw is NULL"), why, why_text, why_bytes);
    if (!(min_angle_rad >= 0.0) || !std::isfinite(min_angle_rad))
        return report(why.fail(AMB_E_INVALID_ARGUMENT, "min_angle_rad %g must be finite and >= 0", min_angle_rad), why,
                      why_text, why_bytes);
    const Mat4 t = transform_from_row_major(transform);
    if (check_rigid(t, "transform", why) != AMB_OK) return report(AMB_E_INVALID_ARGUMENT, why, why_text, why_bytes);
    const Vec3 reference = reference_point ? load_vec3(reference_point) : Vec3::Zero();
    if (!reference.allFinite())
        return report(why.fail(AMB_E_INVALID_ARGUMENT, "reference_point is not finite"), why, why_text, why_bytes);
    Screw s;
    if (const int status = decompose_screw(t, reference, min_angle_rad, s, why); status != AMB_OK)
        return report(status, why, why_text, why_bytes);
    screw->kind = s.kind;
    store_vec3(s.direction, screw->direction);
    store_vec3(s.point, screw->point);
    screw->angle_rad = s.angle_rad;
    screw->displacement_m = s.displacement_m;
    return report(AMB_OK, why, why_text, why_bytes);
}

/* ---- axis fit ---- */

int amb_axis_fit_check_config(const amb_axis_fit_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<AxisFit>(config, text, text_bytes);
}

size_t amb_axis_fit_bytes_required(const amb_axis_fit_config *config) {
    return amb::component_bytes_required<amb_axis_fit>(config);
}

int amb_axis_fit_init(void *memory, size_t bytes, const amb_axis_fit_config *config, amb_axis_fit **out) {
    return amb::create_component<amb_axis_fit>(memory, bytes, config, out);
}

const char *amb_axis_fit_last_error(const amb_axis_fit *fit) { return fit ? fit->last_error() : "fit is NULL"; }

void amb_axis_fit_reset(amb_axis_fit *fit) {
    if (fit) fit->reset();
}

int amb_axis_fit_add(amb_axis_fit *fit, const double T_cam_hand[16], double reading) {
    if (!fit || !T_cam_hand) return AMB_E_INVALID_ARGUMENT;
    return fit->add(transform_from_row_major(T_cam_hand), reading);
}

int32_t amb_axis_fit_count(const amb_axis_fit *fit) { return fit ? fit->count() : 0; }

int amb_axis_fit_solve(amb_axis_fit *fit, const double reference_point[3], amb_axis_estimate *estimate) {
    if (!fit || !estimate) return AMB_E_INVALID_ARGUMENT;
    if (!reference_point) return fit->solve(nullptr, *estimate);
    const Vec3 reference = load_vec3(reference_point);
    return fit->solve(&reference, *estimate);
}

/* ---- chain ---- */

int amb_chain_check_config(const amb_chain_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<Chain>(config, text, text_bytes);
}

size_t amb_chain_bytes_required(const amb_chain_config *config) {
    return amb::component_bytes_required<amb_chain>(config);
}

int amb_chain_init(void *memory, size_t bytes, const amb_chain_config *config, amb_chain **out) {
    return amb::create_component<amb_chain>(memory, bytes, config, out);
}

const char *amb_chain_last_error(const amb_chain *chain) { return chain ? chain->last_error() : "chain is NULL"; }

int amb_chain_set(amb_chain *chain, const amb_joint *joints, int32_t count, const double T_cam_hand_reference[16]) {
    if (!chain || !T_cam_hand_reference) return AMB_E_INVALID_ARGUMENT;
    return chain->set(joints, count, transform_from_row_major(T_cam_hand_reference));
}

int32_t amb_chain_joint_count(const amb_chain *chain) { return chain ? chain->joint_count() : 0; }

int amb_chain_joint(const amb_chain *chain, int32_t i, amb_joint *joint) {
    if (!chain || !joint || i < 0 || i >= chain->joint_count()) return AMB_E_INVALID_ARGUMENT;
    *joint = chain->joint(i);
    return AMB_OK;
}

int amb_chain_forward(amb_chain *chain, const double *readings, double T_cam_hand[16]) {
    if (!chain || !T_cam_hand) return AMB_E_INVALID_ARGUMENT;
    Mat4 t;
    const int status = chain->forward(readings, t);
    if (status == AMB_OK) transform_to_row_major(t, T_cam_hand);
    return status;
}

int amb_chain_axes(amb_chain *chain, const double *readings, amb_joint *joints) {
    if (!chain) return AMB_E_INVALID_ARGUMENT;
    return chain->axes(readings, joints);
}

int amb_chain_inverse(amb_chain *chain, const double T_cam_target[16], const double *lower, const double *upper,
                      const amb_ik_options *options, double *readings, amb_ik_result *result) {
    if (!chain || !T_cam_target || !options) return AMB_E_INVALID_ARGUMENT;
    return chain->inverse(transform_from_row_major(T_cam_target), lower, upper, *options, readings, result);
}

int amb_chain_to_dh(amb_chain *chain, amb_dh_row *rows, double base[16], double tool[16]) {
    if (!chain || !base || !tool) return AMB_E_INVALID_ARGUMENT;
    Mat4 b, t;
    const int status = chain->to_dh(rows, b, t);
    if (status == AMB_OK) {
        transform_to_row_major(b, base);
        transform_to_row_major(t, tool);
    }
    return status;
}

int amb_chain_set_dh(amb_chain *chain, const amb_dh_row *rows, int32_t count, const double base[16],
                     const double tool[16]) {
    if (!chain || !base || !tool) return AMB_E_INVALID_ARGUMENT;
    return chain->set_dh(rows, count, transform_from_row_major(base), transform_from_row_major(tool));
}

}  // extern "C"
