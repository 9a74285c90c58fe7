// constant_velocity.hpp: where a tracked body will be, from its last two tracked poses, as if it kept the
// motion between them: the tracker's starting guess for a hand that moves (or rings after a move) by more
// per frame than the ICP's basin comfortably holds.
//
// The motion between the last two poses, dT = T_last T_before^-1 (in the camera frame), is scaled to the
// time since the last, s = (t - t_last) / (t_last - t_before): its rotation angle by s, its translation
// by s (first order in the motion, which is small between frames), s at most kMaxSteps so that a long gap
// does not throw the guess far. Until two poses are seen, and after reset(), the guess is the last pose.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>

namespace amb::host {

class ConstantVelocity {
public:
    static constexpr double kMaxSteps = 3.0;

    // Forgets the motion: the next pose is a known one (start, restore, set_pose) or the body was lost.
    void reset() { poses_ = 0; }

    void observe(const Eigen::Matrix4d &T, double time_s) {
        before_ = last_, before_time_s_ = last_time_s_;
        last_ = T, last_time_s_ = time_s;
        poses_ = std::min(poses_ + 1, 2);
    }

    Eigen::Matrix4d predict(const Eigen::Matrix4d &last, double time_s) const {
        if (poses_ < 2) return last;
        const double step = last_time_s_ - before_time_s_;
        const double s = step > 0 ? std::clamp((time_s - last_time_s_) / step, 0.0, kMaxSteps) : 1.0;
        const Eigen::Matrix4d motion = last_ * before_.inverse();
        const Eigen::AngleAxisd turn(Eigen::Matrix3d(motion.topLeftCorner<3, 3>()));
        Eigen::Matrix4d scaled = Eigen::Matrix4d::Identity();
        scaled.topLeftCorner<3, 3>() = Eigen::AngleAxisd(s * turn.angle(), turn.axis()).toRotationMatrix();
        scaled.topRightCorner<3, 1>() = s * motion.topRightCorner<3, 1>();
        return scaled * last;
    }

private:
    Eigen::Matrix4d last_ = Eigen::Matrix4d::Identity(), before_ = Eigen::Matrix4d::Identity();
    double last_time_s_ = 0.0, before_time_s_ = 0.0;
    int poses_ = 0;
};

}  // namespace amb::host
