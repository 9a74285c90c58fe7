// rigid_transform.hpp: rigid transforms between the C ABI (row-major double[16]) and Eigen.
//
// A transform T_a_b maps points of frame b into frame a: p_a = R p_b + t. The C ABI carries it as 16
// row-major numbers whose last row is 0 0 0 1.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace amb {

using Matrix4 = Eigen::Matrix4d;
using Vector6 = Eigen::Matrix<double, 6, 1>;

inline Matrix4 transform_from_row_major(const double m[16]) {
    return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m);
}

inline void transform_to_row_major(const Matrix4 &t, double m[16]) {
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> row_major(m);
    row_major = t;
}

// True when the upper-left 3x3 block is a rotation (orthonormal, det +1, within tolerance), the last row
// is 0 0 0 1 and every entry is finite.
bool is_rigid_transform(const Matrix4 &t, double tolerance = 1e-6);

// The inverse of a rigid transform: [R^T, -R^T t].
inline Matrix4 rigid_inverse(const Matrix4 &t) {
    Matrix4 inverse = Matrix4::Identity();
    inverse.topLeftCorner<3, 3>() = t.topLeftCorner<3, 3>().transpose();
    inverse.topRightCorner<3, 1>() = -(t.topLeftCorner<3, 3>().transpose() * t.topRightCorner<3, 1>());
    return inverse;
}

// Eq. 4.11 (Rodrigues' formula): exp([omega]x), the rotation by |omega| about omega / |omega|, written
// R = I + [s]x sin(theta) + [s]x^2 (1 - cos(theta)) for theta = |omega|, s = omega / theta; the identity for
// omega = 0. The one implementation: every module turns a rotation vector into a matrix here.
Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d &omega);

// The rigid transform of a twist (omega, v): rotation exp([omega]x) and translation v.
Matrix4 transform_from_rotation_vector(const Eigen::Vector3d &omega, const Eigen::Vector3d &translation);

// Rotation angle of a rigid transform, in [0, pi].
double rotation_angle(const Matrix4 &t);

}  // namespace amb
