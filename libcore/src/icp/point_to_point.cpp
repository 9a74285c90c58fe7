// point_to_point.cpp: the closed-form solution of Eq. 5.2 by the SVD of the cross-covariance.
#include "amb/icp/point_to_point.hpp"

#include <Eigen/SVD>

namespace amb {

bool PointToPointSystem::solve(Matrix4 &step) const {
    if (pairs_ < 3 || !(weight_sum_ > 0.0)) return false;
    const double n = weight_sum_;
    const Eigen::Vector3d s_mean = source_sum_ / n, d_mean = target_sum_ / n;
    const Eigen::Matrix3d h = cross_sum_ - n * s_mean * d_mean.transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sigma = svd.singularValues();
    // Collinear (or coincident) sources leave a rotation about their line free: the second singular value
    // vanishes.
    if (!(sigma(1) > 1e-12 * sigma(0))) return false;
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
    const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
    step = Matrix4::Identity();
    step.topLeftCorner<3, 3>() = r;
    // In absolute coordinates: t = (d_origin + d_mean) - R (s_origin + s_mean).
    step.topRightCorner<3, 1>() = (target_origin_ + d_mean) - r * (origin_ + s_mean);
    return true;
}

}  // namespace amb
