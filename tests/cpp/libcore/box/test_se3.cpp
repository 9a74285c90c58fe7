// Eq. 6.14: the exponential map of se(3) against the matrix exponential of sum_i alpha_i G_i summed as a
// power series, and its known closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "amb/box/se3.hpp"

namespace {

// exp(A) = sum_k A^k / k! for the 4x4 matrix of Eq. 6.13's generators, summed until the terms vanish.
Eigen::Matrix4d series_exp(const amb::Vector6 &alpha) {
    Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
    a(0, 3) = alpha[0];
    a(1, 3) = alpha[1];
    a(2, 3) = alpha[2];
    a(1, 2) = -alpha[3];
    a(2, 1) = alpha[3];
    a(0, 2) = alpha[4];
    a(2, 0) = -alpha[4];
    a(0, 1) = -alpha[5];
    a(1, 0) = alpha[5];
    Eigen::Matrix4d sum = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
    for (int k = 1; k < 40; ++k) {
        term = term * a / k;
        sum += term;
    }
    return sum;
}

TEST(Se3Exp, MatchesThePowerSeriesOfTheGenerators) {
    const amb::Vector6 cases[] = {
        (amb::Vector6() << 0.01, -0.02, 0.005, 0.0, 0.0, 0.0).finished(),
        (amb::Vector6() << 0.0, 0.0, 0.0, 0.3, -0.2, 0.1).finished(),
        (amb::Vector6() << 0.1, 0.2, -0.3, 1.2, 0.4, -2.0).finished(),
        (amb::Vector6() << 0.003, 0.001, 0.002, 1e-6, -2e-6, 3e-7).finished(),  // the small-angle series
    };
    for (const amb::Vector6 &alpha : cases) {
        const Eigen::Matrix4d got = amb::se3_exp(alpha), want = series_exp(alpha);
        EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-12) << alpha.transpose();
    }
}

TEST(Se3Exp, ARotationAloneIsRodrigues) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    amb::Vector6 alpha = amb::Vector6::Zero();
    alpha.tail<3>() = 0.8 * axis;
    const Eigen::Matrix4d m = amb::se3_exp(alpha);
    EXPECT_LT(((m.topLeftCorner<3, 3>() - Eigen::AngleAxisd(0.8, axis).toRotationMatrix()).norm()), 1e-14);
    EXPECT_LT((m.topRightCorner<3, 1>().norm()), 1e-15);
}

}  // namespace
