// projective_association.cpp: projective matching with a z-buffer (Sec. 4.2.3.1, Rusinkiewicz and Levoy 2001).
#include "amb/icp/projective_association.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace amb {

namespace {

// Model points are projected a chunk at a time: first every point of the chunk in one branch-free loop
// (which the compiler vectorises), then the z-buffer, one point after the other.
constexpr std::int32_t kChunk = 256;

struct ChunkProjection {
    float depth[kChunk];
    float u[kChunk];
    float v[kChunk];
    std::int32_t pixel[kChunk];  // -1: behind the camera, facing away or outside the image
};

// The camera's intrinsics in single precision.
struct Pinhole {
    explicit Pinhole(const amb_intrinsics &k)
        : fx(static_cast<float>(k.fx)), fy(static_cast<float>(k.fy)), cx(static_cast<float>(k.cx)),
          cy(static_cast<float>(k.cy)), width(k.width), height(k.height) {}
    float fx, fy, cx, cy;
    std::int32_t width, height;
};

// Model point q's depth z in the camera frame r q + t, and where it projects (u, v).
inline void project(const Eigen::Matrix3f &r, const Eigen::Vector3f &t, const Pinhole &k, const float *q, float &z,
                    float &u, float &v) {
    const float x = r(0, 0) * q[0] + r(0, 1) * q[1] + r(0, 2) * q[2] + t.x();
    const float y = r(1, 0) * q[0] + r(1, 1) * q[1] + r(1, 2) * q[2] + t.y();
    z = r(2, 0) * q[0] + r(2, 1) * q[1] + r(2, 2) * q[2] + t.z();
    const float inv_z = 1.0f / z;
    u = k.fx * x * inv_z + k.cx, v = k.fy * y * inv_z + k.cy;
}

}  // namespace

std::int32_t associate_projectively(const amb_oriented_points &model, const ModelPose &pose, const DepthCloud &frame,
                                    float *nearest_depth, std::int32_t *model_of_point, const Projections *projections,
                                    std::int32_t stride) {
    const Pinhole k(frame.camera());
    // Pixel (i, j) covers [i - 1/2, i + 1/2) x [j - 1/2, j + 1/2).
    const float u_end = static_cast<float>(k.width) - 0.5f, v_end = static_cast<float>(k.height) - 0.5f;
    const std::int32_t width = k.width;
    const std::int32_t *point_at_pixel = frame.point_at_pixel();
    for (std::int32_t j = 0; j < frame.size(); ++j) {
        nearest_depth[j] = std::numeric_limits<float>::infinity();
        model_of_point[j] = -1;
    }
    // The camera's centre in the model frame, -R^T t: a normal faces the camera when n . (camera - p) > 0.
    const Eigen::Vector3f camera = -(pose.rotation.transpose() * pose.translation);
    const Eigen::Matrix3f &r = pose.rotation;
    const Eigen::Vector3f &t = pose.translation;
    ChunkProjection chunk;
    std::int32_t visible = 0;
    for (std::int32_t first = 0; first < model.count; first += kChunk * stride) {
        const std::int32_t n = std::min<std::int32_t>(kChunk, (model.count - first + stride - 1) / stride);
        const float *position = model.positions + 3 * static_cast<std::ptrdiff_t>(first);
        const float *normal = model.normals + 3 * static_cast<std::ptrdiff_t>(first);
        for (std::int32_t c = 0; c < n; ++c) {
            const float *q = position + 3 * stride * c, *m = normal + 3 * stride * c;
            float z, u, v;
            project(r, t, k, q, z, u, v);
            const float facing = m[0] * (camera.x() - q[0]) + m[1] * (camera.y() - q[1]) + m[2] * (camera.z() - q[2]);
            const bool usable = facing > 0.0f && z > 0.0f && u >= -0.5f && v >= -0.5f && u < u_end && v < v_end;
            // The pixel whose centre is nearest (u + 1/2 >= 0 when usable, so truncation rounds down).
            const std::int32_t pixel = static_cast<std::int32_t>(usable ? v + 0.5f : 0.0f) * width +
                                       static_cast<std::int32_t>(usable ? u + 0.5f : 0.0f);
            chunk.pixel[c] = usable ? pixel : -1;
            chunk.depth[c] = z;
            chunk.u[c] = u;
            chunk.v[c] = v;
        }
        for (std::int32_t c = 0; c < n; ++c) {
            if (chunk.pixel[c] < 0) continue;
            ++visible;
            const std::int32_t j = point_at_pixel[chunk.pixel[c]];
            if (j < 0 || !(chunk.depth[c] < nearest_depth[j])) continue;
            nearest_depth[j] = chunk.depth[c];
            model_of_point[j] = first + c * stride;
            if (projections) projections->u[j] = chunk.u[c], projections->v[j] = chunk.v[c];
        }
    }
    return visible;
}

void reproject_matches(const amb_oriented_points &model, const ModelPose &pose, const DepthCloud &frame,
                       const std::int32_t *model_of_point, const Projections &projections) {
    const Pinhole k(frame.camera());
    for (std::int32_t j = 0; j < frame.size(); ++j) {
        const std::int32_t i = model_of_point[j];
        if (i < 0) continue;
        float z;
        project(pose.rotation, pose.translation, k, model.positions + 3 * static_cast<std::ptrdiff_t>(i), z,
                projections.u[j], projections.v[j]);
    }
}

bool interpolate_frame(const DepthCloud &frame, float u, float v, Eigen::Vector3f &point, Eigen::Vector3f &normal) {
    const amb_intrinsics &k = frame.camera();
    if (!(u >= 0.0f && v >= 0.0f)) return false;
    const std::int32_t u0 = static_cast<std::int32_t>(u), v0 = static_cast<std::int32_t>(v);
    if (u0 + 1 >= k.width || v0 + 1 >= k.height) return false;
    const std::int32_t corner = v0 * k.width + u0;
    const std::int32_t *at = frame.point_at_pixel();
    const std::int32_t neighbours[4] = {at[corner], at[corner + 1], at[corner + k.width], at[corner + k.width + 1]};
    if ((neighbours[0] | neighbours[1] | neighbours[2] | neighbours[3]) < 0) return false;
    const float a = u - static_cast<float>(u0), b = v - static_cast<float>(v0);
    const float weights[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
    Eigen::Vector3f p = Eigen::Vector3f::Zero(), n = Eigen::Vector3f::Zero();
    for (int c = 0; c < 4; ++c) {
        p += weights[c] * Eigen::Map<const Eigen::Vector3f>(frame.points() + 3 * neighbours[c]);
        n += weights[c] * Eigen::Map<const Eigen::Vector3f>(frame.normals() + 3 * neighbours[c]);
    }
    const float length_sq = n.squaredNorm();
    if (!(length_sq > 0.0f)) return false;
    point = p;
    normal = n / std::sqrt(length_sq);
    return true;
}

}  // namespace amb
