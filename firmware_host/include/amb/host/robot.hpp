// robot.hpp: what every behaviour knows of a robot's joints (the EPOS robot, the simulated one, ...).
//
// Angles are the robot's own: zero is where the incremental encoder read zero at power-on until homing
// says otherwise. Implementations refuse (and never send) a target outside the joint limits; see
// SafetyLimits for the exploratory joint space that applies before homing (Sec. 5.1.1).
#pragma once

#include <cstddef>
#include <string>

#include "amb/host/status.hpp"

namespace amb::host {

class Robot {
public:
    virtual ~Robot() = default;

    // Number of joints, in the kinematic order of the robot description (neck first, then the arm).
    virtual std::size_t joint_count() const = 0;
    virtual std::string joint_name(std::size_t joint) const = 0;

    // Starts a move of every joint towards targets_rad (joint_count values) at no more than
    // max_speeds_rad_s; returns at once. A target outside the limits refuses the whole command.
    virtual Status command_positions(const double *targets_rad, const double *max_speeds_rad_s) = 0;

    // The latest measured joint angles (joint_count values) and the time they were measured (seconds on
    // the robot's clock).
    virtual Status read_positions(double *positions_rad, double *time_s) = 0;

    // Blocks until every joint has reached its target and stopped, or timeout_s passes (Status::timeout).
    virtual Status wait_until_settled(double timeout_s) = 0;
};

}  // namespace amb::host
