// depth_cloud.cpp: pinhole back-projection of a Kinect depth map (Sec. 4.2.3).
#include "amb/cloud/depth_cloud.hpp"

#include <cmath>

namespace amb {

int DepthCloud::check_config(const Config &c, ErrorText &why) {
    if (c.max_points <= 0) return why.fail(AMB_E_INVALID_ARGUMENT, "max_points %d must be > 0", c.max_points);
    if (c.camera.width <= 0 || c.camera.height <= 0)
        return why.fail(AMB_E_INVALID_ARGUMENT, "camera size %dx%d must be positive", c.camera.width,
                        c.camera.height);
    if (!(c.camera.fx > 0) || !(c.camera.fy > 0))
        return why.fail(AMB_E_INVALID_ARGUMENT, "focal lengths fx=%g fy=%g must be > 0", c.camera.fx,
                        c.camera.fy);
    if (!std::isfinite(c.camera.cx) || !std::isfinite(c.camera.cy))
        return why.fail(AMB_E_INVALID_ARGUMENT, "principal point must be finite");
    if (!(c.min_depth_m >= 0) || !(c.max_depth_m > c.min_depth_m))
        return why.fail(AMB_E_INVALID_ARGUMENT, "depth range [%g, %g] m is empty", c.min_depth_m,
                        c.max_depth_m);
    return AMB_OK;
}

void DepthCloud::lay_out(MemoryLayout &layout, const Config &c, DepthCloud *self) {
    float *points = layout.take<float>(3 * static_cast<std::size_t>(c.max_points));
    std::int32_t *pixels = layout.take<std::int32_t>(static_cast<std::size_t>(c.max_points));
    if (self) {
        self->points_ = points;
        self->pixels_ = pixels;
    }
}

int DepthCloud::from_depth(const amb_depth_image &depth) {
    const amb_intrinsics &k = config_.camera;
    if (!depth.depth_mm) return error_.fail(AMB_E_INVALID_ARGUMENT, "depth image has no pixels");
    if (depth.width != k.width || depth.height != k.height)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "depth image is %dx%d, the camera %dx%d", depth.width,
                           depth.height, k.width, k.height);
    if (depth.stride < depth.width)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "stride %d is less than width %d", depth.stride, depth.width);

    // Count first, so that a frame over capacity leaves the previous cloud untouched.
    const std::uint16_t near_mm = static_cast<std::uint16_t>(std::ceil(config_.min_depth_m * 1000.0));
    const double far_mm = config_.max_depth_m * 1000.0;
    std::int32_t valid = 0;
    for (std::int32_t v = 0; v < k.height; ++v) {
        const std::uint16_t *row = depth.depth_mm + static_cast<std::ptrdiff_t>(v) * depth.stride;
        for (std::int32_t u = 0; u < k.width; ++u) valid += row[u] != 0 && row[u] >= near_mm && row[u] <= far_mm;
    }
    if (valid > config_.max_points)
        return error_.fail(AMB_E_CAPACITY, "%d valid depth pixels exceed max_points %d", valid, config_.max_points);

    const double inv_fx = 1.0 / k.fx, inv_fy = 1.0 / k.fy;
    std::int32_t n = 0;
    for (std::int32_t v = 0; v < k.height; ++v) {
        const std::uint16_t *row = depth.depth_mm + static_cast<std::ptrdiff_t>(v) * depth.stride;
        for (std::int32_t u = 0; u < k.width; ++u) {
            if (row[u] == 0 || row[u] < near_mm || row[u] > far_mm) continue;
            const double z = row[u] * 1e-3;
            // Pinhole model inverted: u = fx x / z + cx, v = fy y / z + cy.
            points_[3 * n + 0] = static_cast<float>((u - k.cx) * z * inv_fx);
            points_[3 * n + 1] = static_cast<float>((v - k.cy) * z * inv_fy);
            points_[3 * n + 2] = static_cast<float>(z);
            pixels_[n] = v * k.width + u;
            ++n;
        }
    }
    size_ = n;
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
