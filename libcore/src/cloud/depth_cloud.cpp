// depth_cloud.cpp: a Kinect depth frame to an organised, oriented, filtered point cloud (Sec. 4.2.3).
#include "amb/cloud/depth_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "amb/cloud/cloud_box.hpp"
#include "amb/cloud/depth_grid.hpp"
#include "amb/cloud/depth_smoothing.hpp"
#include "amb/cloud/erosion.hpp"
#include "amb/cloud/normals.hpp"
#include "amb/core/image_checks.hpp"

namespace amb {
namespace {

constexpr std::int32_t kMaxErosionRadiusPx = 64;

std::size_t pixel_count(const amb_intrinsics &k) {
    return static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
}

std::uint16_t near_mm(const amb_cloud_config &c) { return static_cast<std::uint16_t>(std::ceil(c.min_depth_m * 1000.0)); }
std::uint16_t far_mm(const amb_cloud_config &c) { return static_cast<std::uint16_t>(std::floor(c.max_depth_m * 1000.0)); }
std::int32_t max_step_mm(const amb_cloud_config &c) {
    return static_cast<std::int32_t>(std::floor(c.max_depth_step_m * 1000.0));
}

}  // namespace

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
    if (!(c.min_depth_m >= 0) || !(c.max_depth_m > c.min_depth_m) || !(c.max_depth_m < 65.535))
        return why.fail(AMB_E_INVALID_ARGUMENT, "depth range [%g, %g] m is empty or beyond 65.535 m",
                        c.min_depth_m, c.max_depth_m);
    if (!(c.max_depth_step_m == 0 || c.max_depth_step_m >= 1e-3) || !std::isfinite(c.max_depth_step_m))
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_depth_step_m %g must be 0 (off) or >= 0.001 (one depth unit)",
                        c.max_depth_step_m);
    if (c.erosion_radius_px < 0 || c.erosion_radius_px > kMaxErosionRadiusPx)
        return why.fail(AMB_E_INVALID_ARGUMENT, "erosion_radius_px %d must be in [0, %d]", c.erosion_radius_px,
                        kMaxErosionRadiusPx);
    if (c.normal_smoothing_px < 0 || c.normal_smoothing_px > c.erosion_radius_px + 1)
        return why.fail(AMB_E_INVALID_ARGUMENT, "normal_smoothing_px %d must be in [0, erosion_radius_px + 1 = %d]",
                        c.normal_smoothing_px, c.erosion_radius_px + 1);
    return AMB_OK;
}

void DepthCloud::lay_out(MemoryLayout &layout, const Config &c, DepthCloud *self) {
    const std::size_t n = static_cast<std::size_t>(c.max_points), pixels = pixel_count(c.camera);
    const std::int32_t bins = far_mm(c) - near_mm(c) + 1;
    float *points = layout.take<float>(3 * n);
    float *normals = layout.take<float>(3 * n);
    std::uint8_t *colours = layout.take<std::uint8_t>(3 * n);
    std::int32_t *point_pixels = layout.take<std::int32_t>(n);
    std::int32_t *point_at_pixel = layout.take<std::int32_t>(pixels);
    std::uint8_t *has_reading = layout.take<std::uint8_t>(pixels);
    std::uint8_t *kept = layout.take<std::uint8_t>(pixels);
    std::uint8_t *erosion_scratch = layout.take<std::uint8_t>(pixels);
    std::int32_t *column_runs = layout.take<std::int32_t>(static_cast<std::size_t>(c.camera.width));
    std::int32_t *histogram = layout.take<std::int32_t>(static_cast<std::size_t>(bins > 0 ? bins : 1));
    float *ray_x = layout.take<float>(static_cast<std::size_t>(c.camera.width));
    float *ray_y = layout.take<float>(static_cast<std::size_t>(c.camera.height));
    // The smoothing's image and its ring of row sums only when it is on.
    const bool smoothing = c.normal_smoothing_px > 0;
    const std::size_t width = static_cast<std::size_t>(c.camera.width);
    const std::size_t ring = smoothing ? width * static_cast<std::size_t>(smoothing_ring_rows(c.normal_smoothing_px)) : 0;
    float *smoothed = layout.take<float>(smoothing ? pixels : 0);
    const SmoothingBuffers buffers{layout.take<std::int32_t>(ring), layout.take<std::uint8_t>(ring),
                                   layout.take<std::int32_t>(smoothing ? width : 0),
                                   layout.take<std::int32_t>(smoothing ? width : 0)};
    if (!self) return;
    self->points_ = points;
    self->normals_ = normals;
    self->colours_ = colours;
    self->pixels_ = point_pixels;
    self->point_at_pixel_ = point_at_pixel;
    self->has_reading_ = has_reading;
    self->kept_ = kept;
    self->erosion_scratch_ = erosion_scratch;
    self->column_runs_ = column_runs;
    self->depth_histogram_ = histogram;
    self->histogram_bins_ = bins;
    self->ray_x_ = ray_x;
    self->ray_y_ = ray_y;
    self->smoothed_depth_m_ = smoothed;
    self->smoothing_ = buffers;
    for (std::int32_t u = 0; u < c.camera.width; ++u) ray_x[u] = static_cast<float>((u - c.camera.cx) / c.camera.fx);
    for (std::int32_t v = 0; v < c.camera.height; ++v) ray_y[v] = static_cast<float>((v - c.camera.cy) / c.camera.fy);
    for (std::size_t i = 0; i < pixels; ++i) point_at_pixel[i] = -1;
}

