// ConstantVelocity: a body turning and moving at a constant rate is predicted where it will be, scaled to
// the time since its last pose; before two poses, after reset() and across a long gap it does no harm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "constant_velocity.hpp"

using amb::host::ConstantVelocity;

namespace {

// A hand 0.8 m in front of the camera turning about an axis through it at 0.5 rad/s and drifting at 5 cm/s.
Eigen::Matrix4d pose_at(double t) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d(0.2, 1.0, 0.3).normalized()).toRotationMatrix();
    T.topRightCorner<3, 1>() = Eigen::Vector3d(0.05 * t, -0.02 * t, 0.8);
    return T;
}

double position_error_m(const Eigen::Matrix4d &a, const Eigen::Matrix4d &b) {
    return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

double angle_error_rad(const Eigen::Matrix4d &a, const Eigen::Matrix4d &b) {
    return Eigen::AngleAxisd(Eigen::Matrix3d(a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>())).angle();
}

}  // namespace

TEST(ConstantVelocity, PredictsTheNextFrameOfASteadyMotion) {
    ConstantVelocity motion;
    const double dt = 1.0 / 30;
    motion.observe(pose_at(0), 0);
    motion.observe(pose_at(dt), dt);
    const Eigen::Matrix4d predicted = motion.predict(pose_at(dt), 2 * dt);
    // The last pose alone would be 1.8 mm and 1 degree off; the prediction is second order in the motion.
    EXPECT_GT(position_error_m(pose_at(dt), pose_at(2 * dt)), 1.5e-3);
    EXPECT_LT(position_error_m(predicted, pose_at(2 * dt)), 1e-4);
    EXPECT_LT(angle_error_rad(predicted, pose_at(2 * dt)), 1e-9);
}

TEST(ConstantVelocity, ScalesTheMotionToTheTimeSinceTheLastPose) {
    ConstantVelocity motion;
    const double dt = 1.0 / 30;
    motion.observe(pose_at(0), 0);
    motion.observe(pose_at(dt), dt);
    const Eigen::Matrix4d two_frames_on = motion.predict(pose_at(dt), 3 * dt);   // a dropped frame
    EXPECT_LT(position_error_m(two_frames_on, pose_at(3 * dt)), 3e-4);
    EXPECT_LT(angle_error_rad(two_frames_on, pose_at(3 * dt)), 1e-9);
    // A long gap extrapolates no further than kMaxSteps frames.
    const Eigen::Matrix4d long_gap = motion.predict(pose_at(dt), 100 * dt);
    const Eigen::Matrix4d capped = motion.predict(pose_at(dt), (1 + ConstantVelocity::kMaxSteps) * dt);
    EXPECT_LT(position_error_m(long_gap, capped), 1e-12);
}

TEST(ConstantVelocity, WithoutTwoPosesOrAfterResetTheGuessIsTheLastPose) {
    ConstantVelocity motion;
    EXPECT_TRUE(motion.predict(pose_at(0.5), 1.0).isApprox(pose_at(0.5)));
    motion.observe(pose_at(0), 0);
    EXPECT_TRUE(motion.predict(pose_at(0), 0.1).isApprox(pose_at(0)));
    motion.observe(pose_at(0.1), 0.1);
    motion.reset();
    EXPECT_TRUE(motion.predict(pose_at(0.1), 0.2).isApprox(pose_at(0.1)));
    // Two poses at one time (a camera without a clock): one frame's motion.
    motion.observe(pose_at(0), 0);
    motion.observe(pose_at(0.1), 0);
    EXPECT_LT(position_error_m(motion.predict(pose_at(0.1), 0), pose_at(0.2)), 1e-3);
}
