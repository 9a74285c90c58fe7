// simulated_epos_robot.cpp: one simulated EPOS per joint, the network and the master, joined.
#include "epos/simulated_epos_robot.hpp"

#include "amb/host/joint_units.hpp"

namespace amb::host::epos {

Status SimulatedEposRobot::create(const RobotConfig &robot, const SimulatedEposRobotOptions &options,
                                  std::unique_ptr<SimulatedEposRobot> &out) {
    std::unique_ptr<SimulatedEposRobot> made(new SimulatedEposRobot);
    made->config = robot;
    can::CanBus node_side;
    if (Status s = can::CanBus::socket_pair(made->master_side, node_side); !s) return s;
    if (options.joint_model) made->model_motors = std::make_unique<JointModelMotors>(*options.joint_model, robot.joints);
    made->nodes.resize(robot.joints.size());
    std::vector<SimulatedEpos *> nodes;
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        const JointConfig &joint = robot.joints[j];
        SimulatedEposConfig c;
        c.node = joint.can_node_id;
        c.encoder_counts_per_rev = joint.encoder_counts_per_rev;
        const double start = j < options.start_rad.size() ? options.start_rad[j] : 0.0;
        c.true_position_ticks = start * JointUnits(joint).ticks_per_rad();
        if (made->model_motors) c.motor = &made->model_motors->motor(j);
        made->nodes[j].init(c, 0.0);
        nodes.push_back(&made->nodes[j]);
    }
    made->network = std::make_unique<SimulatedNetwork>(std::move(node_side), nodes);
    made->robot = std::make_unique<EposRobot>(made->config, made->master_side, *made->network, options.master);
    out = std::move(made);
    return Status::ok();
}

}  // namespace amb::host::epos