int DepthCloud::check_frame(const amb_depth_image &depth, const amb_rgb_image *rgb, const amb_cloud_box *box) {
    const amb_intrinsics &k = config_.camera;
    if (const int status = check_image(depth.depth_mm, depth.width, depth.height, depth.stride, depth.width, k.width,
                                       k.height, "depth image", error_);
        status != AMB_OK)
        return status;
    if (rgb) {
        if (const int status = check_image(rgb->rgb, rgb->width, rgb->height, rgb->stride, 3 * rgb->width, k.width,
                                           k.height, "colour image", error_);
            status != AMB_OK)
            return status;
    }
    return box ? check_box(*box, error_) : AMB_OK;
}

void DepthCloud::mark_readings(const amb_depth_image &depth, const amb_cloud_box *box, const amb_pixel_rect &roi) {
    const amb_intrinsics &k = config_.camera;
    const std::uint16_t near = near_mm(config_), far = far_mm(config_);
    const DepthGrid grid(depth, k, ray_x_, ray_y_, has_reading_, roi, 0);
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        std::uint8_t *mark = has_reading_ + static_cast<std::ptrdiff_t>(v) * k.width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
            const std::uint16_t z = grid.depth_mm(u, v);
            mark[u] = z >= near && z <= far && z != 0;
        }
    }
    if (!box) return;
    const BoxFilter filter(*box);
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        std::uint8_t *mark = has_reading_ + static_cast<std::ptrdiff_t>(v) * k.width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u)
            if (mark[u]) mark[u] = filter.contains(grid.point(u, v));
    }
}

void DepthCloud::mark_discontinuities(const amb_depth_image &depth, const amb_pixel_rect &roi) {
    const amb_intrinsics &k = config_.camera;
    const DepthGrid grid(depth, k, ray_x_, ray_y_, has_reading_, roi, max_step_mm(config_));
    const bool steps = config_.max_depth_step_m > 0;
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        std::uint8_t *good = kept_ + static_cast<std::ptrdiff_t>(v) * k.width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
            bool ok = grid.has_reading(u, v);
            // A pixel is at a discontinuity when a neighbour with a reading is not joined to it.
            if (ok && steps)
                ok = (!grid.has_reading(u + 1, v) || grid.joined(u, v, u + 1, v)) &&
                     (!grid.has_reading(u - 1, v) || grid.joined(u, v, u - 1, v)) &&
                     (!grid.has_reading(u, v + 1) || grid.joined(u, v, u, v + 1)) &&
                     (!grid.has_reading(u, v - 1) || grid.joined(u, v, u, v - 1));
            good[u] = ok;
        }
    }
    // Beyond the thesis: the depth that the normals see, averaged over readings free of discontinuities.
    if (config_.normal_smoothing_px > 0)
        smooth_depth(depth, kept_, k.width, roi, config_.normal_smoothing_px, smoothing_, smoothed_depth_m_);
    // Sec. 4.2.3: erosion of the depth map removes the points near discontinuities and holes, whose
    // normals are unreliable.
    if (config_.erosion_radius_px > 0)
        erode_square(kept_, kept_, erosion_scratch_, column_runs_, k.width, roi, config_.erosion_radius_px);
}

