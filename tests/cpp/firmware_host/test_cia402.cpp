// CiA 402: statusword decoding, controlword transitions, and the trapezoidal profile a drive follows.
#include <gtest/gtest.h>

#include <cmath>

#include "devices/canopen/402/drive_state.hpp"
#include "devices/canopen/402/profile_motion.hpp"

namespace {

using namespace amb::host::canopen::cia402;

TEST(DriveState, StatuswordsOfEveryState) {
    EXPECT_EQ(state_from_statusword(0x0140), DriveState::switch_on_disabled);  // the captured EPOS
    EXPECT_EQ(state_from_statusword(0x0221), DriveState::ready_to_switch_on);
    EXPECT_EQ(state_from_statusword(0x0233), DriveState::switched_on);
    EXPECT_EQ(state_from_statusword(0x0637), DriveState::operation_enabled);
    EXPECT_EQ(state_from_statusword(0x0217), DriveState::quick_stop_active);
    EXPECT_EQ(state_from_statusword(0x0208), DriveState::fault);
    EXPECT_EQ(state_from_statusword(0x020F), DriveState::fault_reaction_active);
    EXPECT_EQ(state_from_statusword(0x0000), DriveState::not_ready_to_switch_on);
    for (DriveState s : {DriveState::switch_on_disabled, DriveState::ready_to_switch_on, DriveState::switched_on,
                         DriveState::operation_enabled, DriveState::quick_stop_active, DriveState::fault})
        EXPECT_EQ(state_from_statusword(statusword_bits(s)), s) << drive_state_name(s);
}

TEST(DriveState, TheMastersCommandsReachOperationEnabled) {
    DriveState s = DriveState::switch_on_disabled;
    for (int step = 0; step < 3; ++step) s = next_state(s, controlword_towards_enabled(s), false);
    EXPECT_EQ(s, DriveState::operation_enabled);
    EXPECT_EQ(controlword_towards_enabled(DriveState::switch_on_disabled), 0x06);
    EXPECT_EQ(controlword_towards_enabled(DriveState::ready_to_switch_on), 0x07);
    EXPECT_EQ(controlword_towards_enabled(DriveState::switched_on), 0x0F);
}

TEST(DriveState, QuickStopAndFaultNeedExplicitCommands) {
    EXPECT_EQ(next_state(DriveState::operation_enabled, cw_quick_stop, false), DriveState::quick_stop_active);
    EXPECT_EQ(next_state(DriveState::quick_stop_active, cw_enable_operation, false), DriveState::quick_stop_active);
    EXPECT_EQ(next_state(DriveState::quick_stop_active, cw_disable_voltage, false), DriveState::switch_on_disabled);
    EXPECT_EQ(next_state(DriveState::fault, cw_fault_reset, false), DriveState::fault);  // no edge, no reset
    EXPECT_EQ(next_state(DriveState::fault, cw_enable_operation, false), DriveState::fault);
    EXPECT_EQ(next_state(DriveState::fault, cw_fault_reset, true), DriveState::switch_on_disabled);
    EXPECT_EQ(next_state(DriveState::operation_enabled, cw_shutdown, false), DriveState::ready_to_switch_on);
    EXPECT_EQ(next_state(DriveState::operation_enabled, cw_disable_voltage, false), DriveState::switch_on_disabled);
}

TEST(ProfileMotion, TrapezoidRespectsSpeedAndAccelerationAndLandsOnTarget) {
    ProfileMotion m;
    const double v_max = 5000, a = 20000, dt = 0.0005, target = 12345;
    double v_peak = 0, t = 0, previous_v = 0;
    bool done = false;
    while (!done && t < 10) {
        done = m.step_towards(target, v_max, a, a, dt);
        v_peak = std::max(v_peak, std::fabs(m.velocity));
        EXPECT_LE(std::fabs(m.velocity - previous_v), a * dt * (1 + 1e-9));
        EXPECT_LE(m.position, target);
        previous_v = m.velocity;
        t += dt;
    }
    ASSERT_TRUE(done);
    EXPECT_EQ(m.position, target);
    EXPECT_NEAR(v_peak, v_max, 1e-6);
    // Time of a trapezoid: d / v + v / a.
    EXPECT_NEAR(t, target / v_max + v_max / a, 0.01);
    // Short move: a triangle that never reaches v_max.
    ProfileMotion short_move;
    v_peak = 0;
    while (!short_move.step_towards(-100, v_max, a, a, dt)) v_peak = std::max(v_peak, std::fabs(short_move.velocity));
    EXPECT_LT(v_peak, std::sqrt(a * 100) * 1.05);
    EXPECT_EQ(short_move.position, -100);
}

TEST(ProfileMotion, StoppingBrakesAtTheDeceleration) {
    ProfileMotion m;
    m.velocity = 1000;
    double t = 0;
    while (!m.step_stop(4000, 0.001)) t += 0.001;
    EXPECT_NEAR(t, 0.25, 0.002);
    EXPECT_NEAR(m.position, 1000.0 * 1000.0 / (2 * 4000), 1.0);  // v^2 / 2a
}

}  // namespace

namespace {

TEST(ProfileMotion, AMoveEndingAHairFromTheTargetStillArrives) {
    amb::host::canopen::cia402::ProfileMotion m;
    m.position = 1e-12;
    EXPECT_TRUE(m.step_towards(0.0, 100, 1000, 1000, 0.001));
    EXPECT_EQ(m.position, 0.0);
}

}  // namespace
