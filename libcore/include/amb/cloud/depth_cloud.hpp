// depth_cloud.hpp: a depth frame to a fixed-capacity, organised, oriented point cloud (Sec. 4.2.3).
#pragma once

#include <cstdint>

#include "amb/cloud.h"
#include "amb/cloud/depth_smoothing.hpp"
#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"

namespace amb {

class DepthCloud {
public:
    using Config = amb_cloud_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, DepthCloud *self);
    explicit DepthCloud(const Config &config) : config_(config) {}

    // Replaces the cloud with the points of a frame (rgb and box may be null); on failure the previous
    // cloud is kept.
    int from_frame(const amb_depth_image &depth, const amb_rgb_image *rgb, const amb_cloud_box *box);
    int depth_quantile(const amb_depth_image &depth, const amb_pixel_rect &rect, double fraction, double &depth_m);
    // amb_cloud_keep_blocks and amb_cloud_drop_static (cloud_selection.cpp).
    int keep_blocks(const std::uint8_t *block_mask, std::int32_t blocks_x, std::int32_t blocks_y);
    int drop_static(const amb_depth_image &reference, const double T_ref_now[16], double tolerance_m, std::int32_t &dropped);

    const amb_intrinsics &camera() const { return config_.camera; }
    std::int32_t size() const { return size_; }
    const float *points() const { return points_; }
    const float *normals() const { return normals_; }
    const std::uint8_t *colours() const { return colours_; }
    const std::int32_t *pixels() const { return pixels_; }
    const std::int32_t *point_at_pixel() const { return point_at_pixel_; }
    amb_oriented_points oriented_points() const { return {points_, normals_, size_}; }
    const char *last_error() const { return error_.c_str(); }

private:
    int check_frame(const amb_depth_image &depth, const amb_rgb_image *rgb, const amb_cloud_box *box);
    void mark_readings(const amb_depth_image &depth, const amb_cloud_box *box, const amb_pixel_rect &roi);
    void mark_discontinuities(const amb_depth_image &depth, const amb_pixel_rect &roi);
    void emit_points(const amb_depth_image &depth, const amb_rgb_image *rgb, const amb_pixel_rect &roi);
    // Keeps the points for which keep(i) holds, in order; returns how many went.
    template <class Keep>
    std::int32_t keep_where(Keep keep);

    Config config_;
    ErrorText error_;
    // The cloud, max_points long.
    float *points_ = nullptr;   // x y z
    float *normals_ = nullptr;  // x y z
    std::uint8_t *colours_ = nullptr;
    std::int32_t *pixels_ = nullptr;
    std::int32_t size_ = 0;
    // Per pixel of the camera.
    std::int32_t *point_at_pixel_ = nullptr; // -1 where no point
    std::uint8_t *has_reading_ = nullptr;    // in range and inside the box
    std::uint8_t *kept_ = nullptr;           // free of discontinuities, then eroded
    std::uint8_t *erosion_scratch_ = nullptr;
    std::int32_t *column_runs_ = nullptr;    // width
    // One bin per millimetre of the depth range, for depth_quantile.
    std::int32_t *depth_histogram_ = nullptr;
    std::int32_t histogram_bins_ = 0;
    // The viewing ray of each column, (u - cx) / fx, and of each row, (v - cy) / fy.
    float *ray_x_ = nullptr;
    float *ray_y_ = nullptr;
    // The depth the normals see when normal_smoothing_px > 0, and the smoothing's working memory.
    float *smoothed_depth_m_ = nullptr;
    SmoothingBuffers smoothing_{};
};

}  // namespace amb

// The C handle is the C++ object itself.
struct amb_cloud : amb::DepthCloud {
    using DepthCloud::DepthCloud;
};