void DepthCloud::emit_points(const amb_depth_image &depth, const amb_rgb_image *rgb, const amb_pixel_rect &roi) {
    const amb_intrinsics &k = config_.camera;
    DepthGrid grid(depth, k, ray_x_, ray_y_, has_reading_, roi, max_step_mm(config_));
    if (config_.normal_smoothing_px > 0) grid.use_smoothed_depth(smoothed_depth_m_);
    for (std::int32_t i = 0; i < size_; ++i) point_at_pixel_[pixels_[i]] = -1;
    std::int32_t n = 0;
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        const std::uint8_t *keep = kept_ + static_cast<std::ptrdiff_t>(v) * k.width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
            if (!keep[u]) continue;
            Eigen::Map<Eigen::Vector3f>(points_ + 3 * n) = grid.point(u, v);
            Eigen::Map<Eigen::Vector3f>(normals_ + 3 * n) = polygon_normal(grid, u, v);
            const std::uint8_t *colour = rgb ? rgb->rgb + static_cast<std::ptrdiff_t>(v) * rgb->stride + 3 * u : nullptr;
            for (int c = 0; c < 3; ++c) colours_[3 * n + c] = colour ? colour[c] : 0;
            pixels_[n] = v * k.width + u;
            point_at_pixel_[pixels_[n]] = n;
            ++n;
        }
    }
    size_ = n;
}

int DepthCloud::from_frame(const amb_depth_image &depth, const amb_rgb_image *rgb, const amb_cloud_box *box) {
    if (int status = check_frame(depth, rgb, box); status != AMB_OK) return status;
    const amb_intrinsics &k = config_.camera;
    const amb_pixel_rect roi =
        box ? BoxFilter(*box).image_rect(k, config_.min_depth_m) : amb_pixel_rect{0, 0, k.width - 1, k.height - 1};

    std::int32_t kept = 0;
    if (roi.u_min <= roi.u_max && roi.v_min <= roi.v_max) {
        mark_readings(depth, box, roi);
        mark_discontinuities(depth, roi);
        for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
            const std::uint8_t *keep = kept_ + static_cast<std::ptrdiff_t>(v) * k.width;
            for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) kept += keep[u];
        }
    }
    // Counted first, so that a frame over capacity leaves the previous cloud untouched.
    if (kept > config_.max_points)
        return error_.fail(AMB_E_CAPACITY, "%d points exceed max_points %d", kept, config_.max_points);
    emit_points(depth, rgb, roi);
    error_.clear();
    return AMB_OK;
}

int DepthCloud::depth_quantile(const amb_depth_image &depth, const amb_pixel_rect &rect, double fraction,
                               double &depth_m) {
    if (int status = check_frame(depth, nullptr, nullptr); status != AMB_OK) return status;
    const amb_intrinsics &k = config_.camera;
    if (rect.u_min > rect.u_max || rect.v_min > rect.v_max || rect.u_min < 0 || rect.v_min < 0 ||
        rect.u_max >= k.width || rect.v_max >= k.height)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "rect [%d, %d] x [%d, %d] is empty or outside the %dx%d image",
                           rect.u_min, rect.u_max, rect.v_min, rect.v_max, k.width, k.height);
    if (!(fraction >= 0.0 && fraction <= 1.0))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "fraction %g must be in [0, 1]", fraction);
    const std::uint16_t near = near_mm(config_), far = far_mm(config_);
    std::memset(depth_histogram_, 0, sizeof(std::int32_t) * static_cast<std::size_t>(histogram_bins_));
    std::int64_t readings = 0;
    for (std::int32_t v = rect.v_min; v <= rect.v_max; ++v) {
        const std::uint16_t *row = depth.depth_mm + static_cast<std::ptrdiff_t>(v) * depth.stride;
        for (std::int32_t u = rect.u_min; u <= rect.u_max; ++u) {
            if (row[u] == 0 || row[u] < near || row[u] > far) continue;
            ++depth_histogram_[row[u] - near];
            ++readings;
        }
    }
    if (readings == 0) return error_.fail(AMB_E_INVALID_ARGUMENT, "rect holds no depth reading in range");
    // The smallest depth with at least ceil(fraction * readings) readings at or below it (at least one).
    const std::int64_t wanted = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(fraction * readings)));
    std::int64_t seen = 0;
    std::int32_t bin = 0;
    for (; bin < histogram_bins_; ++bin) {
        seen += depth_histogram_[bin];
        if (seen >= wanted) break;
    }
    depth_m = (near + bin) * 1e-3;
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
