// simulated_epos_robot.hpp: the whole EPOS path in simulated time, for tests, the bench and the
// harness's simulated robot: an EposRobot (the CANopen master) on one end of a socketpair bus, one
// simulated EPOS per joint of a robot description on the other, and the SimulatedNetwork between them
// as the master's clock.
//
// The drives' motors are their own trapezoidal profiles, starting at start_rad, or the joints of a
// JointModel (the harness's MuJoCo world), whose clock then follows the network's.
//
// EposRobot serves the bus only inside its own calls (see epos_robot.hpp): whoever waits for anything
// else in simulated time (a camera frame, say) waits with robot->run_until(), which moves the network,
// the nodes and the joint model on together.
#pragma once

#include <memory>
#include <vector>

#include "config/robot_config.hpp"
#include "amb/host/status.hpp"
#include "devices/can/can_bus.hpp"
#include "devices/epos/epos_robot.hpp"
#include "devices/epos/joint_model_motors.hpp"
#include "devices/epos/simulated_epos.hpp"
#include "devices/epos/simulated_network.hpp"

namespace amb::host::epos {

struct SimulatedEposRobotOptions {
    EposRobotConfig master;          // the master's timing and safety settings
    std::vector<double> start_rad;   // own motors: joint angles at power-on (missing ones 0)
    JointModel *joint_model = nullptr;  // when given, the motors are its joints (it outlives the robot)
};

struct SimulatedEposRobot {
    // Builds the path for every joint of `robot`; fails only when the socketpair cannot be made.
    static Status create(const RobotConfig &robot, const SimulatedEposRobotOptions &options,
                         std::unique_ptr<SimulatedEposRobot> &out);

    double now_s() { return network->now_s(); }

    RobotConfig config;
    std::unique_ptr<JointModelMotors> model_motors;  // null with the drives' own motors
    std::vector<SimulatedEpos> nodes;                // in joint order
    std::unique_ptr<SimulatedNetwork> network;
    can::CanBus master_side;
    std::unique_ptr<EposRobot> robot;
};

}  // namespace amb::host::epos
