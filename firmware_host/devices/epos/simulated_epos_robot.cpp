// simulated_epos_robot.cpp: one simulated EPOS per joint, the network and the master, joined.
#include "devices/epos/simulated_epos_robot.hpp"

#include "devices/epos/simulated_drives.hpp"

namespace amb::host::epos {

Status SimulatedEposRobot::create(const RobotConfig &robot, const SimulatedEposRobotOptions &options,
                                  std::unique_ptr<SimulatedEposRobot> &out) {
    std::unique_ptr<SimulatedEposRobot> made(new SimulatedEposRobot);
    made->config = robot;
    can::CanBus node_side;
    if (Status s = can::CanBus::socket_pair(made->master_side, node_side); !s) return s;
    if (options.joint_model) made->model_motors = std::make_unique<JointModelMotors>(*options.joint_model, robot.joints);
    make_simulated_nodes(robot, options.start_rad, made->model_motors.get(), made->nodes);
    std::vector<SimulatedEpos *> nodes;
    for (SimulatedEpos &node : made->nodes) nodes.push_back(&node);
    made->network = std::make_unique<SimulatedNetwork>(std::move(node_side), nodes);
    made->robot = std::make_unique<EposRobot>(made->config, made->master_side, *made->network, options.master);
    out = std::move(made);
    return Status::ok();
}

}  // namespace amb::host::epos
