// The zero-reference model (Mooring et al. 1991): forward kinematics as a product of exponentials against
// closed forms, neck joints that move the camera, the axes at other poses, and refused inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "kinematics_support.hpp"

namespace {

using namespace amb::test;

amb_joint revolute(int robot_joint, const Vec3 &direction, const Vec3 &point, double reference = 0.0) {
    amb_joint j{};
    j.type = AMB_JOINT_REVOLUTE;
    j.robot_joint = robot_joint;
    for (int k = 0; k < 3; ++k) {
        j.direction[k] = direction[k];
        j.point[k] = point[k];
    }
    j.reference_position = reference;
    return j;
}

Mat4 forward(amb_chain *chain, const std::vector<double> &readings) {
    double t[16];
    EXPECT_EQ(amb_chain_forward(chain, readings.data(), t), AMB_OK) << amb_chain_last_error(chain);
    return from_row_major(t);
}

TEST(Chain, PlanarArmMatchesItsClosedForm) {
    // Two revolute joints about z, links of 0.3 m and 0.25 m, measured at readings (0.2, -0.4).
    const double l1 = 0.3, l2 = 0.25, r1 = 0.2, r2 = -0.4;
    ChainInMemory chain({4});
    ASSERT_EQ(chain.status, AMB_OK);
    const Vec3 elbow(l1 * std::cos(r1), l1 * std::sin(r1), 0.0);
    const Vec3 hand = elbow + l2 * Vec3(std::cos(r1 + r2), std::sin(r1 + r2), 0.0);
    const amb_joint joints[2] = {revolute(0, Vec3::UnitZ(), Vec3::Zero(), r1), revolute(1, Vec3::UnitZ(), elbow, r2)};
    const std::vector<double> m = row_major(make_pose(Mat3(Eigen::AngleAxisd(r1 + r2, Vec3::UnitZ())), hand));
    ASSERT_EQ(amb_chain_set(chain.handle, joints, 2, m.data()), AMB_OK);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int trial = 0; trial < 100; ++trial) {
        const double q1 = angle(rng), q2 = angle(rng);
        const Mat4 t = forward(chain.handle, {q1, q2});
        const Vec3 expected(l1 * std::cos(q1) + l2 * std::cos(q1 + q2), l1 * std::sin(q1) + l2 * std::sin(q1 + q2), 0.0);
        EXPECT_NEAR((t.topRightCorner<3, 1>() - expected).norm(), 0.0, 1e-12);
        EXPECT_NEAR(rotation_between(t, make_pose(Mat3(Eigen::AngleAxisd(q1 + q2, Vec3::UnitZ())), expected)), 0.0, 1e-12);
    }
    // At the reference readings the model is the measured hand pose.
    EXPECT_NEAR(translation_between(forward(chain.handle, {r1, r2}), from_row_major(m.data())), 0.0, 1e-15);
}

