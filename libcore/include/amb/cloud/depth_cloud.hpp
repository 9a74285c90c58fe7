// depth_cloud.hpp: back-projection of a depth image into a fixed-capacity point cloud (Sec. 4.2.3).
#pragma once

#include <cstdint>

#include "amb/cloud.h"
#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"

namespace amb {

class DepthCloud {
public:
    using Config = amb_cloud_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, DepthCloud *self);
    explicit DepthCloud(const Config &config) : config_(config) {}

    // Replaces the cloud with the valid pixels of depth; on failure the previous cloud is kept.
    int from_depth(const amb_depth_image &depth);

    std::int32_t size() const { return size_; }
    const float *points() const { return points_; }
    const std::int32_t *pixels() const { return pixels_; }
    const char *last_error() const { return error_.c_str(); }

private:
    Config config_;
    ErrorText error_;
    float *points_ = nullptr;        // 3 * max_points
    std::int32_t *pixels_ = nullptr; // max_points
    std::int32_t size_ = 0;
};

}  // namespace amb

// The C handle is the C++ object itself.
struct amb_cloud : amb::DepthCloud {
    using DepthCloud::DepthCloud;
};
