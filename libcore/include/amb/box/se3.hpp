// se3.hpp: the exponential map from se(3) to SE(3) (Eq. 6.13-6.14).
#pragma once

#include <Eigen/Core>

#include "amb/cloud/rigid_transform.hpp"

namespace amb {

// Eq. 6.14: M = exp(sum_i alpha_i G_i) with G_1..3 the translations along x, y, z and G_4..6 the rotations
// about them (Eq. 6.13): alpha = (v, omega), M = [exp([omega]x), V v] with
// V = I + (1 - cos t) / t^2 [omega]x + (t - sin t) / t^3 [omega]x^2 and t = |omega|.
Eigen::Matrix4d se3_exp(const Vector6 &alpha);

}  // namespace amb
