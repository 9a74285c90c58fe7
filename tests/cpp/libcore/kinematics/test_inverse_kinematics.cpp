// Damped-least-squares inverse kinematics in camera space: reachable targets are reached within the joint
// limits, frozen joints stay put, unreachable targets are reported with the best pose, no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "kinematics_support.hpp"

namespace {

using namespace amb::test;

// A 7-joint arm of human proportions (3 shoulder axes meeting, elbow, 3 wrist axes meeting) placed in
// front of the camera, every reading 0 at the reference pose.
struct HumanArm {
    std::vector<amb_joint> joints;
    Mat4 hand;
    std::vector<double> lower{-1.6, -0.3, -1.5, -1.2, -1.6, -1.0, -0.5};
    std::vector<double> upper{1.6, 1.6, 1.5, 1.0, 1.6, 1.0, 0.5};
};

HumanArm human_arm() {
    const Mat4 cam_base = make_pose(Mat3(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized())), Vec3(-0.2, -0.1, 0.5));
    const Vec3 shoulder(0, 0, 0), elbow(0, 0.28, 0), wrist(0, 0.28, 0.25);
    const Vec3 axes[7] = {Vec3::UnitX(), Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX(), Vec3::UnitZ(), Vec3::UnitX(),
                          Vec3::UnitY()};
    const Vec3 points[7] = {shoulder, shoulder, shoulder, elbow, elbow, wrist, wrist};
    HumanArm arm;
    for (int i = 0; i < 7; ++i) {
        amb_joint j{};
        j.type = AMB_JOINT_REVOLUTE;
        j.robot_joint = i;
        const Vec3 u = cam_base.topLeftCorner<3, 3>() * axes[i];
        const Vec3 c = cam_base.topLeftCorner<3, 3>() * points[i] + cam_base.topRightCorner<3, 1>();
        for (int k = 0; k < 3; ++k) {
            j.direction[k] = u[k];
            j.point[k] = c[k];
        }
        arm.joints.push_back(j);
    }
    arm.hand = cam_base * make_pose(Mat3::Identity(), wrist + Vec3(0, 0, 0.08));
    return arm;
}

amb_ik_options options() {
    amb_ik_options o{};
    o.damping = 0.01;
    o.rotation_weight_m = 0.1;
    o.position_tolerance_m = 1e-6;
    o.rotation_tolerance_rad = 1e-5;
    o.max_step = 0.2;
    o.max_iterations = 300;
    return o;
}

struct Solver {
    explicit Solver(const HumanArm &a) : arm(a), chain({8}) {
        const std::vector<double> hand = row_major(arm.hand);
        EXPECT_EQ(amb_chain_set(chain.handle, arm.joints.data(), 7, hand.data()), AMB_OK);
    }
    Mat4 forward(const std::vector<double> &readings) {
        double t[16];
        EXPECT_EQ(amb_chain_forward(chain.handle, readings.data(), t), AMB_OK);
        return from_row_major(t);
    }
    HumanArm arm;
    ChainInMemory chain;
};

std::vector<double> random_readings(std::mt19937 &rng, const HumanArm &arm, double margin = 0.0) {
    std::vector<double> q(7);
    for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(arm.lower[i] + margin, arm.upper[i] - margin)(rng);
    return q;
}

TEST(InverseKinematics, ReachesReachableTargetsWithinTheLimits) {
    Solver s(human_arm());
    std::mt19937 rng(1);
    const amb_ik_options o = options();
    int converged = 0;
    const int trials = 200;
    for (int trial = 0; trial < trials; ++trial) {
        const Mat4 target = s.forward(random_readings(rng, s.arm));
        const std::vector<double> m = row_major(target);
        std::vector<double> q(7, 0.0);
        amb_ik_result result{};
        const int status = amb_chain_inverse(s.chain.handle, m.data(), s.arm.lower.data(), s.arm.upper.data(), &o,
                                             q.data(), &result);
        for (int i = 0; i < 7; ++i) {
            EXPECT_GE(q[i], s.arm.lower[i]);
            EXPECT_LE(q[i], s.arm.upper[i]);
        }
        // What the solver reports is what forward kinematics of its answer gives.
        const Mat4 reached = s.forward(q);
        EXPECT_NEAR(translation_between(reached, target), result.position_error_m, 1e-12);
        if (status == AMB_OK) {
            ++converged;
            EXPECT_LE(translation_between(reached, target), o.position_tolerance_m);
            EXPECT_LE(rotation_between(reached, target), o.rotation_tolerance_rad);
        } else {
            EXPECT_EQ(status, AMB_E_NOT_CONVERGED);
        }
    }
    RecordProperty("converged", converged);
    EXPECT_GE(converged, trials * 9 / 10) << converged << " of " << trials;
}

