// projective_association.cpp: projective matching with a z-buffer (Sec. 4.2.3.1, Rusinkiewicz and Levoy 2001).
#include "amb/icp/projective_association.hpp"

#include <cmath>
#include <limits>

namespace amb {

std::int32_t associate_projectively(const amb_oriented_points &model, const ModelPose &pose, const DepthCloud &frame,
                                    float *nearest_depth, std::int32_t *model_of_point) {
    const amb_intrinsics &k = frame.camera();
    const float fx = static_cast<float>(k.fx), fy = static_cast<float>(k.fy);
    const float cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
    const std::int32_t *point_at_pixel = frame.point_at_pixel();
    for (std::int32_t j = 0; j < frame.size(); ++j) {
        nearest_depth[j] = std::numeric_limits<float>::infinity();
        model_of_point[j] = -1;
    }
    std::int32_t visible = 0;
    for (std::int32_t i = 0; i < model.count; ++i) {
        const Eigen::Vector3f p = pose.position(model, i);
        // Visible when in front of the camera and the normal faces it: n . (0 - p) > 0.
        if (!(p.z() > 0.0f) || pose.normal(model, i).dot(p) >= 0.0f) continue;
        const float inv_z = 1.0f / p.z();
        const float u = fx * p.x() * inv_z + cx, v = fy * p.y() * inv_z + cy;
        // The pixel whose centre is nearest; pixel centres are at integer coordinates.
        const float ur = std::nearbyint(u), vr = std::nearbyint(v);
        if (!(ur >= 0.0f && vr >= 0.0f && ur < float(k.width) && vr < float(k.height))) continue;
        ++visible;
        const std::int32_t j = point_at_pixel[static_cast<std::int32_t>(vr) * k.width + static_cast<std::int32_t>(ur)];
        if (j < 0 || !(p.z() < nearest_depth[j])) continue;
        nearest_depth[j] = p.z();
        model_of_point[j] = i;
    }
    return visible;
}

bool interpolate_frame(const DepthCloud &frame, const Eigen::Vector3f &s, Eigen::Vector3f &point, Eigen::Vector3f &normal) {
    const amb_intrinsics &k = frame.camera();
    const float u = static_cast<float>(k.fx) * s.x() / s.z() + static_cast<float>(k.cx);
    const float v = static_cast<float>(k.fy) * s.y() / s.z() + static_cast<float>(k.cy);
    const float u_floor = std::floor(u), v_floor = std::floor(v);
    if (!(u_floor >= 0.0f && v_floor >= 0.0f && u_floor + 1.0f < float(k.width) && v_floor + 1.0f < float(k.height)))
        return false;
    const std::int32_t corner = static_cast<std::int32_t>(v_floor) * k.width + static_cast<std::int32_t>(u_floor);
    const std::int32_t *at = frame.point_at_pixel();
    const std::int32_t neighbours[4] = {at[corner], at[corner + 1], at[corner + k.width], at[corner + k.width + 1]};
    if (neighbours[0] < 0 || neighbours[1] < 0 || neighbours[2] < 0 || neighbours[3] < 0) return false;
    const float a = u - u_floor, b = v - v_floor;
    const float weights[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
    Eigen::Vector3f p = Eigen::Vector3f::Zero(), n = Eigen::Vector3f::Zero();
    for (int c = 0; c < 4; ++c) {
        p += weights[c] * Eigen::Map<const Eigen::Vector3f>(frame.points() + 3 * neighbours[c]);
        n += weights[c] * Eigen::Map<const Eigen::Vector3f>(frame.normals() + 3 * neighbours[c]);
    }
    const float length = n.norm();
    if (!(length > 0.0f)) return false;
    point = p;
    normal = n / length;
    return true;
}

}  // namespace amb
