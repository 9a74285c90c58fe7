// projective_icp.hpp: aligning a model with a depth frame by projective-association point-to-plane ICP
// (Sec. 4.2.3.1).
#pragma once

#include <cstdint>

#include "amb/cloud/depth_cloud.hpp"
#include "amb/cloud/rigid_transform.hpp"
#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/icp.h"

namespace amb {

class ProjectiveIcp {
public:
    using Config = amb_icp_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, ProjectiveIcp *self);
    explicit ProjectiveIcp(const Config &config) : config_(config) {}

    // See amb_icp_align.
    int align(const amb_oriented_points &model, const DepthCloud &frame, const Matrix4 &T_guess, amb_icp_result &result);
    const char *last_error() const { return error_.c_str(); }

private:
    Config config_;
    ErrorText error_;
    float *nearest_depth_ = nullptr;         // max_points: the z-buffer
    std::int32_t *model_of_point_ = nullptr; // max_points
    float *projected_u_ = nullptr;           // max_points: where the matched model point projects
    float *projected_v_ = nullptr;
};

}  // namespace amb

struct amb_icp : amb::ProjectiveIcp {
    using ProjectiveIcp::ProjectiveIcp;
};
