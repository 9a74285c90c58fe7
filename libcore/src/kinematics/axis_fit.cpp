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
    if (c.angles_from_readings != 0 && c.angles_from_readings != 1)
        return why.fail(AMB_E_INVALID_ARGUMENT, "angles_from_readings %d must be 0 or 1", c.angles_from_readings);
    return AMB_OK;
}

void AxisFit::lay_out(MemoryLayout &layout, const Config &c, AxisFit *self) {
    Sample *samples = layout.take<Sample>(static_cast<std::size_t>(c.max_poses));
    double *motion = layout.take<double>(static_cast<std::size_t>(c.max_poses));
    double *residual = layout.take<double>(static_cast<std::size_t>(c.max_poses));
    if (self) {
        self->samples_ = samples;
        self->motion_ = motion;
        self->residual_ = residual;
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
        angle += 2.0 * M_PI * std::round((previous - angle) / (2.0 * M_PI));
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
    if (config_.angles_from_readings) refine_by_readings(reference, estimate);
}

namespace {

// The refinement's unknowns, as offsets from its start: the direction u0 + a e1 + b e2 (normalised), the
// point c0 + c e1 + d e2, the hand's pose at the first reading exp([r]x) R_0 and t_0 + s.
using Params = Eigen::Matrix<double, 10, 1>;
using Residual = Vector6;
// Weight of rotation against translation: a rotation error of 1 rad counts as 5 cm (a hand's half size).
constexpr double kRotationLever_m = 0.05;
constexpr int kMaxIterations = 20;

struct ReadingsScrew {
    Vec3 u0, c0, e1, e2, t0;
    Mat3 r0;

    Vec3 direction(const Params &x) const { return (u0 + x(0) * e1 + x(1) * e2).normalized(); }
    Vec3 point(const Params &x) const { return c0 + x(2) * e1 + x(3) * e2; }
    // The tracked pose (r, t) at phi less the one the screw predicts.
    Residual residual(const Params &x, const Mat3 &r, const Vec3 &t, double phi) const {
        const Vec3 c = point(x);
        const Mat3 turn = rotation_about(direction(x), phi);
        const Mat3 start = amb::transform_from_rotation_vector(x.segment<3>(4), Vec3::Zero()).topLeftCorner<3, 3>() * r0;
        Residual e;
        e.head<3>() = t - (turn * (t0 + x.segment<3>(7) - c) + c);
        e.tail<3>() = kRotationLever_m * rotation_log(r * (turn * start).transpose());
        return e;
    }
    // d residual / d x by central differences.
    Eigen::Matrix<double, 6, 10> jacobian(const Params &x, const Mat3 &r, const Vec3 &t, double phi) const {
        constexpr double h = 1e-7;
        Eigen::Matrix<double, 6, 10> j;
        for (int i = 0; i < 10; ++i) {
            Params step = Params::Zero();
            step(i) = h;
            j.col(i) = (residual(x + step, r, t, phi) - residual(x - step, r, t, phi)) / (2.0 * h);
        }
        return j;
    }
};

}  // namespace

void AxisFit::refine_by_readings(const Vec3 &reference, amb_axis_estimate &estimate) const {
    ReadingsScrew screw;
    screw.u0 = load_vec3(estimate.joint.direction);
    screw.c0 = load_vec3(estimate.joint.point);
    screw.e1 = screw.u0.unitOrthogonal();
    screw.e2 = screw.u0.cross(screw.e1);
    screw.r0 = rotation(0);
    screw.t0 = translation(0);
    const double first = samples_[0].reading;
    auto residual = [&](const Params &x, std::int32_t k) {
        return screw.residual(x, rotation(k), translation(k), samples_[k].reading - first);
    };
    // Huber weights about twice the median residual (residual_ is scratch for the median).
    auto scale = [&](const Params &x) {
        for (std::int32_t k = 0; k < count_; ++k) residual_[k] = residual(x, k).norm();
        std::nth_element(residual_, residual_ + count_ / 2, residual_ + count_);
        return std::max(2.0 * residual_[count_ / 2], 1e-6);
    };
    auto weight = [](double size, double s) { return size > s ? s / size : 1.0; };
    auto cost = [&](const Params &x, double s) {
        double sum = 0.0;
        for (std::int32_t k = 0; k < count_; ++k) {
            const double size = residual(x, k).norm();
            sum += weight(size, s) * size * size;
        }
        return sum;
    };

    Params x = Params::Zero();
    const double s = scale(x);
    const double start_cost = cost(x, s);
    Eigen::Matrix<double, 10, 10> normal = Eigen::Matrix<double, 10, 10>::Zero();
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        const double s_now = scale(x);
        normal.setZero();
        Params gradient = Params::Zero();
        for (std::int32_t k = 0; k < count_; ++k) {
            const Residual e = residual(x, k);
            const Eigen::Matrix<double, 6, 10> j = screw.jacobian(x, rotation(k), translation(k), samples_[k].reading - first);
            const double w = weight(e.norm(), s_now);
            normal += w * j.transpose() * j;
            gradient += w * j.transpose() * e;
        }
        const Params step = normal.ldlt().solve(-gradient);
        if (!step.allFinite()) return;
        x += step;
        if (step.norm() < 1e-12) break;
    }
    if (!x.allFinite() || !(cost(x, s) <= start_cost)) return;

    const Vec3 u = screw.direction(x);
    Vec3 c = screw.point(x);
    c += (reference - c).dot(u) * u;
    // Uncertainty: the weighted residuals' variance over the cost's curvature; the largest spread of the
    // direction's two and the point's two unknowns.
    const double n = count_;
    const double variance = cost(x, scale(x)) / std::max(6.0 * n - 10.0, 1.0);
    const Eigen::Matrix<double, 10, 10> covariance = variance * normal.ldlt().solve(Eigen::Matrix<double, 10, 10>::Identity());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> direction_spread(covariance.topLeftCorner<2, 2>());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> point_spread(covariance.block<2, 2>(2, 2));
    store_vec3(u, estimate.joint.direction);
    store_vec3(c, estimate.joint.point);
    estimate.direction_sigma_rad = std::sqrt(std::max(direction_spread.eigenvalues()(1), 0.0));
    estimate.point_sigma_m = std::sqrt(std::max(point_spread.eigenvalues()(1), 0.0));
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
