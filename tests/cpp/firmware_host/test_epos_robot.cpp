// EposRobot against nine simulated EPOS nodes (the BERT neck and arm) in simulated time: start-up,
// moves within the speed limits, 100 Hz read-back, the limits, every fault case ending in a safe stop
// or recovery within 100 ms, no resume without recover(), and no allocation in the cycle.
#include <gtest/gtest.h>

#include <linux/can/error.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/402/drive_state.hpp"
#include "simulated_bert.hpp"

namespace {

using amb::host::Status;
using amb::host::can::CanFrame;
using amb::test::SimulatedBert;
namespace c402 = amb::host::canopen::cia402;

std::vector<double> speeds_of(const SimulatedBert &b) {
    std::vector<double> s;
    for (const auto &j : b.config.joints) s.push_back(j.max_speed_rad_s);
    return s;
}

// A pose inside every joint's exploratory space: fraction of the way from 0 to its upper bound.
std::vector<double> pose(const SimulatedBert &b, double fraction) {
    std::vector<double> p;
    for (const auto &j : b.config.joints) p.push_back(fraction * j.exploratory_limits().upper_rad);
    return p;
}

// Quick-stop RPDO1 frames (controlword 0x0002) the master sent after time t.
int quick_stops_after(const SimulatedBert &b, double t) {
    int n = 0;
    for (const CanFrame &f : b.traffic)
        if (f.time_s >= t && (f.id & 0x780) == 0x200 && f.len == 6 && amb::host::canopen::get_u16(f.data.data()) == c402::cw_quick_stop)
            ++n;
    return n;
}

TEST(EposRobot, StartsEveryNodeAndMovesWithinTheSpeedLimits) {
    SimulatedBert b;
    const Status s = b.robot->start();
    ASSERT_TRUE(s.is_ok()) << s.message();
    for (std::size_t j = 0; j < b.nodes.size(); ++j) {
        EXPECT_EQ(b.nodes[j].drive_state(), c402::DriveState::operation_enabled) << j;
        EXPECT_EQ(b.nodes[j].nmt_state(), amb::host::canopen::NmtState::operational) << j;
        EXPECT_EQ(b.nodes[j].object_dictionary().get(0x6061, 0), 1u) << j;  // profile position mode
    }
    std::vector<double> speeds = speeds_of(b);
    for (double &v : speeds) v *= 0.5;
    const std::vector<double> target = pose(b, 0.6);
    ASSERT_TRUE(b.robot->command_positions(target.data(), speeds.data()).is_ok());
    const double start = b.now();
    double fastest_fraction = 0;
    while (b.now() < start + 8.0) {
        b.robot->run_until(b.now() + 0.002);
        for (std::size_t j = 0; j < b.nodes.size(); ++j) {
            const double ticks_per_rad = amb::host::JointUnits(b.config.joints[j]).ticks_per_rad();
            const double speed = std::fabs(b.nodes[j].velocity_ticks_s()) / ticks_per_rad;
            fastest_fraction = std::max(fastest_fraction, speed / speeds[j]);
        }
    }
    // Speeds are sent in whole motor rpm: at most half an rpm above the request.
    EXPECT_LE(fastest_fraction, 1.0 + 0.5 / 60.0);
    EXPECT_GT(fastest_fraction, 0.95);
    ASSERT_TRUE(b.robot->wait_until_settled(10.0).is_ok());
    std::vector<double> measured(b.nodes.size());
    double time = 0;
    ASSERT_TRUE(b.robot->read_positions(measured.data(), &time).is_ok());
    for (std::size_t j = 0; j < b.nodes.size(); ++j) {
        const double tick = 1.0 / amb::host::JointUnits(b.config.joints[j]).ticks_per_rad();
        EXPECT_NEAR(measured[j], target[j], tick) << b.config.joints[j].name;
        EXPECT_NEAR(b.nodes[j].true_position_ticks() * tick, target[j], tick);
    }
    EXPECT_GT(time, b.now() - 0.011);
    EXPECT_FALSE(b.robot->halted());
}

TEST(EposRobot, ReadsPositionsBackAt100Hz) {
    SimulatedBert b;
    ASSERT_TRUE(b.robot->start().is_ok());
    b.traffic.clear();
    const double t0 = b.now();
    b.robot->run_until(t0 + 1.0);
    int tpdos_of_node_1 = 0, syncs = 0;
    for (const CanFrame &f : b.traffic) {
        tpdos_of_node_1 += f.id == 0x181;
        syncs += f.id == 0x080;
    }
    EXPECT_NEAR(syncs, 100, 1);
    EXPECT_NEAR(tpdos_of_node_1, 100, 1);
}

TEST(EposRobot, RefusesTargetsOutsideTheLimitsBeforeTheBus) {
    SimulatedBert b;
    ASSERT_TRUE(b.robot->start().is_ok());
    b.traffic.clear();
    std::vector<double> target(b.nodes.size(), 0.0);
    target[0] = 0.95;  // inside neck_pan's limits (1.0) but outside its exploratory space (0.92)
    Status s = b.robot->command_positions(target.data(), nullptr);
    EXPECT_EQ(s.code(), Status::Code::out_of_limits);
    EXPECT_EQ(s.message(), "joint 0 (neck_pan): target 0.95 rad is outside the exploratory joint space [-0.92, 0.92] rad");
    target[0] = std::nan("");
    EXPECT_EQ(b.robot->command_positions(target.data(), nullptr).code(), Status::Code::out_of_limits);
    b.robot->run_until(b.now() + 0.2);
    for (const CanFrame &f : b.traffic)
        if ((f.id & 0x780) == 0x200) {
            EXPECT_FALSE(f.data[0] & c402::cw_new_set_point) << "a set-point reached the bus";
        }
    // Homed, the full joint limits apply.
    b.robot->set_homing_offsets(std::vector<double>(b.nodes.size(), 0.0));
    target[0] = 0.95;
    ASSERT_TRUE(b.robot->command_positions(target.data(), nullptr).is_ok());
    ASSERT_TRUE(b.robot->wait_until_settled(10.0).is_ok());
    target[0] = 1.05;
    s = b.robot->command_positions(target.data(), nullptr);
    EXPECT_EQ(s.message(), "joint 0 (neck_pan): target 1.05 rad is outside the joint limits [-1, 1] rad");
}

TEST(EposRobot, HomingOffsetsMapEncoderToTrueAngles) {
    SimulatedBert b;
    ASSERT_TRUE(b.robot->start().is_ok());
    std::vector<double> offsets(b.nodes.size(), 0.0);
    offsets[2] = 0.05;  // the encoder read zero 0.05 rad before the true zero
    b.robot->set_homing_offsets(offsets);
    std::vector<double> target(b.nodes.size(), 0.0);
    target[2] = 0.5;
    ASSERT_TRUE(b.robot->command_positions(target.data(), nullptr).is_ok());
    ASSERT_TRUE(b.robot->wait_until_settled(10.0).is_ok());
    const double ticks_per_rad = amb::host::JointUnits(b.config.joints[2]).ticks_per_rad();
    EXPECT_NEAR(b.nodes[2].position_actual() / ticks_per_rad, 0.45, 1.0 / ticks_per_rad);
    std::vector<double> measured(b.nodes.size());
    ASSERT_TRUE(b.robot->read_positions(measured.data(), nullptr).is_ok());
    EXPECT_NEAR(measured[2], 0.5, 1.0 / ticks_per_rad);
}

// The cycle runs only inside EposRobot's calls: a caller that waits elsewhere for one camera period loses
// nothing, one that stops serving the bus for longer gets a safe halt at its next call.
TEST(EposRobot, ACallerThatStopsServingTheBusIsHaltedAtItsNextCall) {
    SimulatedBert b;
    ASSERT_TRUE(b.robot->start().is_ok());
    const std::vector<double> target = pose(b, 0.5);
    ASSERT_TRUE(b.robot->command_positions(target.data(), nullptr).is_ok());
    b.robot->run_until(b.now() + 0.2);
    b.network->run_for(1.0 / 30.0);  // the nodes run on, the master is not called
    b.robot->run_until(b.now() + 0.05);
    EXPECT_FALSE(b.robot->halted()) << b.robot->halt_reason();
    b.network->run_for(0.2);
    b.robot->service();
    ASSERT_TRUE(b.robot->halted());
    EXPECT_NE(b.robot->halt_reason().find("no position for"), std::string::npos) << b.robot->halt_reason();
    b.robot->run_until(b.now() + 1.0);
    for (std::size_t j = 0; j < b.nodes.size(); ++j) {
        EXPECT_EQ(b.nodes[j].drive_state(), c402::DriveState::quick_stop_active) << j;
        EXPECT_EQ(b.nodes[j].velocity_ticks_s(), 0.0) << j;
    }
}

// ---- faults ------------------------------------------------------------------------------------------

struct FaultOutcome {
    bool halted = false;
    double halt_after_s = 1e9;
    std::string reason;
    bool all_stopped = false;
};

// Starts a move, injects the fault 0.3 s into it and serves the bus for 0.5 s more.
template <class Inject>
FaultOutcome fault_during_move(SimulatedBert &b, Inject inject) {
    FaultOutcome out;
    EXPECT_TRUE(b.robot->start().is_ok());
    const std::vector<double> target = pose(b, 0.8);
    EXPECT_TRUE(b.robot->command_positions(target.data(), nullptr).is_ok());
    b.robot->run_until(b.now() + 0.3);
    const double t0 = b.now();
    inject(t0);
    while (b.now() < t0 + 0.5) {
        b.robot->run_until(b.now() + 0.0005);
        if (b.robot->halted() && !out.halted) out.halted = true, out.halt_after_s = b.now() - t0, out.reason = b.robot->halt_reason();
    }
    out.all_stopped = true;
    for (const auto &n : b.nodes) out.all_stopped &= n.velocity_ticks_s() == 0.0;
    if (out.halted) {
        EXPECT_GT(quick_stops_after(b, t0), 0) << "no quick stop on the bus";
    }
    return out;
}

TEST(EposFaults, EmergencyDuringAMoveHaltsEveryJoint) {
    SimulatedBert b;
    const FaultOutcome f = fault_during_move(b, [&](double t) { b.nodes[3].inject_fault(0x2310, t, b.network->outbox()); });
    ASSERT_TRUE(f.halted);
    EXPECT_LE(f.halt_after_s, 0.1);
    EXPECT_EQ(f.reason, "joint 3 (shoulder_abduction, node 4): EMCY 0x2310 (overcurrent), error register 0x03");
    EXPECT_TRUE(f.all_stopped);
    for (std::size_t j = 0; j < b.nodes.size(); ++j)
        if (j != 3) {
            EXPECT_EQ(b.nodes[j].drive_state(), c402::DriveState::quick_stop_active) << j;
        }
}

TEST(EposFaults, FollowingErrorHalts) {
    SimulatedBert b;
    const FaultOutcome f = fault_during_move(b, [&](double t) { b.nodes[6].inject_fault(0x8611, t, b.network->outbox()); });
    ASSERT_TRUE(f.halted);
    EXPECT_LE(f.halt_after_s, 0.1);
    EXPECT_NE(f.reason.find("following error"), std::string::npos) << f.reason;
}

TEST(EposFaults, NodeRebootDuringAMoveHaltsAndLosesHoming) {
    SimulatedBert b;
    const FaultOutcome f = fault_during_move(b, [&](double t) {
        b.robot->set_homing_offsets(std::vector<double>(b.nodes.size(), 0.0));
        b.nodes[4].reboot(t, b.network->outbox());
    });
    ASSERT_TRUE(f.halted);
    EXPECT_LE(f.halt_after_s, 0.1);
    EXPECT_NE(f.reason.find("joint 4 (shoulder_rotation, node 5): node rebooted"), std::string::npos) << f.reason;
    EXPECT_FALSE(b.robot->homed());
    // recover() reconfigures the rebooted node and everything moves again.
    const Status r = b.robot->recover();
    ASSERT_TRUE(r.is_ok()) << r.message();
    EXPECT_EQ(b.nodes[4].drive_state(), c402::DriveState::operation_enabled);
    const std::vector<double> home(b.nodes.size(), 0.0);
    ASSERT_TRUE(b.robot->command_positions(home.data(), nullptr).is_ok());
    ASSERT_TRUE(b.robot->wait_until_settled(15.0).is_ok());
}

TEST(EposFaults, HeartbeatLossHalts) {
    SimulatedBert b;
    const FaultOutcome f = fault_during_move(b, [&](double) { b.nodes[1].set_silent(true); });
    ASSERT_TRUE(f.halted);
    EXPECT_LE(f.halt_after_s, 0.1);
    // Whichever watchdog sees it first: the missing TPDOs (50 ms) or the heartbeat (60 ms).
    EXPECT_EQ(f.reason.rfind("joint 1 (neck_tilt, node 2): ", 0), 0u) << f.reason;
    const Status r = b.robot->recover();
    EXPECT_FALSE(r.is_ok());  // the node is still silent
    EXPECT_NE(r.message().find("recovery from"), std::string::npos) << r.message();
    EXPECT_TRUE(b.robot->halted());
    b.nodes[1].set_silent(false);
    const Status again = b.robot->recover();
    EXPECT_TRUE(again.is_ok()) << again.message();
}

TEST(EposFaults, BusOffHalts) {
    SimulatedBert b;
    const FaultOutcome f = fault_during_move(b, [&](double) { b.network->send_error_frame(CAN_ERR_BUSOFF); });
    ASSERT_TRUE(f.halted);
    EXPECT_LE(f.halt_after_s, 0.1);
    EXPECT_EQ(f.reason, "CAN bus error: bus off");
}

TEST(EposFaults, ShortAndMalformedFramesAreDroppedAndTheMoveGoesOn) {
    SimulatedBert b;
    const FaultOutcome f = fault_during_move(b, [&](double) { b.network->send_malformed(); });
    EXPECT_FALSE(f.halted) << f.reason;
    EXPECT_EQ(b.robot->statistics().malformed_frames, 2u);
    EXPECT_TRUE(b.robot->wait_until_settled(10.0).is_ok());
}

TEST(EposFaults, SdoAnswersLaterThanTheTimeoutAreRetried) {
    SimulatedBert b;
    b.nodes[2].set_sdo_delay(0.07);  // later than the 50 ms timeout once; the retry picks it up
    const Status s = b.robot->start();
    EXPECT_TRUE(s.is_ok()) << s.message();
}

TEST(EposFaults, SdoNeverAnsweredFailsTheStartNamingNodeAndObject) {
    SimulatedBert b;
    b.nodes[2].set_sdo_delay(10.0);
    const Status s = b.robot->start();
    EXPECT_EQ(s.code(), Status::Code::timeout);
    EXPECT_EQ(s.message(), "joint 2 (shoulder_flexion, node 3): reading the device type: node 3: SDO 0x1000:00 timed out "
                           "after 3 attempts of 50 ms");
}

TEST(EposFaults, SdoAbortFailsTheStartWithItsMeaning) {
    SimulatedBert b;
    b.nodes[5].refuse_object(0x6083, 0x06090030);
    const Status s = b.robot->start();
    EXPECT_EQ(s.code(), Status::Code::device_error);
    EXPECT_EQ(s.message(), "joint 5 (elbow_flexion, node 6): configuring: node 6: SDO 0x6083:00 aborted with 0x06090030 "
                           "(invalid value for parameter (download only))");
}

void move_under_frame_loss(double loss, bool must_finish) {
    SimulatedBert b;
    ASSERT_TRUE(b.robot->start().is_ok());
    b.network->set_frame_loss(loss, 7);
    const std::vector<double> target = pose(b, 0.5);
    ASSERT_TRUE(b.robot->command_positions(target.data(), nullptr).is_ok());
    const Status s = b.robot->wait_until_settled(10.0);
    if (must_finish) {
        ASSERT_TRUE(s.is_ok()) << s.message();
    }
    if (s.is_ok()) {
        std::vector<double> measured(b.nodes.size());
        ASSERT_TRUE(b.robot->read_positions(measured.data(), nullptr).is_ok());
        for (std::size_t j = 0; j < b.nodes.size(); ++j) EXPECT_NEAR(measured[j], target[j], 1e-3);
    } else {
        // A safe stop: halted, with the reason, every joint braking.
        EXPECT_EQ(s.code(), Status::Code::fault);
        EXPECT_FALSE(b.robot->halt_reason().empty());
        b.robot->run_until(b.now() + 1.0);
        for (const auto &n : b.nodes) EXPECT_EQ(n.velocity_ticks_s(), 0.0);
    }
}

TEST(EposFaults, OnePercentFrameLossIsRidden) { move_under_frame_loss(0.01, true); }
TEST(EposFaults, TenPercentFrameLossEndsSafely) { move_under_frame_loss(0.10, false); }

TEST(EposFaults, NothingMovesAfterAFaultWithoutRecover) {
    SimulatedBert b;
    const FaultOutcome f = fault_during_move(b, [&](double t) { b.nodes[0].inject_fault(0x4210, t, b.network->outbox()); });
    ASSERT_TRUE(f.halted);
    const std::vector<double> home(b.nodes.size(), 0.0);
    const Status refused = b.robot->command_positions(home.data(), nullptr);
    EXPECT_EQ(refused.code(), Status::Code::fault);
    EXPECT_NE(refused.message().find("call recover()"), std::string::npos);
    std::vector<double> before(b.nodes.size()), after(b.nodes.size());
    for (std::size_t j = 0; j < b.nodes.size(); ++j) before[j] = b.nodes[j].true_position_ticks();
    b.robot->run_until(b.now() + 2.0);
    for (std::size_t j = 0; j < b.nodes.size(); ++j) EXPECT_EQ(b.nodes[j].true_position_ticks(), before[j]) << j;
    EXPECT_EQ(b.nodes[0].drive_state(), c402::DriveState::fault);  // no reset without recover()
    ASSERT_TRUE(b.robot->recover().is_ok());
    ASSERT_TRUE(b.robot->command_positions(home.data(), nullptr).is_ok());
    const Status settled = b.robot->wait_until_settled(15.0);
    ASSERT_TRUE(settled.is_ok()) << settled.message();
    EXPECT_EQ(b.nodes[0].object_dictionary().get(0x603F, 0), 0u);
}

// ---- memory ------------------------------------------------------------------------------------------

TEST(EposRobot, ACycleAllocatesNothing) {
    SimulatedBert b;
    b.network->record_traffic(nullptr);
    ASSERT_TRUE(b.robot->start().is_ok());
    const std::vector<double> a = pose(b, 0.5), c = pose(b, 0.1);
    std::vector<double> positions(b.nodes.size());
    amb::test::CountAllocations scope;
    for (int i = 0; i < 500; ++i) {
        if (i % 100 == 0) {
            ASSERT_TRUE(b.robot->command_positions((i / 100) % 2 ? a.data() : c.data(), nullptr).is_ok());
        }
        b.robot->run_until(b.now() + 0.01);
        ASSERT_TRUE(b.robot->read_positions(positions.data(), nullptr).is_ok());
    }
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_GE(b.robot->statistics().syncs, 500u);
}

// ---- property: no target outside the limits ever reaches the bus -------------------------------------

TEST(EposProperty, TenThousandRandomSequencesWithFaultsNeverPutATargetOutsideTheLimitsOnTheBus) {
    amb::host::epos::EposRobotConfig config;
    SimulatedBert b(config);
    ASSERT_TRUE(b.robot->start().is_ok());
    std::mt19937 random(2016);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const std::size_t n = b.nodes.size();
    std::vector<double> lower(n), upper(n), ticks_per_rad(n);
    for (std::size_t j = 0; j < n; ++j) {
        const auto range = b.config.joints[j].exploratory_limits();  // never homed in this test
        lower[j] = range.lower_rad, upper[j] = range.upper_rad;
        ticks_per_rad[j] = amb::host::JointUnits(b.config.joints[j]).ticks_per_rad();
    }
    int violations = 0, refused = 0, accepted = 0, faults = 0, rpdos_checked = 0;
    std::vector<double> target(n), speed(n);
    for (int sequence = 0; sequence < 10000; ++sequence) {
        const int commands = 1 + static_cast<int>(unit(random) * 3);
        for (int c = 0; c < commands; ++c) {
            for (std::size_t j = 0; j < n; ++j) {
                const bool wild = unit(random) < 0.2;
                target[j] = wild ? (unit(random) - 0.5) * 6.0 : lower[j] + unit(random) * (upper[j] - lower[j]);
                speed[j] = unit(random) < 0.05 ? -1.0 : 0.05 + unit(random) * 3.0;
            }
            const Status s = b.robot->command_positions(target.data(), speed.data());
            (s.is_ok() ? accepted : refused) += 1;
            b.robot->run_until(b.now() + 0.01 * (1 + static_cast<int>(unit(random) * 3)));
        }
        const double fault = unit(random);
        if (fault < 0.01) {
            const std::size_t j = static_cast<std::size_t>(unit(random) * n) % n;
            const double kind = unit(random);
            if (kind < 0.4) b.nodes[j].inject_fault(0x8611, b.now(), b.network->outbox());
            else if (kind < 0.6) b.nodes[j].reboot(b.now(), b.network->outbox());
            else if (kind < 0.8) b.network->send_error_frame(CAN_ERR_BUSOFF);
            else b.network->send_malformed();
            ++faults;
        } else if (fault < 0.02) {
            b.network->set_frame_loss(unit(random) * 0.1, static_cast<std::uint32_t>(sequence));
        } else if (fault < 0.03) {
            b.network->set_frame_loss(0.0, 0);
        }
        if (b.robot->halted()) {
            b.network->set_frame_loss(0.0, 0);
            b.robot->run_until(b.now() + 0.05);
            const Status r = b.robot->recover();
            ASSERT_TRUE(r.is_ok()) << r.message();
        }
        for (const CanFrame &f : b.traffic) {
            if ((f.id & 0x780) != 0x200 || f.len != 6) continue;  // RPDO1 of a node: controlword + target
            const std::size_t j = (f.id & 0x7F) - 1;
            const double angle = static_cast<std::int32_t>(amb::host::canopen::get_u32(f.data.data() + 2)) / ticks_per_rad[j];
            const double half_tick = 0.5 / ticks_per_rad[j];
            violations += angle < lower[j] - half_tick || angle > upper[j] + half_tick;
            ++rpdos_checked;
        }
        b.traffic.clear();
    }
    RecordProperty("limit_violations", violations);
    EXPECT_EQ(violations, 0);
    EXPECT_GT(refused, 1000);   // the sequences did try to leave the limits
    EXPECT_GT(accepted, 1000);
    EXPECT_GT(faults, 50);
    EXPECT_GT(rpdos_checked, 100000);
}

}  // namespace
