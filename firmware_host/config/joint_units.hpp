// joint_units.hpp: a joint's positions and speeds in the units of its EPOS (encoder ticks, motor rpm).
//
// The encoder sits on the motor, before the gear: one revolution of the gear's output is gear_ratio motor
// revolutions of encoder_counts_per_rev quadrature counts each. That output is the joint itself for a
// revolute joint (2 pi rad) and a lead screw for a prismatic one (lead_m metres). EPOS profile velocities
// are motor revolutions per minute and profile accelerations motor rpm per second.
//
// "rad" in the names below is the joint's unit, as in JointConfig: metres for a prismatic joint.
#pragma once

#include <cstdint>

#include "config/robot_config.hpp"

namespace amb::host {

class JointUnits {
public:
    explicit JointUnits(const JointConfig &joint);

    double ticks_per_rad() const { return ticks_per_rad_; }

    // ticks = position / p * counts_per_rev * gear_ratio, p the motion per output revolution (2 pi rad, or
    // lead_m), rounded to the nearest tick, saturated to the int32 range of the EPOS position objects
    // (NaN gives 0; the safety layer refuses it first).
    std::int32_t ticks_from_rad(double angle_rad) const;
    double rad_from_ticks(std::int32_t ticks) const { return ticks / ticks_per_rad_; }

    // rpm = speed / p * 60 * gear_ratio, rounded to the nearest rpm, at least 1 for a positive speed.
    std::uint32_t motor_rpm_from_rad_s(double speed_rad_s) const;
    double rad_s_from_motor_rpm(std::uint32_t rpm) const { return rpm / rpm_per_rad_s_; }

private:
    double ticks_per_rad_;
    double rpm_per_rad_s_;
};

}  // namespace amb::host