TEST(Chain, NeckJointsEnterFirstWithTheAxisTheCameraSeesTheHandTurnAbout) {
    // A world with a camera on a pan joint (about the world's z at the origin) and an arm joint elsewhere.
    // The camera sees T_cam_hand = T_world_cam(pan)^-1 T_world_hand(arm). In the camera's frame at the
    // reference pose the pan joint is the line the hand appears to turn about: its direction reversed.
    const Vec3 pan_axis = Vec3::UnitZ(), arm_axis = Vec3(0.0, 1.0, 0.0), arm_point(0.5, 0.2, 0.1);
    const Mat4 world_cam0 = make_pose(Mat3(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX())), Vec3(0.0, 0.0, 0.4));
    const Mat4 world_hand0 = make_pose(Mat3::Identity(), Vec3(0.7, 0.2, 0.3));
    auto spin = [](const Vec3 &u, const Vec3 &c, double q) {
        const Mat3 r = Eigen::AngleAxisd(q, u).toRotationMatrix();
        return make_pose(r, c - r * c);
    };
    auto seen = [&](double pan, double arm) {
        return Mat4((spin(pan_axis, Vec3::Zero(), pan) * world_cam0).inverse() * spin(arm_axis, arm_point, arm) *
                    world_hand0);
    };
    const Mat4 cam_world = world_cam0.inverse();
    const Vec3 pan_in_cam = -(cam_world.topLeftCorner<3, 3>() * pan_axis);
    const Vec3 pan_point_in_cam = cam_world.topRightCorner<3, 1>();
    const Vec3 arm_in_cam = cam_world.topLeftCorner<3, 3>() * arm_axis;
    const Vec3 arm_point_in_cam = cam_world.topLeftCorner<3, 3>() * arm_point + cam_world.topRightCorner<3, 1>();
    // Robot order: pan is reading 0, the arm reading 1; chain order is the same here (camera first).
    const amb_joint joints[2] = {revolute(0, pan_in_cam, pan_point_in_cam), revolute(1, arm_in_cam, arm_point_in_cam)};
    ChainInMemory chain({2});
    const std::vector<double> hand = row_major(seen(0.0, 0.0));
    ASSERT_EQ(amb_chain_set(chain.handle, joints, 2, hand.data()), AMB_OK);
    for (double pan : {-0.6, 0.0, 0.3})
        for (double arm : {-1.0, 0.5}) {
            const Mat4 t = forward(chain.handle, {pan, arm});
            EXPECT_NEAR(translation_between(t, seen(pan, arm)), 0.0, 1e-12);
            EXPECT_NEAR(rotation_between(t, seen(pan, arm)), 0.0, 1e-12);
        }
}

TEST(Chain, ReadingsAreTakenInTheRobotsOrder) {
    // The same planar arm with the robot numbering its joints the other way round.
    ChainInMemory chain({2});
    const amb_joint joints[2] = {revolute(1, Vec3::UnitZ(), Vec3::Zero()), revolute(0, Vec3::UnitZ(), Vec3(0.3, 0, 0))};
    const std::vector<double> hand = row_major(make_pose(Mat3::Identity(), Vec3(0.5, 0, 0)));
    ASSERT_EQ(amb_chain_set(chain.handle, joints, 2, hand.data()), AMB_OK);
    // Robot reading 1 turns the base joint by 90 degrees: the whole arm points along y.
    const Mat4 t = forward(chain.handle, {0.0, M_PI / 2});
    EXPECT_NEAR((t.topRightCorner<3, 1>() - Vec3(0, 0.5, 0)).norm(), 0.0, 1e-12);
}

TEST(Chain, AxesMoveWithTheJointsBeforeThem) {
    ChainInMemory chain({2});
    const amb_joint joints[2] = {revolute(0, Vec3::UnitZ(), Vec3::Zero()), revolute(1, Vec3::UnitX(), Vec3(0.3, 0, 0))};
    const std::vector<double> hand = row_major(make_pose(Mat3::Identity(), Vec3(0.5, 0, 0)));
    ASSERT_EQ(amb_chain_set(chain.handle, joints, 2, hand.data()), AMB_OK);
    amb_joint moved[2];
    const double readings[2] = {M_PI / 2, 1.0};
    ASSERT_EQ(amb_chain_axes(chain.handle, readings, moved), AMB_OK);
    EXPECT_NEAR((Vec3(moved[0].direction[0], moved[0].direction[1], moved[0].direction[2]) - Vec3::UnitZ()).norm(), 0, 1e-15);
    EXPECT_NEAR((Vec3(moved[1].direction[0], moved[1].direction[1], moved[1].direction[2]) - Vec3::UnitY()).norm(), 0, 1e-12);
    EXPECT_NEAR((Vec3(moved[1].point[0], moved[1].point[1], moved[1].point[2]) - Vec3(0, 0.3, 0)).norm(), 0, 1e-12);
}

