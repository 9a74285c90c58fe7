// safety_layer.hpp: what the EPOS driver enforces beneath every behaviour (DESIGN.md, issue "safety").
//
// Limits: a target outside the joint limits, or before homing outside the exploratory joint space of
// Sec. 5.1.1, is refused before anything reaches the bus, and the frame encoder asks target_allowed()
// again for every target it writes, so no code path can put such a target on the bus.
//
// Halting: the driver reports stale positions, EMCYs, drive faults, lost heartbeats, reboots and bus
// errors with halt(); the first reason is kept, every joint is quick-stopped, and commands are refused
// until an explicit clear_halt() (EposRobot::recover()).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/joint_units.hpp"
#include "config/robot_config.hpp"
#include "amb/host/status.hpp"

namespace amb::host::epos {

class SafetyLayer {
public:
    explicit SafetyLayer(const std::vector<JointConfig> &joints);

    // Before homing the exploratory limits apply; offsets_rad (one per joint) map encoder angles to
    // true angles: true = encoder + offset. Homing is lost again by clear_homing() (after a reboot).
    void set_homed(const std::vector<double> &offsets_rad);
    void clear_homing();
    bool homed() const { return homed_; }
    double homing_offset(std::size_t joint) const { return offsets_rad_[joint]; }

    // The range a joint may be commanded to now, in robot angles (radians).
    JointRange allowed_range(std::size_t joint) const;
    // Checks a whole command (robot angles, speeds); the error names the joint, the value and the range.
    Status check_command(const double *targets_rad, const double *speeds_rad_s) const;
    // The last line of defence at the frame encoder: is this encoder target inside the allowed range?
    bool target_allowed(std::size_t joint, std::int32_t target_ticks) const;
    // Encoder ticks of a robot angle, and back.
    std::int32_t ticks_from_robot_rad(std::size_t joint, double angle_rad) const;
    double robot_rad_from_ticks(std::size_t joint, std::int32_t ticks) const;

    void halt(const std::string &reason);
    bool halted() const { return halted_; }
    const std::string &halt_reason() const { return reason_; }
    void clear_halt();

private:
    std::vector<JointConfig> joints_;
    std::vector<JointUnits> units_;
    std::vector<double> offsets_rad_;
    bool homed_ = false;
    bool halted_ = false;
    std::string reason_;
};

}  // namespace amb::host::epos
