// The simulated EPOS nodes with an outside joint model as their motors (JointModelMotors), the way the
// harness's world drives them: the model is asked once per simulated step for every joint, hears of a move
// only when the set-point changes, is read back by EposRobot in its own encoder frame, and brakes to
// where a quick stop ends. The model here is a ramp: each joint runs at its speed straight to its target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "config/joint_units.hpp"
#include "devices/epos/simulated_epos_robot.hpp"
#include "simulated_bert.hpp"

namespace {

using amb::host::Status;
using amb::host::epos::SimulatedEposRobot;
namespace c402 = amb::host::canopen::cia402;

struct Move {
    std::size_t joint;
    double target_rad, speed_rad_s, time_s;
};

class RampJoints : public amb::host::epos::JointModel {
public:
    explicit RampJoints(std::vector<double> start) : angles(start), targets(start), speeds(start.size(), 0.0) {}

    bool positions_at(double time_s, double *angles_rad) override {
        ++position_calls;
        if (position_calls > 1 && time_s <= time) ++calls_at_a_known_time;
        for (std::size_t j = 0; j < angles.size(); ++j) {
            const double step = std::min(std::fabs(targets[j] - angles[j]), speeds[j] * (time_s - time));
            angles[j] += targets[j] > angles[j] ? step : -step;
        }
        time = time_s;
        std::copy(angles.begin(), angles.end(), angles_rad);
        return true;
    }
    bool move(std::size_t joint, double target_rad, double speed_rad_s) override {
        moves.push_back({joint, target_rad, speed_rad_s, time});
        targets[joint] = target_rad, speeds[joint] = speed_rad_s;
        return true;
    }

    std::vector<double> angles, targets, speeds;
    double time = 0.0;
    int position_calls = 0, calls_at_a_known_time = 0;
    std::vector<Move> moves;
};

// The BERT description with every joint's model starting away from zero (encoder frame).
struct RampBert {
    RampBert() : config(amb::test::bert_config()), model(start_of(config)) {
        amb::host::epos::SimulatedEposRobotOptions options;
        options.joint_model = &model;
        EXPECT_TRUE(SimulatedEposRobot::create(config, options, rig).is_ok());
    }
    static std::vector<double> start_of(const amb::host::RobotConfig &config) {
        std::vector<double> start;
        for (const auto &j : config.joints) start.push_back(0.3 * j.exploratory_limits().upper_rad);
        return start;
    }
    double tick(std::size_t j) const { return 1.0 / amb::host::JointUnits(config.joints[j]).ticks_per_rad(); }
    std::vector<Move> moves_of(std::size_t joint) const {
        std::vector<Move> m;
        for (const Move &move : model.moves)
            if (move.joint == joint) m.push_back(move);
        return m;
    }

    amb::host::RobotConfig config;
    RampJoints model;
    std::unique_ptr<SimulatedEposRobot> rig;
};

TEST(JointModelMotors, TheMasterReadsTheModelsAnglesInItsEncoderFrame) {
    RampBert b;
    ASSERT_TRUE(b.rig->robot->start().is_ok());
    std::vector<double> read(b.config.joints.size());
    ASSERT_TRUE(b.rig->robot->read_positions(read.data(), nullptr).is_ok());
    for (std::size_t j = 0; j < read.size(); ++j) EXPECT_NEAR(read[j], b.model.angles[j], b.tick(j)) << j;
    EXPECT_TRUE(b.model.moves.empty()) << "starting the drives moved a joint";
    EXPECT_EQ(b.model.time, b.rig->now_s());
}

TEST(JointModelMotors, AMoveReachesTheModelOnceAndTheRobotSettlesOnIt) {
    RampBert b;
    ASSERT_TRUE(b.rig->robot->start().is_ok());
    std::vector<double> target = b.model.angles, speeds;
    for (const auto &j : b.config.joints) speeds.push_back(0.5 * j.max_speed_rad_s);
    target[3] += 0.2;
    const double t0 = b.rig->now_s();
    const int calls_before = b.model.position_calls;
    ASSERT_TRUE(b.rig->robot->command_positions(target.data(), speeds.data()).is_ok());
    const Status settled = b.rig->robot->wait_until_settled(10.0);
    ASSERT_TRUE(settled.is_ok()) << settled.message();
    // One move of the joint, in the encoder frame, at the speed asked (whole motor rpm: within one rpm).
    const std::vector<Move> moves = b.moves_of(3);
    ASSERT_EQ(moves.size(), 1u);
    EXPECT_NEAR(moves[0].target_rad, target[3], b.tick(3));
    const double rpm = amb::host::JointUnits(b.config.joints[3]).rad_s_from_motor_rpm(1);
    EXPECT_NEAR(moves[0].speed_rad_s, speeds[3], rpm);
    EXPECT_GT(moves[0].time_s, t0);
    EXPECT_LE(moves[0].time_s, t0 + 0.05);  // one SYNC and the hand-over
    // The joints not moved were told nothing, though each drive took a new set-point.
    EXPECT_EQ(b.model.moves.size(), 1u);
    EXPECT_NEAR(b.model.angles[3], target[3], b.tick(3));
    // The model is asked once per simulated step (0.5 ms or less) for every joint, not once per joint.
    EXPECT_EQ(b.model.calls_at_a_known_time, 0);
    EXPECT_GE(b.model.position_calls - calls_before, (b.rig->now_s() - t0) / 0.0005);
}

TEST(JointModelMotors, AQuickStopBrakesTheModelShortOfItsTarget) {
    RampBert b;
    ASSERT_TRUE(b.rig->robot->start().is_ok());
    std::vector<double> target = b.model.angles;
    target[2] = b.config.joints[2].exploratory_limits().upper_rad;
    ASSERT_TRUE(b.rig->robot->command_positions(target.data(), nullptr).is_ok());
    b.rig->robot->run_until(b.rig->now_s() + 0.5);
    const double before = b.model.angles[2];
    ASSERT_LT(before, target[2] - 0.1) << "the move should still be under way";
    b.rig->nodes[5].inject_fault(0x2310, b.rig->now_s(), b.rig->network->outbox());
    b.rig->robot->run_until(b.rig->now_s() + 1.0);
    ASSERT_TRUE(b.rig->robot->halted());
    EXPECT_EQ(b.rig->nodes[2].drive_state(), c402::DriveState::quick_stop_active);
    // The last move of the joint: to where braking at its acceleration limit from the ramp's speed ends.
    const std::vector<Move> moves = b.moves_of(2);
    ASSERT_EQ(moves.size(), 2u);
    const double speed = moves[0].speed_rad_s;
    const double braking = speed * speed / (2.0 * b.config.joints[2].max_accel_rad_s2);
    EXPECT_GT(moves[1].target_rad, before);
    EXPECT_LT(moves[1].target_rad, target[2]);
    const double at_halt = moves[1].target_rad - braking;
    EXPECT_NEAR(at_halt, before, speed * 0.1) << "the halt came within 100 ms of the fault";
    EXPECT_NEAR(b.model.angles[2], moves[1].target_rad, b.tick(2));
}

}  // namespace
