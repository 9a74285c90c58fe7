// joint_units.cpp: ticks and motor rpm from joint units, through the encoder resolution, the gear ratio and,
// for a prismatic joint, the lead screw.
#include "config/joint_units.hpp"

#include <cmath>
#include <limits>

namespace amb::host {

namespace {
constexpr double two_pi = 6.283185307179586;

// The joint's motion, in its unit, while the gear's output turns once: a revolution, or one lead of the screw.
double motion_per_output_revolution(const JointConfig &joint) {
    return joint.type == JointType::prismatic ? joint.lead_m : two_pi;
}
}  // namespace

JointUnits::JointUnits(const JointConfig &joint)
    : ticks_per_rad_(static_cast<double>(joint.encoder_counts_per_rev) * joint.gear_ratio /
                     motion_per_output_revolution(joint)),
      rpm_per_rad_s_(60.0 * joint.gear_ratio / motion_per_output_revolution(joint)) {}

std::int32_t JointUnits::ticks_from_rad(double angle_rad) const {
    const double ticks = std::round(angle_rad * ticks_per_rad_);
    constexpr double lowest = std::numeric_limits<std::int32_t>::min();
    constexpr double highest = std::numeric_limits<std::int32_t>::max();
    if (std::isnan(ticks)) return 0;
    if (ticks < lowest) return std::numeric_limits<std::int32_t>::min();
    if (ticks > highest) return std::numeric_limits<std::int32_t>::max();
    return static_cast<std::int32_t>(ticks);
}

std::uint32_t JointUnits::motor_rpm_from_rad_s(double speed_rad_s) const {
    if (!(speed_rad_s > 0.0)) return 0;
    const double rpm = std::round(speed_rad_s * rpm_per_rad_s_);
    if (rpm < 1.0) return 1;
    if (rpm > std::numeric_limits<std::uint32_t>::max()) return std::numeric_limits<std::uint32_t>::max();
    return static_cast<std::uint32_t>(rpm);
}

}  // namespace amb::host
