// axis_fit.cpp: least-squares joint axis from all the tracked poses of a sweep (see axis_fit.hpp).
#include "amb/kinematics/axis_fit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace amb::kin {

int AxisFit::check_config(const Config &c, ErrorText &why) {
    if (c.max_poses < 3) return why.fail(AMB_E_INVALID_ARGUMENT, "max_poses %d must be >= 3", c.max_poses);
    if (!(c.min_rotation_rad >= 0.0) || !std::isfinite(c.min_rotation_rad))
        return why.fail(AMB_E_INVALID_ARGUMENT, "min_rotation_rad %g must be finite and >= 0", c.min_rotation_rad);
    return AMB_OK;
}

void AxisFit::lay_out(MemoryLayout &layout, const Config &c, AxisFit *self) {
    Sample *samples = layout.take<Sample>(static_cast<std::size_t>(c.max_poses));
    double *motion = layout.take<double>(static_cast<std::size_t>(c.max_poses));
    if (self) {
        self->samples_ = samples;
        self->motion_ = motion;
    }
}

Mat3 AxisFit::rotation(std::int32_t k) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(samples_[k].rotation);
}

Vec3 AxisFit::translation(std::int32_t k) const { return load_vec3(samples_[k].translation); }

int AxisFit::add(const Mat4 &T_cam_hand, double reading) {
    if (check_rigid(T_cam_hand, "T_cam_hand", error_) != AMB_OK) return AMB_E_INVALID_ARGUMENT;
    if (!std::isfinite(reading)) return error_.fail(AMB_E_INVALID_ARGUMENT, "reading %g is not finite", reading);
    if (count_ >= config_.max_poses)
        return error_.fail(AMB_E_CAPACITY, "pose %d exceeds max_poses %d", count_ + 1, config_.max_poses);
    Sample &s = samples_[count_++];
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.rotation) = T_cam_hand.topLeftCorner<3, 3>();
    store_vec3(T_cam_hand.topRightCorner<3, 1>(), s.translation);
    s.reading = reading;
    return AMB_OK;
}

double AxisFit::largest_rotation() const {
    const Mat3 first = rotation(0);
    double largest = 0.0;
    for (std::int32_t k = 1; k < count_; ++k) largest = std::max(largest, rotation_log(rotation(k) * first.transpose()).norm());
    return largest;
}

int AxisFit::solve(const Vec3 *reference, amb_axis_estimate &estimate) {
    if (count_ < 3) return error_.fail(AMB_E_STATE, "%d poses: the fit needs at least 3", count_);
    double lowest = samples_[0].reading, highest = lowest;
    Vec3 mean_position = Vec3::Zero();
    for (std::int32_t k = 0; k < count_; ++k) {
        lowest = std::min(lowest, samples_[k].reading);
        highest = std::max(highest, samples_[k].reading);
        mean_position += translation(k);
    }
    if (!(highest > lowest)) return error_.fail(AMB_E_STATE, "every reading is %g: the joint did not move", lowest);
    mean_position /= count_;
    const Vec3 near = reference ? *reference : mean_position;

    estimate = amb_axis_estimate{};
    estimate.poses = count_;
    estimate.joint.robot_joint = -1;
    estimate.joint.reference_position = samples_[0].reading;
    if (largest_rotation() < config_.min_rotation_rad)
        solve_prismatic(near, estimate);
    else
        solve_revolute(near, estimate);
    error_.clear();
    return AMB_OK;
}

