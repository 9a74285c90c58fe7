// simulated_bert.hpp: the BERT robot description driven through EposRobot against simulated EPOS nodes
// on a socketpair, in simulated time; shared by the EPOS tests.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "amb/host/robot_config.hpp"
#include "can/can_bus.hpp"
#include "epos/epos_robot.hpp"
#include "epos/simulated_epos.hpp"
#include "epos/simulated_network.hpp"

namespace amb::test {

inline host::RobotConfig bert_config() {
    host::RobotConfig config;
    const host::Status s = host::load_robot_config(std::string(AMB_SOURCE_ROOT) + "/robots/bert/bert.toml", config);
    EXPECT_TRUE(s.is_ok()) << s.message();
    return config;
}

struct SimulatedBert {
    explicit SimulatedBert(const host::epos::EposRobotConfig &robot_config = {}, std::vector<double> start_rad = {}) {
        config = bert_config();
        host::can::CanBus node_side;
        EXPECT_TRUE(host::can::CanBus::socket_pair(master_side, node_side).is_ok());
        std::vector<host::epos::SimulatedEpos *> pointers;
        nodes.resize(config.joints.size());
        for (std::size_t j = 0; j < config.joints.size(); ++j) {
            host::epos::SimulatedEposConfig c;
            c.node = config.joints[j].can_node_id;
            c.encoder_counts_per_rev = config.joints[j].encoder_counts_per_rev;
            const double start = j < start_rad.size() ? start_rad[j] : 0.0;
            c.true_position_ticks = start * host::JointUnits(config.joints[j]).ticks_per_rad();
            nodes[j].init(c, 0.0);
            pointers.push_back(&nodes[j]);
        }
        network = std::make_unique<host::epos::SimulatedNetwork>(std::move(node_side), pointers);
        network->record_traffic(&traffic);
        robot = std::make_unique<host::epos::EposRobot>(config, master_side, *network, robot_config);
    }

    host::epos::SimulatedEpos &node_of_joint(std::size_t j) { return nodes[j]; }
    double now() { return network->now_s(); }

    host::RobotConfig config;
    host::can::CanBus master_side;
    std::vector<host::epos::SimulatedEpos> nodes;
    std::unique_ptr<host::epos::SimulatedNetwork> network;
    std::vector<host::can::CanFrame> traffic;
    std::unique_ptr<host::epos::EposRobot> robot;
};

}  // namespace amb::test
