// pose_average.hpp: the mean of repeated measurements of one rigid pose.
#pragma once

#include <array>
#include <vector>

namespace amb::host {

// Mean translation, and the rotation nearest (Frobenius) the mean rotation matrix. Poses row-major; an
// empty list gives the identity.
std::array<double, 16> average_pose(const std::vector<std::array<double, 16>> &poses);

}  // namespace amb::host
