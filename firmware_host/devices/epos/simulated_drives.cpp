// simulated_drives.cpp: the nodes of a robot description, and the network that steps them.
#include "devices/epos/simulated_drives.hpp"

#include "config/joint_units.hpp"

namespace amb::host::epos {

void make_simulated_nodes(const RobotConfig &robot, const std::vector<double> &start_rad, JointModelMotors *motors,
                          std::vector<SimulatedEpos> &nodes) {
    nodes.resize(robot.joints.size());
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        const JointConfig &joint = robot.joints[j];
        SimulatedEposConfig c;
        c.node = joint.can_node_id;
        c.encoder_counts_per_rev = joint.encoder_counts_per_rev;
        const double start = j < start_rad.size() ? start_rad[j] : 0.0;
        c.true_position_ticks = start * JointUnits(joint).ticks_per_rad();
        if (motors) c.motor = &motors->motor(j);
        nodes[j].init(c, 0.0);
    }
}

std::unique_ptr<SimulatedDrives> SimulatedDrives::create(const RobotConfig &robot, JointModel &model,
                                                         can::CanBus node_side) {
    std::unique_ptr<SimulatedDrives> made(new SimulatedDrives);
    made->motors = std::make_unique<JointModelMotors>(model, robot.joints);
    make_simulated_nodes(robot, {}, made->motors.get(), made->nodes);
    std::vector<SimulatedEpos *> nodes;
    for (SimulatedEpos &node : made->nodes) nodes.push_back(&node);
    made->network = std::make_unique<SimulatedNetwork>(std::move(node_side), nodes);
    return made;
}

}  // namespace amb::host::epos
