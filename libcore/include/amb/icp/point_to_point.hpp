// point_to_point.hpp: the closed-form point-to-point ICP step (Eq. 5.2).
//
// The rigid T minimising sum c |R s + t - d|^2 (each pair with a weight c: 1, or a robust loss's weight of
// its residual) rotates the centred sources onto the centred targets: with the weighted means and the
// cross-covariance H = sum c (s - s_mean)(d - d_mean)^T = U S V^T, R = V diag(1, 1, det(V U^T)) U^T (the sign
// keeps R a rotation, not a reflection) and t = d_mean - R s_mean (Arun et al. 1987; Umeyama 1991).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "amb/cloud/rigid_transform.hpp"

namespace amb {

class PointToPointSystem {
public:
    void add(const Eigen::Vector3f &source, const Eigen::Vector3f &target, double c = 1.0) {
        const Eigen::Vector3d s = source.cast<double>(), d = target.cast<double>();
        if (pairs_ == 0) origin_ = s, target_origin_ = d;  // sums about the first pair, for precision
        const Eigen::Vector3d a = s - origin_, b = d - target_origin_;
        source_sum_ += c * a;
        target_sum_ += c * b;
        cross_sum_ += c * a * b.transpose();
        weight_sum_ += c;
        ++pairs_;
    }
    std::int32_t pairs() const { return pairs_; }
    // The transform of Eq. 5.2; false for fewer than 3 pairs or sources that do not fix a rotation.
    bool solve(Matrix4 &step) const;

private:
    Eigen::Vector3d origin_ = Eigen::Vector3d::Zero(), target_origin_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d source_sum_ = Eigen::Vector3d::Zero(), target_sum_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cross_sum_ = Eigen::Matrix3d::Zero();
    double weight_sum_ = 0.0;
    std::int32_t pairs_ = 0;
};

}  // namespace amb