TEST(InverseKinematics, PositionOnlyTargetsAndFrozenJointsWithRestarts) {
    // A single start can end in a local minimum against a limit (reported as AMB_E_NOT_CONVERGED); a caller
    // restarts from other readings. Every target here is reached within five starts.
    Solver s(human_arm());
    std::mt19937 rng(2);
    amb_ik_options o = options();
    o.rotation_weight_m = 0.0;
    int restarts = 0;
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> truth = random_readings(rng, s.arm, 0.1);
        truth[2] = 0.0;  // the frozen joint stays at its reference
        const std::vector<double> m = row_major(s.forward(truth));
        std::vector<double> lower = s.arm.lower, upper = s.arm.upper;
        lower[2] = upper[2] = 0.0;
        std::vector<double> q(7, 0.0);
        int status = AMB_E_NOT_CONVERGED;
        for (int start = 0; start < 5 && status != AMB_OK; ++start) {
            if (start > 0) {
                q = random_readings(rng, s.arm);
                ++restarts;
            }
            status = amb_chain_inverse(s.chain.handle, m.data(), lower.data(), upper.data(), &o, q.data(), nullptr);
            EXPECT_EQ(q[2], 0.0);
        }
        ASSERT_EQ(status, AMB_OK) << amb_chain_last_error(s.chain.handle);
        EXPECT_LE(translation_between(s.forward(q), from_row_major(m.data())), o.position_tolerance_m);
    }
    RecordProperty("restarts", restarts);
    EXPECT_LE(restarts, 10);
}

TEST(InverseKinematics, AnUnreachableTargetGivesTheNearestPoseFound) {
    Solver s(human_arm());
    const amb_ik_options o = options();
    Mat4 target = s.arm.hand;
    target(2, 3) += 2.0;  // two metres beyond the hand: out of reach
    const std::vector<double> m = row_major(target);
    std::vector<double> q(7, 0.0);
    amb_ik_result result{};
    EXPECT_EQ(amb_chain_inverse(s.chain.handle, m.data(), s.arm.lower.data(), s.arm.upper.data(), &o, q.data(), &result),
              AMB_E_NOT_CONVERGED);
    EXPECT_NE(std::string(amb_chain_last_error(s.chain.handle)).find("no solution within 300 iterations"),
              std::string::npos);
    EXPECT_GT(result.position_error_m, 1.0);
    EXPECT_LT(result.position_error_m, translation_between(s.arm.hand, target));
    for (int i = 0; i < 7; ++i) EXPECT_TRUE(q[i] >= s.arm.lower[i] && q[i] <= s.arm.upper[i]);
}

TEST(InverseKinematics, RefusesBadRequests) {
    Solver s(human_arm());
    amb_ik_options o = options();
    const std::vector<double> m = row_major(s.arm.hand);
    std::vector<double> q(7, 0.0), lower = s.arm.lower;
    lower[4] = 2.0;  // above its upper limit
    EXPECT_EQ(amb_chain_inverse(s.chain.handle, m.data(), lower.data(), s.arm.upper.data(), &o, q.data(), nullptr),
              AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_chain_last_error(s.chain.handle)).find("robot joint 4"), std::string::npos);
    o.damping = 0.0;
    EXPECT_EQ(amb_chain_inverse(s.chain.handle, m.data(), s.arm.lower.data(), s.arm.upper.data(), &o, q.data(), nullptr),
              AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_chain_last_error(s.chain.handle)).find("damping"), std::string::npos);
}

TEST(InverseKinematics, MakesNoAllocation) {
    Solver s(human_arm());
    std::mt19937 rng(3);
    const amb_ik_options o = options();
    std::vector<std::vector<double>> targets;
    for (int i = 0; i < 50; ++i) targets.push_back(row_major(s.forward(random_readings(rng, s.arm))));
    std::vector<double> q(7, 0.0);
    CountAllocations scope;
    for (const auto &target : targets)
        amb_chain_inverse(s.chain.handle, target.data(), s.arm.lower.data(), s.arm.upper.data(), &o, q.data(), nullptr);
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
