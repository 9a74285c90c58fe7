// simulated_bert.hpp: the BERT robot description driven through EposRobot against simulated EPOS nodes
// on a socketpair, in simulated time (SimulatedEposRobot), recording the traffic; shared by the EPOS tests.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "config/robot_config.hpp"
#include "devices/epos/simulated_epos_robot.hpp"

namespace amb::test {

inline host::RobotConfig bert_config() {
    host::RobotConfig config;
    const host::Status s = host::load_robot_config(std::string(AMB_SOURCE_ROOT) + "/robots/bert/bert.toml", config);
    EXPECT_TRUE(s.is_ok()) << s.message();
    return config;
}

inline std::unique_ptr<host::epos::SimulatedEposRobot> simulated_bert(const host::epos::EposRobotConfig &robot_config,
                                                                      std::vector<double> start_rad) {
    host::epos::SimulatedEposRobotOptions options;
    options.master = robot_config;
    options.start_rad = std::move(start_rad);
    std::unique_ptr<host::epos::SimulatedEposRobot> made;
    const host::Status s = host::epos::SimulatedEposRobot::create(bert_config(), options, made);
    EXPECT_TRUE(s.is_ok()) << s.message();
    return made;
}

struct SimulatedBert {
    explicit SimulatedBert(const host::epos::EposRobotConfig &robot_config = {}, std::vector<double> start_rad = {})
        : rig(simulated_bert(robot_config, std::move(start_rad))), config(rig->config), nodes(rig->nodes),
          network(rig->network), robot(rig->robot) {
        network->record_traffic(&traffic);
    }

    double now() { return network->now_s(); }

    std::unique_ptr<host::epos::SimulatedEposRobot> rig;
    host::RobotConfig &config;
    std::vector<host::epos::SimulatedEpos> &nodes;
    std::unique_ptr<host::epos::SimulatedNetwork> &network;
    std::unique_ptr<host::epos::EposRobot> &robot;
    std::vector<host::can::CanFrame> traffic;
};

}  // namespace amb::test
