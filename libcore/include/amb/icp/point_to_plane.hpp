// point_to_plane.hpp: the normal equations of one point-to-plane ICP step (Eq. 4.9, Low 2004).
//
// For a pair (s, d) with the target's unit normal n, the error after a small motion is
//     e = ((R s + t) - d) . n,  R ~ I + [w]x   =>   e ~ (s - d) . n + w . (s x n) + t . n,
// linear in x = (w, t). Summing e^2 over the pairs gives the normal equations H x = -g with
// H = sum J^T J, g = sum J^T (s - d) . n and J = [(s x n)^T, n^T]. Points are taken relative to a pivot (the
// model's centroid) so that rotation and translation are well separated.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "amb/cloud/rigid_transform.hpp"

namespace amb {

class PointToPlaneSystem {
public:
    explicit PointToPlaneSystem(const Eigen::Vector3d &pivot) : pivot_(pivot.cast<float>()) {}

    // Eq. 4.9: one pair's row of the linearised least-squares problem.
    void add(const Eigen::Vector3f &source, const Eigen::Vector3f &target, const Eigen::Vector3f &normal) {
        const Eigen::Vector3f s = source - pivot_;
        const float error = (source - target).dot(normal);
        Eigen::Matrix<double, 6, 1> j;
        j << s.cross(normal).cast<double>(), normal.cast<double>();
        hessian_.selfadjointView<Eigen::Upper>().rankUpdate(j);
        gradient_ += j * double(error);
        squared_error_ += double(error) * error;
        ++pairs_;
    }

    std::int32_t pairs() const { return pairs_; }
    // Sum of the squared point-to-plane errors of the pairs added (before the step).
    double squared_error() const { return squared_error_; }

    // The motion that minimises the linearised problem, as a transform of the source frame; false when the
    // pairs leave a motion unconstrained.
    bool solve(Matrix4 &step) const;

private:
    Eigen::Vector3f pivot_;
    Eigen::Matrix<double, 6, 6> hessian_ = Eigen::Matrix<double, 6, 6>::Zero();  // upper triangle
    Eigen::Matrix<double, 6, 1> gradient_ = Eigen::Matrix<double, 6, 1>::Zero();
    double squared_error_ = 0.0;
    std::int32_t pairs_ = 0;
};

}  // namespace amb
