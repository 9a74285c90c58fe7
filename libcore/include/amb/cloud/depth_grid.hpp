// depth_grid.hpp: a depth image read as a grid of 3D points, with which pixels hold readings and which
// neighbours are joined (lie on one surface).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstdlib>

#include "amb/cloud.h"

namespace amb {

class DepthGrid {
public:
    // ray_x[u] = (u - cx) / fx and ray_y[v] = (v - cy) / fy, the viewing ray of each column and row.
    // has_reading: one byte per pixel of the camera, nonzero where the pixel holds a usable reading; only
    // its pixels inside roi are read, those outside count as having none. max_step_mm: neighbours whose
    // depths differ by more are not joined (0: every pair is joined).
    DepthGrid(const amb_depth_image &depth, const amb_intrinsics &camera, const float *ray_x, const float *ray_y,
              const std::uint8_t *has_reading, const amb_pixel_rect &roi, std::int32_t max_step_mm)
        : depth_(depth), camera_(camera), ray_x_(ray_x), ray_y_(ray_y), has_reading_(has_reading), roi_(roi),
          max_step_mm_(max_step_mm) {}

    std::int32_t width() const { return camera_.width; }
    std::int32_t height() const { return camera_.height; }
    std::uint16_t depth_mm(std::int32_t u, std::int32_t v) const {
        return depth_.depth_mm[static_cast<std::ptrdiff_t>(v) * depth_.stride + u];
    }
    bool has_reading(std::int32_t u, std::int32_t v) const {
        return u >= roi_.u_min && v >= roi_.v_min && u <= roi_.u_max && v <= roi_.v_max &&
               has_reading_[static_cast<std::ptrdiff_t>(v) * camera_.width + u] != 0;
    }
    // Both pixels hold readings on one surface (no depth step between them larger than the threshold).
    bool joined(std::int32_t u, std::int32_t v, std::int32_t u2, std::int32_t v2) const {
        if (!has_reading(u2, v2)) return false;
        return max_step_mm_ == 0 || std::abs(int(depth_mm(u, v)) - int(depth_mm(u2, v2))) <= max_step_mm_;
    }
    // The pinhole model inverted: u = fx x / z + cx, v = fy y / z + cy.
    Eigen::Vector3f point(std::int32_t u, std::int32_t v) const { return point_at_depth(u, v, depth_mm(u, v) * 1e-3f); }
    // The point at (u, v) on the smoothed depth map when one is set (see smooth_depth), else point(u, v).
    Eigen::Vector3f surface_point(std::int32_t u, std::int32_t v) const {
        return smoothed_depth_m_ ? point_at_depth(u, v, smoothed_depth_m_[static_cast<std::ptrdiff_t>(v) * camera_.width + u])
                                 : point(u, v);
    }
    // smoothed_depth_m: one float per pixel of the camera, valid where surface_point is asked for.
    void use_smoothed_depth(const float *smoothed_depth_m) { smoothed_depth_m_ = smoothed_depth_m; }

private:
    Eigen::Vector3f point_at_depth(std::int32_t u, std::int32_t v, float z) const { return {ray_x_[u] * z, ray_y_[v] * z, z}; }

    amb_depth_image depth_;
    amb_intrinsics camera_;
    const float *ray_x_, *ray_y_;
    const std::uint8_t *has_reading_;
    amb_pixel_rect roi_;
    std::int32_t max_step_mm_;
    const float *smoothed_depth_m_ = nullptr;
};

}  // namespace amb
