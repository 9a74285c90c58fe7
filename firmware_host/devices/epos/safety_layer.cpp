// safety_layer.cpp: joint limits before and after homing, and the latched halt.
#include "devices/epos/safety_layer.hpp"

#include <cmath>
#include <cstdio>

namespace amb::host::epos {

SafetyLayer::SafetyLayer(const std::vector<JointConfig> &joints)
    : joints_(joints), offsets_rad_(joints.size(), 0.0) {
    for (const JointConfig &j : joints_) units_.emplace_back(j);
}

void SafetyLayer::set_homed(const std::vector<double> &offsets_rad) {
    if (offsets_rad.size() != joints_.size()) return;
    offsets_rad_ = offsets_rad;
    homed_ = true;
}

void SafetyLayer::clear_homing() {
    homed_ = false;
    offsets_rad_.assign(joints_.size(), 0.0);
}

JointRange SafetyLayer::allowed_range(std::size_t joint) const {
    // Sec. 5.1.1: before homing only the exploratory joint space is certain to be inside the limits.
    return homed_ ? joints_[joint].limits : joints_[joint].exploratory_limits();
}

Status SafetyLayer::check_command(const double *targets_rad, const double *speeds_rad_s) const {
    char text[256];
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const JointRange range = allowed_range(i);
        if (!std::isfinite(targets_rad[i]) || !range.contains(targets_rad[i])) {
            std::snprintf(text, sizeof text, "joint %zu (%s): target %.6g rad is outside the %s [%.6g, %.6g] rad", i,
                          joints_[i].name.c_str(), targets_rad[i], homed_ ? "joint limits" : "exploratory joint space",
                          range.lower_rad, range.upper_rad);
            return Status::error(Status::Code::out_of_limits, text);
        }
        if (speeds_rad_s && !(speeds_rad_s[i] > 0.0)) {
            std::snprintf(text, sizeof text, "joint %zu (%s): speed %.6g rad/s must be > 0", i, joints_[i].name.c_str(),
                          speeds_rad_s[i]);
            return Status::error(Status::Code::invalid_argument, text);
        }
    }
    return Status::ok();
}

std::int32_t SafetyLayer::ticks_from_robot_rad(std::size_t joint, double angle_rad) const {
    return units_[joint].ticks_from_rad(angle_rad - offsets_rad_[joint]);
}

double SafetyLayer::robot_rad_from_ticks(std::size_t joint, std::int32_t ticks) const {
    return units_[joint].rad_from_ticks(ticks) + offsets_rad_[joint];
}

bool SafetyLayer::target_allowed(std::size_t joint, std::int32_t target_ticks) const {
    if (joint >= joints_.size()) return false;
    const JointRange range = allowed_range(joint);
    // Ticks are rounded to the nearest: allow the half tick the rounding may add at either end.
    const double half_tick = 0.5 / units_[joint].ticks_per_rad();
    const double angle = robot_rad_from_ticks(joint, target_ticks);
    return angle >= range.lower_rad - half_tick && angle <= range.upper_rad + half_tick;
}

void SafetyLayer::halt(const std::string &reason) {
    if (halted_) return;
    halted_ = true;
    reason_ = reason;
}

void SafetyLayer::clear_halt() {
    halted_ = false;
    reason_.clear();
}

}  // namespace amb::host::epos
