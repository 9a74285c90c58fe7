// se3.cpp: Eq. 6.14, the exponential map of se(3).
#include "amb/box/se3.hpp"

#include <cmath>

namespace amb {

Eigen::Matrix4d se3_exp(const Vector6 &alpha) {
    const Eigen::Vector3d v = alpha.head<3>(), omega = alpha.tail<3>();
    const double t = omega.norm(), t2 = t * t;
    Eigen::Matrix3d w;
    w << 0.0, -omega.z(), omega.y(), omega.z(), 0.0, -omega.x(), -omega.y(), omega.x(), 0.0;
    const Eigen::Matrix3d w2 = w * w;
    // (1 - cos t)/t^2 and (t - sin t)/t^3, by their series when t is small.
    const double b = t < 1e-4 ? 0.5 - t2 / 24.0 : (1.0 - std::cos(t)) / t2;
    const double c = t < 1e-4 ? 1.0 / 6.0 - t2 / 120.0 : (t - std::sin(t)) / (t2 * t);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = rotation_from_vector(omega);
    m.topRightCorner<3, 1>() = (Eigen::Matrix3d::Identity() + b * w + c * w2) * v;
    return m;
}

}  // namespace amb
