// two_joint_robot.hpp: a small valid robot description (a neck joint and an elbow) for the tests of its
// readers, which break one thing in it at a time.
#pragma once

#include <string>

inline const std::string two_joint_robot = R"(schema = 1
[robot]
name = "two"
model = "two.xml"
hand_body = "hand"
camera_body = "kinect"
wrist_joint = "elbow"

[camera]
width = 640
height = 480
fx = 525.0
fy = 525.0
cx = 319.5
cy = 239.5
rate_hz = 30.0
depth_min_m = 0.4
depth_max_m = 4.0
projector_baseline_m = 0.075

[[joint]]
name = "pan"
group = "neck"
lower_rad = -1.0
upper_rad = 1.0
max_speed_rad_s = 0.6
max_accel_rad_s2 = 3.0
homing_uncertainty_rad = 0.08
encoder_counts_per_rev = 2000
gear_ratio = 100.0
can_node_id = 1

[[joint]]
name = "elbow"
group = "arm"
lower_rad = 0.0
upper_rad = 2.3
max_speed_rad_s = 0.6
max_accel_rad_s2 = 2.5
homing_uncertainty_rad = 0.08
encoder_counts_per_rev = 2000
gear_ratio = 160.0
can_node_id = 6
)";
