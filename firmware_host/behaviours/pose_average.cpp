// pose_average.cpp: averaging rigid poses (chordal mean of the rotations, projected back onto SO(3)).
#include "pose_average.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

namespace amb::host {

std::array<double, 16> average_pose(const std::vector<std::array<double, 16>> &poses) {
    std::array<double, 16> mean{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    if (poses.empty()) return mean;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Zero();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    for (const std::array<double, 16> &p : poses) {
        const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> m(p.data());
        rotation += m.topLeftCorner<3, 3>();
        translation += m.topRightCorner<3, 1>();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> out(mean.data());
    out.topLeftCorner<3, 3>() = svd.matrixU() * d * svd.matrixV().transpose();
    out.topRightCorner<3, 1>() = translation / static_cast<double>(poses.size());
    return mean;
}

}  // namespace amb::host
