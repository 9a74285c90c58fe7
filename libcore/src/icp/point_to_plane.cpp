// point_to_plane.cpp: solving the linearised point-to-plane step (Eq. 4.9, Low 2004).
#include "amb/icp/point_to_plane.hpp"

#include <Eigen/Cholesky>

namespace amb {

bool PointToPlaneSystem::solve(Matrix4 &step) const {
    if (pairs_ < 6) return false;
    Eigen::Matrix<double, 6, 6> h;
    const double *upper = hessian_;
    for (int r = 0; r < 6; ++r)
        for (int c = r; c < 6; ++c) h(r, c) = h(c, r) = *upper++;
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(h);
    const Eigen::Matrix<double, 6, 1> pivots = ldlt.vectorD().cwiseAbs();
    // An unconstrained motion shows as a vanishing pivot (relative to the largest).
    if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-10 * pivots.maxCoeff())) return false;
    const Eigen::Matrix<double, 6, 1> x = ldlt.solve(-Eigen::Map<const Eigen::Matrix<double, 6, 1>>(gradient_));
    // Low (2004) linearises the rotation to solve for it; the step itself is applied as the exact rotation
    // of that rotation vector, about the pivot: p -> R (p - c) + c + t.
    const Eigen::Vector3d c = pivot_.cast<double>();
    step = transform_from_rotation_vector(x.head<3>(), Eigen::Vector3d::Zero());
    step.topRightCorner<3, 1>() = c + x.tail<3>() - step.topLeftCorner<3, 3>() * c;
    return true;
}

}  // namespace amb
