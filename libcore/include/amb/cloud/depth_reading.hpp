// depth_reading.hpp: the depth image's reading where a point of the camera frame projects, for the tests
// of what stays behind a moving hand (a surfel's place, a cloud point's reference).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "amb/cloud.h"

namespace amb {

// The reading (metres) at the pixel p projects to (rounded); NaN behind the camera, outside the image or
// where the pixel has no reading.
inline float depth_reading_at(const amb_depth_image &depth, const amb_intrinsics &k, const Eigen::Vector3f &p) {
    if (!(p.z() > 0.0f)) return NAN;
    const long u = std::lround(k.fx * p.x() / p.z() + k.cx), v = std::lround(k.fy * p.y() / p.z() + k.cy);
    if (u < 0 || v < 0 || u >= k.width || v >= k.height) return NAN;
    const std::uint16_t reading = depth.depth_mm[v * depth.stride + u];
    return reading == 0 ? NAN : 1e-3f * static_cast<float>(reading);
}

}  // namespace amb