TEST(Chain, PrismaticJointsSlideAlongTheirDirection) {
    ChainInMemory chain({2});
    amb_joint slide = revolute(0, Vec3(0, 0.6, 0.8), Vec3(5, 5, 5), 0.1);  // the point does not matter
    slide.type = AMB_JOINT_PRISMATIC;
    const amb_joint joints[2] = {slide, revolute(1, Vec3::UnitZ(), Vec3::Zero())};
    const std::vector<double> hand = row_major(make_pose(Mat3::Identity(), Vec3(0.2, 0, 0.5)));
    ASSERT_EQ(amb_chain_set(chain.handle, joints, 2, hand.data()), AMB_OK);
    const Mat4 t = forward(chain.handle, {0.35, 0.0});
    EXPECT_NEAR((t.topRightCorner<3, 1>() - Vec3(0.2, 0.6 * 0.25, 0.5 + 0.8 * 0.25)).norm(), 0.0, 1e-15);
}

TEST(Chain, RefusesBadJointsAndKeepsTheChainItHad) {
    ChainInMemory chain({3});
    const amb_joint good[2] = {revolute(0, Vec3::UnitZ(), Vec3::Zero()), revolute(1, Vec3::UnitX(), Vec3::Zero())};
    const std::vector<double> hand = row_major(make_pose(Mat3::Identity(), Vec3(0.5, 0, 0)));
    ASSERT_EQ(amb_chain_set(chain.handle, good, 2, hand.data()), AMB_OK);
    auto refused = [&](const amb_joint *joints, int count, const char *reason, int status = AMB_E_INVALID_ARGUMENT) {
        EXPECT_EQ(amb_chain_set(chain.handle, joints, count, hand.data()), status);
        EXPECT_NE(std::string(amb_chain_last_error(chain.handle)).find(reason), std::string::npos)
            << amb_chain_last_error(chain.handle);
        EXPECT_EQ(amb_chain_joint_count(chain.handle), 2);
    };
    const amb_joint twice[2] = {revolute(0, Vec3::UnitZ(), Vec3::Zero()), revolute(0, Vec3::UnitX(), Vec3::Zero())};
    refused(twice, 2, "both driven by robot_joint 0");
    const amb_joint outside[1] = {revolute(3, Vec3::UnitZ(), Vec3::Zero())};
    refused(outside, 1, "robot_joint 3 is outside 0..0");
    const amb_joint long_axis[1] = {revolute(0, Vec3(0, 0, 1.5), Vec3::Zero())};
    refused(long_axis, 1, "joint 0 direction has length 1.5");
    amb_joint strange = revolute(0, Vec3::UnitZ(), Vec3::Zero());
    strange.type = 7;
    refused(&strange, 1, "type 7");
    const amb_joint four[4] = {revolute(0, Vec3::UnitZ(), Vec3::Zero()), revolute(1, Vec3::UnitZ(), Vec3::Zero()),
                               revolute(2, Vec3::UnitZ(), Vec3::Zero()), revolute(3, Vec3::UnitZ(), Vec3::Zero())};
    refused(four, 4, "exceed max_joints 3", AMB_E_CAPACITY);
    const double nan_readings[2] = {0.0, NAN};
    double t[16];
    EXPECT_EQ(amb_chain_forward(chain.handle, nan_readings, t), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_chain_last_error(chain.handle)).find("readings[1]"), std::string::npos);
}

TEST(Chain, ForwardKinematicsMakesNoAllocation) {
    std::mt19937 rng(2);
    const RandomArm arm = random_arm(rng, 9, true);
    ChainInMemory chain({9});
    const std::vector<double> hand = row_major(arm.hand);
    ASSERT_EQ(amb_chain_set(chain.handle, arm.joints.data(), 9, hand.data()), AMB_OK);
    std::vector<double> readings(9, 0.1);
    std::vector<amb_joint> moved(9);
    double t[16];
    CountAllocations scope;
    for (int i = 0; i < 1000; ++i) {
        readings[i % 9] += 0.01;
        ASSERT_EQ(amb_chain_forward(chain.handle, readings.data(), t), AMB_OK);
        ASSERT_EQ(amb_chain_axes(chain.handle, readings.data(), moved.data()), AMB_OK);
    }
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
