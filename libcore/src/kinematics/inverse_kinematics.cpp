// inverse_kinematics.cpp: damped-least-squares inverse kinematics to a camera-space target, within the
// joint limits (Sec. 4.2.4.3: "the robot is now able to plan movements ... in camera space").
//
// The error e = (p_target - p, w log(R_target R^T)) is the hand's position error and w times its rotation
// error, both in camera space. Joint i's column of the Jacobian at the hand, with its line (s_i, c_i)
// moved by the joints before it, is (s_i x (p - c_i), w s_i) for a revolute joint and (s_i, 0) for a
// prismatic one. A step dq = J^T (J J^T + lambda^2 I)^-1 e is the damped least-squares solution
// (Wampler 1986); J J^T is 6x6 whatever the number of joints. A joint at a limit that the error's gradient
// would push further out is held for that step; the others take the step, clamped to their limits.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "amb/kinematics/chain.hpp"

namespace amb::kin {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct PoseError {
    Vector6 weighted;  // (position error, w * rotation error)
    double position_m;
    double rotation_rad;
};

PoseError pose_error(const Mat4 &target, const Mat4 &pose, double rotation_weight) {
    PoseError e;
    const Vec3 dp = target.topRightCorner<3, 1>() - pose.topRightCorner<3, 1>();
    const Vec3 dr = rotation_log(target.topLeftCorner<3, 3>() * pose.topLeftCorner<3, 3>().transpose());
    e.weighted << dp, rotation_weight * dr;
    e.position_m = dp.norm();
    e.rotation_rad = dr.norm();
    return e;
}

}  // namespace

int Chain::check_ik_request(const Mat4 &target, const double *lower, const double *upper, const amb_ik_options &o,
                            const double *readings) {
    if (const int status = check_readings(readings, "readings"); status != AMB_OK) return status;
    if (check_rigid(target, "T_cam_target", error_) != AMB_OK) return AMB_E_INVALID_ARGUMENT;
    if (!lower || !upper) return error_.fail(AMB_E_INVALID_ARGUMENT, "joint limits are NULL");
    for (std::int32_t i = 0; i < count_; ++i)
        if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i])
            return error_.fail(AMB_E_INVALID_ARGUMENT, "limits of robot joint %d, [%g, %g], are not a finite range", i,
                               lower[i], upper[i]);
    if (!(o.damping > 0.0) || !std::isfinite(o.damping))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "damping %g must be > 0", o.damping);
    if (!(o.rotation_weight_m >= 0.0) || !std::isfinite(o.rotation_weight_m))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "rotation_weight_m %g must be >= 0", o.rotation_weight_m);
    if (!(o.position_tolerance_m > 0.0) || !(o.rotation_tolerance_rad > 0.0))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "tolerances %g m, %g rad must be > 0", o.position_tolerance_m,
                           o.rotation_tolerance_rad);
    if (!(o.max_step > 0.0) || !std::isfinite(o.max_step))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "max_step %g must be > 0", o.max_step);
    if (o.max_iterations < 1)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "max_iterations %d must be >= 1", o.max_iterations);
    return AMB_OK;
}

int Chain::inverse(const Mat4 &target, const double *lower, const double *upper, const amb_ik_options &o,
                   double *readings, amb_ik_result *result) {
    if (const int status = check_ik_request(target, lower, upper, o, readings); status != AMB_OK) return status;
    const double w = o.rotation_weight_m;
    for (std::int32_t i = 0; i < count_; ++i) readings[i] = std::clamp(readings[i], lower[i], upper[i]);

    double best_cost = INFINITY;
    PoseError best{};
    std::int32_t iteration = 0;
    bool converged = false;
    for (;; ++iteration) {
        const Mat4 pose = propagate(readings);
        const PoseError e = pose_error(target, pose, w);
        const double cost = e.weighted.squaredNorm();
        if (cost < best_cost) {
            best_cost = cost;
            best = e;
            std::copy(readings, readings + count_, best_);
        }
        converged = e.position_m <= o.position_tolerance_m && (w == 0.0 || e.rotation_rad <= o.rotation_tolerance_rad);
        if (converged || iteration == o.max_iterations) break;
        take_step(pose, e.weighted, lower, upper, o, readings);
    }

    std::copy(best_, best_ + count_, readings);
    if (result) *result = amb_ik_result{iteration, best.position_m, best.rotation_rad};
    if (!converged)
        return error_.fail(AMB_E_NOT_CONVERGED, "no solution within %d iterations: %.3g m, %.3g rad from the target",
                           o.max_iterations, best.position_m, best.rotation_rad);
    error_.clear();
    return AMB_OK;
}

void Chain::take_step(const Mat4 &pose, const Vector6 &error, const double *lower, const double *upper,
                      const amb_ik_options &o, double *readings) {
    // Jacobian columns at the hand, in chain order (propagate() has just filled the prefixes).
    const Vec3 hand = pose.topRightCorner<3, 1>();
    for (std::int32_t i = 0; i < count_; ++i) {
        const Eigen::Map<const Mat4> before(prefix_ + 16 * i);
        const Vec3 s = before.topLeftCorner<3, 3>() * load_vec3(joints_[i].direction);
        Eigen::Map<Vector6> column(columns_ + 6 * i);
        if (joints_[i].type == AMB_JOINT_PRISMATIC) {
            column << s, Vec3::Zero();
        } else {
            const Vec3 c = before.topLeftCorner<3, 3>() * load_vec3(joints_[i].point) + before.topRightCorner<3, 1>();
            column << s.cross(hand - c), o.rotation_weight_m * s;
        }
        const std::int32_t r = joints_[i].robot_joint;
        held_[i] = lower[r] == upper[r];
    }

    // A joint at a limit whose gradient of the error, column . e, points out of its range is held for
    // this step; the others share the damped step, which is then clamped to the limits.
    Mat6 jjt = Mat6::Identity() * (o.damping * o.damping);
    for (std::int32_t i = 0; i < count_; ++i) {
        const Eigen::Map<const Vector6> column(columns_ + 6 * i);
        const std::int32_t r = joints_[i].robot_joint;
        const double descent = column.dot(error);
        held_[i] |= (readings[r] <= lower[r] && descent < 0.0) || (readings[r] >= upper[r] && descent > 0.0);
        if (!held_[i]) jjt.noalias() += column * column.transpose();
    }
    const Vector6 y = jjt.ldlt().solve(error);
    for (std::int32_t i = 0; i < count_; ++i)
        steps_[i] = held_[i] ? 0.0 : Eigen::Map<const Vector6>(columns_ + 6 * i).dot(y);

    double largest = 0.0;
    for (std::int32_t i = 0; i < count_; ++i) largest = std::max(largest, std::fabs(steps_[i]));
    const double scale = largest > o.max_step ? o.max_step / largest : 1.0;
    for (std::int32_t i = 0; i < count_; ++i) {
        const std::int32_t r = joints_[i].robot_joint;
        readings[r] = std::clamp(readings[r] + scale * steps_[i], lower[r], upper[r]);
    }
}

}  // namespace amb::kin
