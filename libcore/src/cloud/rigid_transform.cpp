// rigid_transform.cpp: checks and constructions of rigid transforms.
#include "amb/cloud/rigid_transform.hpp"

#include <cmath>

namespace amb {

bool is_rigid_transform(const Matrix4 &t, double tolerance) {
    if (!t.allFinite()) return false;
    if ((t.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance) return false;
    const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
    return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= tolerance &&
           std::abs(r.determinant() - 1.0) <= tolerance;
}

Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d &omega) {
    const double angle = omega.norm();
    return angle > 0.0 ? Eigen::Matrix3d(Eigen::AngleAxisd(angle, omega / angle)) : Eigen::Matrix3d::Identity();
}

Matrix4 transform_from_rotation_vector(const Eigen::Vector3d &omega, const Eigen::Vector3d &translation) {
    Matrix4 t = Matrix4::Identity();
    t.topLeftCorner<3, 3>() = rotation_from_vector(omega);
    t.topRightCorner<3, 1>() = translation;
    return t;
}

double rotation_angle(const Matrix4 &t) {
    // cos = (trace R - 1) / 2 and sin = |vee(R - R^T)| / 2; atan2 keeps small angles exact.
    const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
    const Eigen::Vector3d vee(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
    return std::atan2(vee.norm() / 2.0, (r.trace() - 1.0) / 2.0);
}

}  // namespace amb
