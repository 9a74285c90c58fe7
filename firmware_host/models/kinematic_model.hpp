// kinematic_model.hpp: the arm's identified kinematics as the onboard program keeps and writes it
// (Sec. 4.2.4.3): a zero-reference model in camera space, joint by joint from the camera to the hand.
//
// Files (each written atomically):
//   model_json.hpp  the model itself, JSON, read back by the onboard program (schema 1)
//   dh_table.hpp    its Denavit-Hartenberg table (Mooring's conversion), CSV
//   urdf.hpp        a URDF of the camera-to-hand chain whose joint positions are the robot's readings
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "amb/amb.h"
#include "amb/host/libcore_component.hpp"
#include "config/robot_config.hpp"
#include "amb/host/status.hpp"

namespace amb::host {

// How well one axis was measured (all zero when it was given, not measured).
struct AxisMeasurement {
    int poses = 0;
    double direction_sigma_rad = 0.0;
    double point_sigma_m = 0.0;
    double motion_per_reading = 0.0;  // 1 for a joint that turns as far as its readings say
};

struct ModelJoint {
    std::string name;             // the robot description's name of the joint
    amb_joint joint{};            // libcore's joint: type, robot_joint, direction, point, reference_position
    JointRange limits;            // in readings (rad or m)
    double max_speed = 0.0;       // rad/s or m/s
    AxisMeasurement measurement;
};

struct KinematicModel {
    std::string robot;
    std::vector<ModelJoint> joints;                  // chain order, from the camera to the hand
    std::array<double, 16> T_cam_hand_reference{};   // row-major; the hand at the reference pose
};

// invalid_argument naming the first problem: names empty or repeated, robot_joint not numbering the joints
// 0..n-1, limits empty, or what libcore refuses (non-unit directions, a non-rigid hand pose).
Status check_model(const KinematicModel &model);

// A libcore chain set from a model, in memory of its own.
class ModelChain {
public:
    // check_model's failures, or libcore's message.
    static Status make(const KinematicModel &model, std::unique_ptr<ModelChain> &out);
    amb_chain *chain() const { return chain_.handle; }
    ModelChain(const ModelChain &) = delete;
    ModelChain &operator=(const ModelChain &) = delete;

private:
    ModelChain() = default;
    LibcoreComponent<amb_chain> chain_;
};

// The readings of the reference pose, in the robot's order.
std::vector<double> reference_readings(const KinematicModel &model);

}  // namespace amb::host
