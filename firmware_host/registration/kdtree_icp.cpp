// kdtree_icp.cpp: nearest neighbours by FLANN, steps by libcore (Eq. 5.2, Eq. 4.9), gates and weights as the
// header says.
#include "kdtree_icp.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "amb/cloud/rigid_transform.hpp"
#include "amb/icp/point_to_plane.hpp"
#include "amb/icp/point_to_point.hpp"

namespace amb::host {
namespace {

constexpr std::size_t kSpacingSamples = 2000;  // target points whose nearest neighbour fixes the spacing

bool finite_row(const float *row) { return std::isfinite(row[0]) && std::isfinite(row[1]) && std::isfinite(row[2]); }

// Tukey's biweight of residual r at gate g: (1 - (r / g)^2)^2 inside the gate, 0 beyond.
double tukey_weight(double r, double g) {
    const double u = r / g;
    return std::abs(u) < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;
}

}  // namespace

KdTreeIcp::KdTreeIcp(const KdTreeIcpOptions &options) : options_(options) {}
KdTreeIcp::~KdTreeIcp() = default;

Status KdTreeIcp::set_target(const PointCloud &target) {
    const KdTreeIcpOptions &o = options_;
    const bool gates_ok = o.max_distance_m >= 0 && o.min_distance_m >= 0 && o.coarse_gate_spacings > 0 &&
                          o.fine_gate_spacings > 0 &&
                          std::isfinite(o.max_distance_m + o.min_distance_m + o.coarse_gate_spacings + o.fine_gate_spacings);
    if (!gates_ok || o.max_iterations < 1 || o.normal_neighbours < 3 || !(o.converged_relative_residual >= 0))
        return Status::error(Status::Code::invalid_argument,
                             "ICP options out of range: gates >= 0, gate spacings > 0, max_iterations >= 1, "
                             "normal_neighbours >= 3, converged_relative_residual >= 0");
    if (!target.normals.empty() && target.normals.size() != target.points.size())
        return Status::error(Status::Code::invalid_argument, "the target has normals for only some points");
    const bool with_normals = !target.normals.empty();
    target_points_.clear();
    target_normals_.clear();
    for (std::size_t i = 0; i < target.size(); ++i) {
        const float *point = &target.points[3 * i];
        const float *normal = with_normals ? &target.normals[3 * i] : nullptr;
        if (!finite_row(point) || (normal && (!finite_row(normal) || Eigen::Map<const Eigen::Vector3f>(normal).norm() == 0.0f)))
            continue;
        target_points_.insert(target_points_.end(), point, point + 3);
        if (normal) {
            const Eigen::Vector3f unit = Eigen::Map<const Eigen::Vector3f>(normal).normalized();
            target_normals_.insert(target_normals_.end(), unit.data(), unit.data() + 3);
        }
    }
    target_invalid_ = target.size() - target_points_.size() / 3;
    if (target_points_.size() / 3 < 6)
        return Status::error(Status::Code::invalid_argument, "the target has fewer than 6 valid points (" +
                                                                 std::to_string(target_invalid_) + " not finite)");
    index_ = std::make_unique<flann::Index<flann::L2<float>>>(
        flann::Matrix<float>(target_points_.data(), target_points_.size() / 3, 3), flann::KDTreeSingleIndexParams(10));
    index_->buildIndex();
    target_spacing_m_ = measure_target_spacing();
    if (!(target_spacing_m_ > 0) && (options_.max_distance_m == 0 || options_.min_distance_m == 0))
        return Status::error(Status::Code::invalid_argument,
                             "the target's points coincide, so its point spacing gives no gates: set max_distance_m and min_distance_m");
    if (options_.method == IcpMethod::point_to_plane && target_normals_.empty()) estimate_target_normals();
    return Status::ok();
}

double KdTreeIcp::measure_target_spacing() const {
    // The median over evenly strided target points of the distance to their nearest other point.
    const std::size_t n = target_points_.size() / 3, stride = std::max<std::size_t>(1, n / kSpacingSamples);
    std::vector<float> queries;
    for (std::size_t i = 0; i < n; i += stride) queries.insert(queries.end(), &target_points_[3 * i], &target_points_[3 * i] + 3);
    const std::size_t m = queries.size() / 3;
    std::vector<std::size_t> indices(2 * m);
    std::vector<float> distances(2 * m);
    flann::Matrix<std::size_t> index_matrix(indices.data(), m, 2);
    flann::Matrix<float> distance_matrix(distances.data(), m, 2);
    index_->knnSearch(flann::Matrix<float>(queries.data(), m, 3), index_matrix, distance_matrix, 2,
                      flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
    std::vector<float> nearest(m);
    for (std::size_t i = 0; i < m; ++i) nearest[i] = distances[2 * i + 1];  // the first is the point itself
    std::nth_element(nearest.begin(), nearest.begin() + m / 2, nearest.end());
    return std::sqrt(double(nearest[m / 2]));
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

std::vector<double> KdTreeIcp::gates() const {
    const double coarse = options_.max_distance_m > 0 ? options_.max_distance_m : options_.coarse_gate_spacings * target_spacing_m_;
    const double fine = options_.min_distance_m > 0 ? options_.min_distance_m : options_.fine_gate_spacings * target_spacing_m_;
    std::vector<double> gates{coarse};
    while (gates.back() > fine * (1 + 1e-9)) gates.push_back(std::max(fine, gates.back() / 2));
    return gates;
}

Status KdTreeIcp::align(const PointCloud &source, const Eigen::Matrix4d &T_init, RegistrationResult &result) {
    if (!index_) return Status::error(Status::Code::invalid_argument, "align before set_target");
    if (!amb::is_rigid_transform(T_init)) return Status::error(Status::Code::invalid_argument, "the initial transform is not rigid");
    source_points_.clear();
    for (std::size_t i = 0; i < source.size(); ++i)
        if (finite_row(&source.points[3 * i])) source_points_.insert(source_points_.end(), &source.points[3 * i], &source.points[3 * i] + 3);
    const std::size_t n = source_points_.size() / 3;
    result = RegistrationResult{};
    result.source_points_used = n;
    result.source_points_invalid = source.size() - n;
    result.point_spacing_m = target_spacing_m_;
    if (n < 6)
        return Status::error(Status::Code::invalid_argument, "the source has fewer than 6 valid points (" +
                                                                 std::to_string(result.source_points_invalid) + " not finite)");
    moved_.resize(3 * n);
    nearest_.resize(n);
    distances_sq_.resize(n);
    source_centroid_.setZero();
    for (std::size_t i = 0; i < n; ++i) source_centroid_ += Eigen::Map<const Eigen::Vector3f>(&source_points_[3 * i]).cast<double>();
    source_centroid_ /= double(n);
    result.gates_m = gates();
    Eigen::Matrix4d T = T_init;
    for (const double gate : result.gates_m)
        if (const Status status = run_stage(gate, T, result); !status) return status;
    return Status::ok();
}

Status KdTreeIcp::run_stage(double gate_m, Eigen::Matrix4d &T, RegistrationResult &result) {
    const std::size_t n = source_points_.size() / 3;
    const double gate_sq = gate_m * gate_m;
    const bool robust = options_.loss == RobustLoss::tukey;
    result.converged = false;
    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
        const Eigen::Matrix3f r = T.topLeftCorner<3, 3>().cast<float>();
        const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
        for (std::size_t i = 0; i < n; ++i)
            Eigen::Vector3f::Map(&moved_[3 * i]) = r * Eigen::Map<const Eigen::Vector3f>(&source_points_[3 * i]) + t;
        // The nearest target point within the gate: a search bounded by the gate gives up early on the
        // source points the target never saw (FLANN marks them with an infinite distance).
        flann::Matrix<std::size_t> nearest(nearest_.data(), n, 1);
        flann::Matrix<float> distances(distances_sq_.data(), n, 1);
        flann::SearchParams within_gate(flann::FLANN_CHECKS_UNLIMITED);
        within_gate.max_neighbors = 1;
        within_gate.sorted = false;
        index_->radiusSearch(flann::Matrix<float>(moved_.data(), n, 3), nearest, distances, float(gate_sq), within_gate);
        const Eigen::Vector3d pivot = T.topLeftCorner<3, 3>() * source_centroid_ + T.topRightCorner<3, 1>();
        amb::PointToPlaneSystem plane(pivot);
        amb::PointToPointSystem point;
        double squared = 0;
        std::size_t inliers = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!(distances_sq_[i] <= gate_sq)) continue;
            const Eigen::Map<const Eigen::Vector3f> s(&moved_[3 * i]), d(&target_points_[3 * nearest_[i]]);
            const double apart = std::sqrt(double(distances_sq_[i]));
            const double weight = robust ? tukey_weight(apart, gate_m) : 1.0;
            double residual = apart;
            if (options_.method == IcpMethod::point_to_plane) {
                const Eigen::Map<const Eigen::Vector3f> normal(&target_normals_[3 * nearest_[i]]);
                residual = (s - d).dot(normal);
                if (weight > 0) plane.add(s, d, normal, weight);
            } else if (weight > 0) {
                point.add(s, d, weight);  // Eq. 5.2
            }
            squared += residual * residual;
            ++inliers;
        }
        ++result.iterations;
        const double previous_fraction = result.inlier_fraction, previous_residual = result.residual_m;
        result.inlier_fraction = double(inliers) / double(n);
        result.residual_m = inliers ? std::sqrt(squared / double(inliers)) : 0.0;
        // Settled: as many pairs within the gate as the iteration before, and their residual changed by a
        // relative converged_relative_residual or less.
        if (iteration > 1 && result.inlier_fraction == previous_fraction &&
            std::abs(result.residual_m - previous_residual) <= options_.converged_relative_residual * previous_residual) {
            result.converged = true;
            break;
        }
        Eigen::Matrix4d step;
        const bool solved = options_.method == IcpMethod::point_to_plane ? plane.solve(step) : point.solve(step);
        if (!solved)
            return Status::error(Status::Code::fault, "ICP lost its matches at iteration " + std::to_string(iteration) +
                                                          " of the " + std::to_string(gate_m) + " m gate: " +
                                                          std::to_string(inliers) + " pairs within it");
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
