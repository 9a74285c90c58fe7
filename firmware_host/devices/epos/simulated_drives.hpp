// simulated_drives.hpp: a robot's EPOS drives simulated, one SimulatedEpos per joint of a robot
// description, on the far end of a CAN bus, their motors their own profiles or the joints of a JointModel.
//
// make_simulated_nodes() builds the nodes alone, for SimulatedEposRobot (the master in the same process,
// the network as its clock). SimulatedDrives adds the network for a master in another process (amb-host
// run --lockstep, can/lockstep_clock.hpp): the simulator answers each of the master's clock requests with
// advance_until(), which steps the nodes and the joint model towards the requested time and stops early
// when a node has written a frame to the master.
#pragma once

#include <memory>
#include <vector>

#include "config/robot_config.hpp"
#include "amb/host/status.hpp"
#include "devices/can/can_bus.hpp"
#include "devices/epos/joint_model_motors.hpp"
#include "devices/epos/simulated_epos.hpp"
#include "devices/epos/simulated_network.hpp"

namespace amb::host::epos {

// One node per joint, in joint order; own motors at start_rad (missing ones 0) unless motors is given.
void make_simulated_nodes(const RobotConfig &robot, const std::vector<double> &start_rad, JointModelMotors *motors,
                          std::vector<SimulatedEpos> &nodes);

struct SimulatedDrives {
    // The drives of every joint of `robot` driving model's joints (the model outlives the drives), on
    // node_side, the far end of the master's bus.
    static std::unique_ptr<SimulatedDrives> create(const RobotConfig &robot, JointModel &model, can::CanBus node_side);

    std::unique_ptr<JointModelMotors> motors;
    std::vector<SimulatedEpos> nodes;  // in joint order
    std::unique_ptr<SimulatedNetwork> network;
};

}  // namespace amb::host::epos
