// Mooring's conversion to Denavit-Hartenberg parameters: round trips keep the forward kinematics, and a
// textbook table comes back with its link lengths, offsets and twists.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "amb/amb.h"
#include "kinematics_support.hpp"

namespace {

using namespace amb::test;

// Standard DH written out independently of libcore: Rz(theta) Tz(d) Tx(a) Rx(alpha).
Mat4 dh_link(double theta, double d, double a, double alpha) {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.rotate(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
    t.translate(Vec3(0, 0, d));
    t.translate(Vec3(a, 0, 0));
    t.rotate(Eigen::AngleAxisd(alpha, Vec3::UnitX()));
    return t.matrix();
}

Mat4 dh_forward(const std::vector<amb_dh_row> &rows, const Mat4 &base, const Mat4 &tool, const std::vector<double> &q) {
    Mat4 t = base;
    for (const amb_dh_row &row : rows) {
        const double reading = q[row.robot_joint];
        const bool revolute = row.type == AMB_JOINT_REVOLUTE;
        t = t * dh_link(row.theta_rad + (revolute ? reading : 0.0), row.d_m + (revolute ? 0.0 : reading), row.a_m,
                        row.alpha_rad);
    }
    return t * tool;
}

Mat4 forward(amb_chain *chain, const std::vector<double> &q) {
    double t[16];
    EXPECT_EQ(amb_chain_forward(chain, q.data(), t), AMB_OK);
    return from_row_major(t);
}

std::vector<double> random_readings(std::mt19937 &rng, int n) {
    std::uniform_real_distribution<double> reading(-1.5, 1.5);
    std::vector<double> q(n);
    for (double &x : q) x = reading(rng);
    return q;
}

TEST(DenavitHartenberg, RandomArmsConvertWithTheSameForwardKinematics) {
    std::mt19937 rng(1);
    for (int trial = 0; trial < 100; ++trial) {
        const int n = 1 + trial % 9;
        const RandomArm arm = random_arm(rng, n, true);
        ChainInMemory chain({n});
        const std::vector<double> hand = row_major(arm.hand);
        ASSERT_EQ(amb_chain_set(chain.handle, arm.joints.data(), n, hand.data()), AMB_OK);
        std::vector<amb_dh_row> rows(n);
        double base[16], tool[16];
        ASSERT_EQ(amb_chain_to_dh(chain.handle, rows.data(), base, tool), AMB_OK) << amb_chain_last_error(chain.handle);
        for (int k = 0; k < 5; ++k) {
            const std::vector<double> q = random_readings(rng, n);
            const Mat4 expected = forward(chain.handle, q);
            const Mat4 got = dh_forward(rows, from_row_major(base), from_row_major(tool), q);
            EXPECT_LT(translation_between(got, expected), 1e-9) << "trial " << trial;
            EXPECT_LT(rotation_between(got, expected), 1e-9) << "trial " << trial;
        }
        // And back: the zero-reference model of the table is the same arm.
        ChainInMemory back({n});
        ASSERT_EQ(amb_chain_set_dh(back.handle, rows.data(), n, base, tool), AMB_OK) << amb_chain_last_error(back.handle);
        const std::vector<double> q = random_readings(rng, n);
        EXPECT_LT(translation_between(forward(back.handle, q), forward(chain.handle, q)), 1e-9);
        EXPECT_LT(rotation_between(forward(back.handle, q), forward(chain.handle, q)), 1e-9);
    }
}

TEST(DenavitHartenberg, ParallelAndCoincidentAxesConvert) {
    // A planar arm (parallel axes) followed by a joint on the same line as the last: DH's degenerate cases.
    auto joint = [](int r, const Vec3 &u, const Vec3 &c) {
        amb_joint j{};
        j.type = AMB_JOINT_REVOLUTE;
        j.robot_joint = r;
        for (int k = 0; k < 3; ++k) {
            j.direction[k] = u[k];
            j.point[k] = c[k];
        }
        return j;
    };
    const std::vector<amb_joint> joints = {joint(0, Vec3::UnitZ(), Vec3(0, 0, 1)), joint(1, Vec3::UnitZ(), Vec3(0.3, 0, 1)),
                                           joint(2, -Vec3::UnitZ(), Vec3(0.3, 0, 0.4)), joint(3, Vec3::UnitX(), Vec3(0.5, 0, 1))};
    ChainInMemory chain({4});
    const std::vector<double> hand = row_major(make_pose(Mat3::Identity(), Vec3(0.6, 0, 1)));
    ASSERT_EQ(amb_chain_set(chain.handle, joints.data(), 4, hand.data()), AMB_OK);
    std::vector<amb_dh_row> rows(4);
    double base[16], tool[16];
    ASSERT_EQ(amb_chain_to_dh(chain.handle, rows.data(), base, tool), AMB_OK);
    EXPECT_NEAR(rows[0].a_m, 0.3, 1e-12);  // the common normal of two parallel lines
    EXPECT_NEAR(rows[1].a_m, 0.0, 1e-12);  // coincident lines
    EXPECT_NEAR(std::fabs(rows[1].alpha_rad), M_PI, 1e-12);
    std::mt19937 rng(2);
    for (int k = 0; k < 20; ++k) {
        const std::vector<double> q = random_readings(rng, 4);
        EXPECT_LT(translation_between(dh_forward(rows, from_row_major(base), from_row_major(tool), q),
                                      forward(chain.handle, q)), 1e-12);
    }
}

TEST(DenavitHartenberg, ATextbookTableComesBack) {
    // The KUKA LBR iiwa 14's table (a = 0, alternating twists of 90 degrees, d = 0.36, 0.42, 0.4, 0.126).
    const double d[7] = {0.36, 0.0, 0.42, 0.0, 0.4, 0.0, 0.126};
    const double alpha[7] = {-M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, M_PI / 2, 0.0};
    std::vector<amb_dh_row> table(7);
    for (int i = 0; i < 7; ++i) table[i] = {AMB_JOINT_REVOLUTE, i, 0.0, d[i], 0.0, alpha[i]};
    const Mat4 base = make_pose(Mat3(Eigen::AngleAxisd(0.7, Vec3(0.2, 1, 0.3).normalized())), Vec3(0.1, 0.2, 1.2));
    const Mat4 tool = make_pose(Mat3::Identity(), Vec3(0.02, 0.0, 0.05));
    ChainInMemory chain({7});
    const std::vector<double> b = row_major(base), t = row_major(tool);
    ASSERT_EQ(amb_chain_set_dh(chain.handle, table.data(), 7, b.data(), t.data()), AMB_OK);
    std::vector<amb_dh_row> rows(7);
    double base_back[16], tool_back[16];
    ASSERT_EQ(amb_chain_to_dh(chain.handle, rows.data(), base_back, tool_back), AMB_OK);
    // Link lengths, twists (up to the sense of x) and offsets of the joints between are intrinsic to the
    // lines; the first and last frames are free and absorbed into base and tool.
    for (int i = 1; i < 6; ++i) {
        EXPECT_NEAR(rows[i].a_m, 0.0, 1e-12) << "row " << i;
        EXPECT_NEAR(std::fabs(rows[i].alpha_rad), M_PI / 2, 1e-12) << "row " << i;
        EXPECT_NEAR(std::fabs(rows[i].d_m), d[i], 1e-12) << "row " << i;
    }
    std::mt19937 rng(3);
    for (int k = 0; k < 20; ++k) {
        const std::vector<double> q = random_readings(rng, 7);
        EXPECT_LT(translation_between(dh_forward(rows, from_row_major(base_back), from_row_major(tool_back), q),
                                      dh_forward(table, base, tool, q)), 1e-12);
    }
}

TEST(DenavitHartenberg, RefusesBadTables) {
    ChainInMemory chain({2});
    std::vector<amb_dh_row> rows = {{AMB_JOINT_REVOLUTE, 0, 0.0, 0.1, 0.2, 0.3}, {AMB_JOINT_REVOLUTE, 0, 0.0, NAN, 0.2, 0.3}};
    const std::vector<double> identity = row_major(Mat4::Identity());
    EXPECT_EQ(amb_chain_set_dh(chain.handle, rows.data(), 2, identity.data(), identity.data()), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_chain_last_error(chain.handle)).find("row 1"), std::string::npos);
    rows[1].d_m = 0.1;
    EXPECT_EQ(amb_chain_set_dh(chain.handle, rows.data(), 2, identity.data(), identity.data()), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_chain_last_error(chain.handle)).find("robot_joint 0"), std::string::npos);
    rows.push_back(rows[0]);
    EXPECT_EQ(amb_chain_set_dh(chain.handle, rows.data(), 3, identity.data(), identity.data()), AMB_E_CAPACITY);
}

}  // namespace
