// joint_model_motors.cpp: the drives' demands as moves of the joint model, the model's angles as ticks.
#include "devices/epos/joint_model_motors.hpp"

#include <algorithm>
#include <cmath>

#include "config/joint_units.hpp"

namespace amb::host::epos {

JointModelMotors::JointModelMotors(JointModel &model, const std::vector<JointConfig> &joints)
    : model_(model), angles_(joints.size(), 0.0), previous_angles_(joints.size(), 0.0) {
    motors_.reserve(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) motors_.emplace_back(*this, j, joints[j]);
}

void JointModelMotors::refresh(double now_s) {
    if (have_angles_ && now_s <= time_s_) return;
    std::swap(previous_angles_, angles_);
    previous_time_s_ = time_s_;
    have_previous_ = have_angles_;
    if (!model_.positions_at(now_s, angles_.data())) {
        failed_ = true;
        angles_ = previous_angles_;
    }
    time_s_ = now_s;
    have_angles_ = true;
}

JointModelMotors::Motor::Motor(JointModelMotors &owner, std::size_t joint, const JointConfig &config)
    : owner_(&owner), joint_(joint), ticks_per_rad_(JointUnits(config).ticks_per_rad()),
      max_speed_rad_s_(config.max_speed_rad_s), acceleration_rad_s2_(config.max_accel_rad_s2) {}

double JointModelMotors::Motor::velocity_ticks_s() const {
    const JointModelMotors &o = *owner_;
    if (!o.have_previous_ || o.time_s_ <= o.previous_time_s_) return 0.0;
    return (o.angles_[joint_] - o.previous_angles_[joint_]) * ticks_per_rad_ / (o.time_s_ - o.previous_time_s_);
}

bool JointModelMotors::Motor::at_rest() const {
    return demand_ == Demand::none || std::fabs(position_ticks() - target_ticks_) <= 1.0;
}

void JointModelMotors::Motor::forward(double target_ticks, double speed_rad_s) {
    if (!owner_->model_.move(joint_, target_ticks / ticks_per_rad_, speed_rad_s)) owner_->failed_ = true;
    target_ticks_ = target_ticks;
    speed_rad_s_ = speed_rad_s;
}

void JointModelMotors::Motor::move_to(double target_ticks, double velocity, double, double) {
    // Motor rpm are whole numbers: a speed rounded up past the joint's limit is the limit.
    const double speed = std::min(velocity / ticks_per_rad_, max_speed_rad_s_);
    if (demand_ == Demand::move && target_ticks == target_ticks_ && speed == speed_rad_s_) return;
    // A set-point where the joint already rests (the whole count nearest to it) moves nothing.
    const bool there = demand_ != Demand::move && at_rest() && std::fabs(target_ticks - position_ticks()) <= 0.5;
    demand_ = Demand::move;
    if (there) target_ticks_ = target_ticks, speed_rad_s_ = speed;
    else forward(target_ticks, speed);
}

void JointModelMotors::Motor::stop() {
    if (demand_ != Demand::move) return;  // at rest, or braking already
    // v^2 = 2 a d: where braking at the joint's acceleration limit ends, never past the target it was
    // moving to (the model's profile brakes in time for that target anyway).
    const double here = position_ticks(), velocity = velocity_ticks_s();
    const double braking = velocity * std::fabs(velocity) / (2.0 * acceleration_rad_s2_ * ticks_per_rad_);
    const double end = std::clamp(here + braking, std::min(here, target_ticks_), std::max(here, target_ticks_));
    demand_ = Demand::stop;
    forward(end, max_speed_rad_s_);
}

}  // namespace amb::host::epos
