// layer_configs.hpp: each behaviour's configuration from the robot description and its [behaviours] table.
//
// The chain runs before homing, so every joint moves within its exploratory limits (Sec. 5.1.1) and at
// no more than its max speed; the camera's intrinsics are the camera's own (what the device reports).
#pragma once

#include "behaviour_settings.hpp"
#include "build_hand_model.hpp"
#include "centre_hand.hpp"
#include "hand_tracker.hpp"
#include "identify_kinematics.hpp"
#include "locate_hand_with_wave.hpp"

namespace amb::host {

LocateHandConfig locate_hand_config(const RobotConfig &robot, const amb_intrinsics &camera, const FindHandSettings &s);
CentreHandConfig centre_hand_config(const RobotConfig &robot, const amb_intrinsics &camera, const BehaviourSettings &s);
HandTrackerConfig hand_tracker_config(const RobotConfig &robot, const amb_intrinsics &camera, const HandModelSettings &s);
BuildHandModelConfig build_hand_model_config(const RobotConfig &robot, const HandModelSettings &s);
// The joints after the wrist joint in its group: they turn the hand, not what the wrist joint turns beside it.
DistalTurnsConfig distal_turns_config(const RobotConfig &robot, const HandModelSettings &s);
IdentifyKinematicsConfig identify_kinematics_config(const RobotConfig &robot, const KinematicsSettings &s);

// Every joint's exploratory limits and max speed, in the robot's order.
std::vector<JointRange> exploratory_limits(const RobotConfig &robot);
std::vector<double> max_speeds(const RobotConfig &robot);

}  // namespace amb::host
