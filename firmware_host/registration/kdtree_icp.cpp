// kdtree_icp.cpp: nearest neighbours by FLANN, steps by libcore (Eq. 5.2, Eq. 4.9).
#include "kdtree_icp.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "amb/cloud/rigid_transform.hpp"
#include "amb/icp/point_to_plane.hpp"
#include "amb/icp/point_to_point.hpp"

namespace amb::host {

KdTreeIcp::KdTreeIcp(const KdTreeIcpOptions &options) : options_(options) {}
KdTreeIcp::~KdTreeIcp() = default;

Status KdTreeIcp::set_target(const PointCloud &target) {
    if (target.size() < 6) return Status::error(Status::Code::invalid_argument, "the target has fewer than 6 points");
    if (!target.normals.empty() && target.normals.size() != target.points.size())
        return Status::error(Status::Code::invalid_argument, "the target has normals for only some points");
    target_points_ = target.points;
    target_normals_ = target.normals;
    index_ = std::make_unique<flann::Index<flann::L2<float>>>(flann::Matrix<float>(target_points_.data(), target.size(), 3),
                                                             flann::KDTreeSingleIndexParams(10));
    index_->buildIndex();
    if (options_.method == IcpMethod::point_to_plane && target_normals_.empty()) estimate_target_normals();
    return Status::ok();
}

void KdTreeIcp::estimate_target_normals() {
    // The normal of a point: the direction of least spread of its neighbours (the covariance's smallest
    // eigenvector). Its sign does not matter to the point-to-plane distance.
    const std::size_t n = target_points_.size() / 3, k = static_cast<std::size_t>(options_.normal_neighbours);
    std::vector<std::size_t> indices(n * k);
    std::vector<float> distances(n * k);
    flann::Matrix<std::size_t> index_matrix(indices.data(), n, k);
    flann::Matrix<float> distance_matrix(distances.data(), n, k);
    index_->knnSearch(flann::Matrix<float>(target_points_.data(), n, 3), index_matrix, distance_matrix, k,
                      flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
    target_normals_.assign(3 * n, 0.0f);
    for (std::size_t i = 0; i < n; ++i) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (std::size_t j = 0; j < k; ++j) mean += Eigen::Map<const Eigen::Vector3f>(&target_points_[3 * indices[i * k + j]]).cast<double>();
        mean /= double(k);
        Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
        for (std::size_t j = 0; j < k; ++j) {
            const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3f>(&target_points_[3 * indices[i * k + j]]).cast<double>() - mean;
            covariance += d * d.transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
        Eigen::Vector3f::Map(&target_normals_[3 * i]) = solver.eigenvectors().col(0).cast<float>();
    }
}

Status KdTreeIcp::align(const PointCloud &source, const Eigen::Matrix4d &T_init, RegistrationResult &result) {
    if (!index_) return Status::error(Status::Code::invalid_argument, "align before set_target");
    const std::size_t n = source.size();
    if (n < 6) return Status::error(Status::Code::invalid_argument, "the source has fewer than 6 points");
    if (!amb::is_rigid_transform(T_init)) return Status::error(Status::Code::invalid_argument, "the initial transform is not rigid");
    moved_.resize(3 * n);
    nearest_.resize(n);
    distances_sq_.resize(n);
    result = RegistrationResult{};
    Eigen::Matrix4d T = T_init;
    const double max_distance_sq = options_.max_distance_m * options_.max_distance_m;
    Eigen::Vector3d source_centroid = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) source_centroid += Eigen::Map<const Eigen::Vector3f>(&source.points[3 * i]).cast<double>();
    source_centroid /= double(n);
    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
        const Eigen::Matrix3f r = T.topLeftCorner<3, 3>().cast<float>();
        const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
        for (std::size_t i = 0; i < n; ++i)
            Eigen::Vector3f::Map(&moved_[3 * i]) = r * Eigen::Map<const Eigen::Vector3f>(&source.points[3 * i]) + t;
        flann::Matrix<std::size_t> nearest(nearest_.data(), n, 1);
        flann::Matrix<float> distances(distances_sq_.data(), n, 1);
        index_->knnSearch(flann::Matrix<float>(moved_.data(), n, 3), nearest, distances, 1,
                          flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
        const Eigen::Vector3d pivot = T.topLeftCorner<3, 3>() * source_centroid + T.topRightCorner<3, 1>();
        amb::PointToPlaneSystem plane(pivot);
        amb::PointToPointSystem point;
        double squared = 0;
        std::size_t inliers = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (distances_sq_[i] > max_distance_sq) continue;
            const Eigen::Map<const Eigen::Vector3f> s(&moved_[3 * i]), d(&target_points_[3 * nearest_[i]]);
            if (options_.method == IcpMethod::point_to_plane) {
                const Eigen::Map<const Eigen::Vector3f> normal(&target_normals_[3 * nearest_[i]]);
                plane.add(s, d, normal);
                squared += std::pow((s - d).dot(normal), 2);
            } else {
                point.add(s, d);  // Eq. 5.2
                squared += distances_sq_[i];
            }
            ++inliers;
        }
        result.iterations = iteration;
        result.inlier_fraction = double(inliers) / double(n);
        result.residual_m = inliers ? std::sqrt(squared / double(inliers)) : 0.0;
        Eigen::Matrix4d step;
        const bool solved = options_.method == IcpMethod::point_to_plane ? plane.solve(step) : point.solve(step);
        if (!solved)
            return Status::error(Status::Code::fault, "ICP lost its matches at iteration " + std::to_string(iteration) + ": " +
                                                          std::to_string(inliers) + " pairs within " +
                                                          std::to_string(options_.max_distance_m) + " m");
        T = step * T;
        result.T_target_source = T;
        const double moved = (step.topLeftCorner<3, 3>() * pivot + step.topRightCorner<3, 1>() - pivot).norm();
        if (amb::rotation_angle(step) < options_.converged_rotation_rad && moved < options_.converged_translation_m) {
            result.converged = true;
            break;
        }
    }
    return Status::ok();
}

}  // namespace amb::host