void AxisFit::solve_revolute(const Vec3 &reference, amb_axis_estimate &estimate) const {
    const double n = count_;
    Mat3 sum_rotation = Mat3::Zero();
    Vec3 sum_translation = Vec3::Zero(), sum_hand_translation = Vec3::Zero();
    for (std::int32_t k = 0; k < count_; ++k) {
        const Mat3 r = rotation(k);
        sum_rotation += r;
        sum_translation += translation(k);
        sum_hand_translation += r.transpose() * translation(k);
    }
    // Direction: the leading eigenvector of S S^T. The eigenvalues sort ascending; the other two
    // eigenvectors span the plane perpendicular to the axis, where the position system is solved.
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(sum_rotation * sum_rotation.transpose());
    Vec3 u = eigen.eigenvectors().col(2);
    const Mat3 mean_rotation_t = sum_rotation.transpose() / n;  // M = mean of R_k^T
    const Vec3 rhs = sum_translation / n - mean_rotation_t.transpose() * (sum_hand_translation / n);
    Vec3 c = reference.dot(u) * u;
    double smallest_curvature = 1.0;
    for (int i = 0; i < 2; ++i) {
        const Vec3 e = eigen.eigenvectors().col(i);
        const double curvature = std::max(1.0 - eigen.eigenvalues()(i) / (n * n), 1e-300);  // of I - S S^T / N^2
        c += (e.dot(rhs) / curvature) * e;
        smallest_curvature = std::min(smallest_curvature, curvature);
    }

    // Uncertainty: the residuals' variance over the curvature of the cost, N (I - S S^T / N^2).
    const Vec3 mean_axis_in_hand = mean_rotation_t * u;
    const Vec3 mean_point_in_hand = mean_rotation_t * c - sum_hand_translation / n;
    double axis_residual = 0.0, point_residual = 0.0;
    for (std::int32_t k = 0; k < count_; ++k) {
        const Mat3 rt = rotation(k).transpose();
        axis_residual += (rt * u - mean_axis_in_hand).squaredNorm();
        point_residual += (rt * (c - translation(k)) - mean_point_in_hand).squaredNorm();
    }
    const double axis_variance = axis_residual / std::max(2.0 * n - 2.0, 1.0);
    const double point_variance = point_residual / std::max(3.0 * n - 5.0, 1.0);
    estimate.direction_sigma_rad = std::sqrt(axis_variance / (n * smallest_curvature));
    estimate.point_sigma_m = std::sqrt(point_variance / (n * smallest_curvature));

    // Each pose's angle about u from the first pose, unwrapped along the sweep, and its displacement along u.
    const Mat3 first_t = rotation(0).transpose();
    double previous = 0.0;
    for (std::int32_t k = 0; k < count_; ++k) {
        const Mat3 a = rotation(k) * first_t;
        const Vec3 sine_axis(a(2, 1) - a(1, 2), a(0, 2) - a(2, 0), a(1, 0) - a(0, 1));
        double angle = std::atan2(0.5 * u.dot(sine_axis), 0.5 * (a.trace() - 1.0));
        angle += 2.0 * kPi * std::round((previous - angle) / (2.0 * kPi));
        motion_[k] = previous = angle;
    }
    estimate.joint.type = AMB_JOINT_REVOLUTE;
    store_vec3(u, estimate.joint.direction);
    store_vec3(c, estimate.joint.point);
    orient_by_readings(motion_, estimate);
    u = load_vec3(estimate.joint.direction);

    // Pitch: the slope of the displacement along u against the angle.
    double mean_angle = 0.0, mean_shift = 0.0;
    for (std::int32_t k = 0; k < count_; ++k) {
        mean_angle += motion_[k] / n;
        mean_shift += u.dot(translation(k) - translation(0)) / n;
    }
    double cross = 0.0, spread = 0.0;
    for (std::int32_t k = 0; k < count_; ++k) {
        const double da = motion_[k] - mean_angle;
        cross += da * (u.dot(translation(k) - translation(0)) - mean_shift);
        spread += da * da;
    }
    estimate.pitch_m_per_rad = spread > 0.0 ? cross / spread : 0.0;
}

void AxisFit::solve_prismatic(const Vec3 &reference, amb_axis_estimate &estimate) const {
    const double n = count_;
    Vec3 mean = Vec3::Zero();
    for (std::int32_t k = 0; k < count_; ++k) mean += translation(k) / n;
    Mat3 scatter = Mat3::Zero();
    for (std::int32_t k = 0; k < count_; ++k) scatter += (translation(k) - mean) * (translation(k) - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
    const Vec3 u = eigen.eigenvectors().col(2);
    // Sec. 4.2.4.2: for a prismatic joint any tracked position is on the axis; the mean is used, moved
    // along the axis to the point nearest the reference.
    const Vec3 point = mean + (reference - mean).dot(u) * u;
    for (std::int32_t k = 0; k < count_; ++k) motion_[k] = u.dot(translation(k) - mean);

    const double across_variance =
        std::max(eigen.eigenvalues()(0) + eigen.eigenvalues()(1), 0.0) / std::max(2.0 * n - 4.0, 1.0);
    estimate.direction_sigma_rad = std::sqrt(across_variance / std::max(eigen.eigenvalues()(2), 1e-300));
    estimate.point_sigma_m = std::sqrt(across_variance / n);
    estimate.pitch_m_per_rad = 0.0;
    estimate.joint.type = AMB_JOINT_PRISMATIC;
    store_vec3(u, estimate.joint.direction);
    store_vec3(point, estimate.joint.point);
    orient_by_readings(motion_, estimate);
}

void AxisFit::orient_by_readings(double *motion, amb_axis_estimate &estimate) const {
    const double n = count_;
    double mean_reading = 0.0, mean_motion = 0.0;
    for (std::int32_t k = 0; k < count_; ++k) {
        mean_reading += samples_[k].reading / n;
        mean_motion += motion[k] / n;
    }
    double cross = 0.0, spread = 0.0;
    for (std::int32_t k = 0; k < count_; ++k) {
        cross += (samples_[k].reading - mean_reading) * (motion[k] - mean_motion);
        spread += (samples_[k].reading - mean_reading) * (samples_[k].reading - mean_reading);
    }
    double slope = cross / spread;
    if (slope < 0.0) {
        for (double &d : estimate.joint.direction) d = -d;
        for (std::int32_t k = 0; k < count_; ++k) motion[k] = -motion[k];
        mean_motion = -mean_motion;
        slope = -slope;
    }
    double lowest = motion[0], highest = motion[0], misfit = 0.0;
    for (std::int32_t k = 0; k < count_; ++k) {
        lowest = std::min(lowest, motion[k]);
        highest = std::max(highest, motion[k]);
        const double predicted = mean_motion + slope * (samples_[k].reading - mean_reading);
        misfit += (motion[k] - predicted) * (motion[k] - predicted);
    }
    estimate.motion_per_reading = slope;
    estimate.motion_range = highest - lowest;
    estimate.motion_rms = std::sqrt(misfit / std::max(n - 2.0, 1.0));
}

}  // namespace amb::kin
