// point_to_plane.hpp: the normal equations of one point-to-plane ICP step (Eq. 4.9, Low 2004).
//
// For a pair (s, d) with the target's unit normal n, the error after a small motion is
//     e = ((R s + t) - d) . n,  R ~ I + [w]x   =>   e ~ (s - d) . n + w . (s x n) + t . n,
// linear in x = (w, t). Summing c e^2 over the pairs, each with a weight c (1, or a robust loss's weight of
// its residual in iteratively reweighted least squares), gives the normal equations H x = -g with
// H = sum c J^T J, g = sum c J^T (s - d) . n and J = [(s x n)^T, n^T]. Points are taken relative to a pivot
// (the model's centroid) so that rotation and translation are well separated.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "amb/cloud/rigid_transform.hpp"

namespace amb {

class PointToPlaneSystem {
public:
    explicit PointToPlaneSystem(const Eigen::Vector3d &pivot) : pivot_(pivot.cast<float>()) {}

    // Eq. 4.9: one pair's row of the linearised least-squares problem, with weight c.
    void add(const Eigen::Vector3f &source, const Eigen::Vector3f &target, const Eigen::Vector3f &normal,
             double c = 1.0) {
        const Eigen::Vector3f s = source - pivot_;
        const double error = (source - target).dot(normal);
        const Eigen::Vector3f moment = s.cross(normal);
        const double j[6] = {moment.x(), moment.y(), moment.z(), normal.x(), normal.y(), normal.z()};
        // The upper triangle of J^T J, row by row.
        double *h = hessian_;
        for (int r = 0; r < 6; ++r)
            for (int k = r; k < 6; ++k) *h++ += c * j[r] * j[k];
        for (int r = 0; r < 6; ++r) gradient_[r] += c * j[r] * error;
        squared_error_ += c * error * error;
        ++pairs_;
    }

    std::int32_t pairs() const { return pairs_; }
    // Weighted sum of the squared point-to-plane errors of the pairs added (before the step).
    double squared_error() const { return squared_error_; }

    // The motion that minimises the linearised problem, as a transform of the source frame; false when the
    // pairs leave a motion unconstrained.
    bool solve(Matrix4 &step) const;

private:
    Eigen::Vector3f pivot_;
    double hessian_[21] = {};  // the upper triangle of H, row by row
    double gradient_[6] = {};
    double squared_error_ = 0.0;
    std::int32_t pairs_ = 0;
};

}  // namespace amb
