// Ticks and motor rpm from radians (metres for a prismatic joint): exact on known values, round trips within
// half a tick.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "config/joint_units.hpp"

namespace {

amb::host::JointConfig joint(std::int64_t counts, double gear) {
    amb::host::JointConfig j;
    j.encoder_counts_per_rev = counts;
    j.gear_ratio = gear;
    return j;
}

TEST(JointUnits, OneJointRevolutionIsCountsTimesGear) {
    const amb::host::JointUnits units(joint(2000, 160.0));
    EXPECT_EQ(units.ticks_from_rad(2.0 * M_PI), 320000);
    EXPECT_EQ(units.ticks_from_rad(-M_PI / 2.0), -80000);
    EXPECT_DOUBLE_EQ(units.rad_from_ticks(80000), M_PI / 2.0);
}

TEST(JointUnits, RoundTripIsWithinHalfATick) {
    const amb::host::JointUnits units(joint(2000, 100.0));
    const double half_tick_rad = 0.5 / units.ticks_per_rad();
    for (double angle = -1.7; angle < 1.7; angle += 0.0137)
        EXPECT_LE(std::fabs(units.rad_from_ticks(units.ticks_from_rad(angle)) - angle), half_tick_rad + 1e-15);
}

TEST(JointUnits, SaturatesInsteadOfOverflowing) {
    const amb::host::JointUnits units(joint(2000, 100.0));
    EXPECT_EQ(units.ticks_from_rad(1e9), std::numeric_limits<std::int32_t>::max());
    EXPECT_EQ(units.ticks_from_rad(-1e9), std::numeric_limits<std::int32_t>::min());
    EXPECT_EQ(units.ticks_from_rad(std::nan("")), 0);
}

TEST(JointUnits, MotorRpmFromJointSpeed) {
    const amb::host::JointUnits units(joint(2000, 160.0));
    // 1 joint rev/s = 160 motor rev/s = 9600 rpm.
    EXPECT_EQ(units.motor_rpm_from_rad_s(2.0 * M_PI), 9600u);
    EXPECT_EQ(units.motor_rpm_from_rad_s(0.0), 0u);
    EXPECT_EQ(units.motor_rpm_from_rad_s(1e-6), 1u);  // a positive speed never becomes "stop"
    EXPECT_DOUBLE_EQ(units.rad_s_from_motor_rpm(9600), 2.0 * M_PI);
}

TEST(JointUnits, APrismaticJointTurnsOneLeadPerOutputRevolution) {
    amb::host::JointConfig rail = joint(2000, 10.0);
    rail.type = amb::host::JointType::prismatic;
    rail.lead_m = 0.005;
    const amb::host::JointUnits units(rail);
    // 5 mm = one output revolution = 10 motor revolutions = 20000 ticks.
    EXPECT_EQ(units.ticks_from_rad(0.005), 20000);
    EXPECT_EQ(units.ticks_from_rad(-0.001), -4000);
    EXPECT_DOUBLE_EQ(units.rad_from_ticks(4000), 0.001);
    // 5 mm/s = 1 output rev/s = 10 motor rev/s = 600 rpm.
    EXPECT_EQ(units.motor_rpm_from_rad_s(0.005), 600u);
    EXPECT_DOUBLE_EQ(units.rad_s_from_motor_rpm(600), 0.005);
}

}  // namespace
