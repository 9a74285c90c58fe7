// c_api.cpp: the C entry points of the icp module.
#include "amb/core/component.hpp"
#include "amb/icp/point_to_plane.hpp"
#include "amb/icp/point_to_point.hpp"
#include "amb/icp/projective_icp.hpp"

extern "C" {

int amb_icp_point_to_point_step(const float *source, const float *target, int32_t count, double T_target_source[16]) {
    if (!source || !target || !T_target_source || count < 0) return AMB_E_INVALID_ARGUMENT;
    amb::PointToPointSystem system;
    for (int32_t i = 0; i < count; ++i)
        system.add(Eigen::Map<const Eigen::Vector3f>(source + 3 * i), Eigen::Map<const Eigen::Vector3f>(target + 3 * i));
    amb::Matrix4 step;
    if (!system.solve(step)) return AMB_E_INVALID_ARGUMENT;
    amb::transform_to_row_major(step, T_target_source);
    return AMB_OK;
}

int amb_icp_point_to_plane_step(const float *source, const float *target, const float *target_normals, int32_t count,
                                double T_target_source[16]) {
    if (!source || !target || !target_normals || !T_target_source || count < 0) return AMB_E_INVALID_ARGUMENT;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int32_t i = 0; i < count; ++i) centroid += Eigen::Map<const Eigen::Vector3f>(source + 3 * i).cast<double>();
    amb::PointToPlaneSystem system(count > 0 ? Eigen::Vector3d(centroid / count) : centroid);
    for (int32_t i = 0; i < count; ++i)
        system.add(Eigen::Map<const Eigen::Vector3f>(source + 3 * i), Eigen::Map<const Eigen::Vector3f>(target + 3 * i),
                   Eigen::Map<const Eigen::Vector3f>(target_normals + 3 * i));
    amb::Matrix4 step;
    if (!system.solve(step)) return AMB_E_INVALID_ARGUMENT;
    amb::transform_to_row_major(step, T_target_source);
    return AMB_OK;
}

int amb_icp_check_config(const amb_icp_config *config, char *text, size_t text_bytes) {
    return amb::check_component_config<amb::ProjectiveIcp>(config, text, text_bytes);
}

size_t amb_icp_bytes_required(const amb_icp_config *config) { return amb::component_bytes_required<amb_icp>(config); }

int amb_icp_init(void *memory, size_t bytes, const amb_icp_config *config, amb_icp **out) {
    return amb::create_component<amb_icp>(memory, bytes, config, out);
}

const char *amb_icp_last_error(const amb_icp *icp) { return icp ? icp->last_error() : "icp is NULL"; }

int amb_icp_align(amb_icp *icp, const amb_oriented_points *model, const amb_cloud *frame, const double T_guess[16],
                  amb_icp_result *result) {
    if (!icp || !model || !frame || !T_guess || !result) return AMB_E_INVALID_ARGUMENT;
    return icp->align(*model, *frame, amb::transform_from_row_major(T_guess), *result);
}

}  // extern "C"
