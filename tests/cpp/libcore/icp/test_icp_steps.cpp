// One ICP step for matched pairs: Eq. 5.2 (point-to-point, closed form) and Eq. 4.9 (point-to-plane,
// linearised rotation of Low 2004), against known random motions.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "amb/amb.h"
#include "synthetic_depth.hpp"

namespace {

using Row4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

Eigen::Isometry3d random_motion(std::mt19937 &random, double max_angle, double max_translation) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Eigen::Vector3d axis(unit(random), unit(random), unit(random));
    return amb::test::pose(axis, max_angle * unit(random),
                           max_translation * Eigen::Vector3d(unit(random), unit(random), unit(random)));
}

std::vector<float> moved_points(const Eigen::Isometry3d &t, const std::vector<float> &points) {
    std::vector<float> out(points.size());
    for (std::size_t i = 0; i < points.size(); i += 3) {
        const Eigen::Vector3d p = t * Eigen::Vector3d(points[i], points[i + 1], points[i + 2]);
        for (int c = 0; c < 3; ++c) out[i + c] = static_cast<float>(p[c]);
    }
    return out;
}

double rotation_error_deg(const Eigen::Matrix4d &a, const Eigen::Matrix4d &b) {
    const Eigen::Matrix3d r = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
    return Eigen::AngleAxisd(r).angle() * 180.0 / M_PI;
}

TEST(PointToPointStep, RecoversRandomMotionsExactly) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> coordinate(-0.2f, 0.2f);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<float> source(3 * 200);
        for (float &x : source) x = coordinate(random) + 0.7f;
        const Eigen::Isometry3d truth = random_motion(random, M_PI, 0.5);
        const std::vector<float> target = moved_points(truth, source);
        double T[16];
        ASSERT_EQ(amb_icp_point_to_point_step(source.data(), target.data(), 200, T), AMB_OK);
        const Eigen::Matrix4d got = Row4(Eigen::Map<const Row4>(T));
        EXPECT_LT(rotation_error_deg(got, truth.matrix()), 1e-4);
        EXPECT_LT((got.topRightCorner<3, 1>() - truth.translation()).norm(), 1e-6);
        EXPECT_NEAR((got.topLeftCorner<3, 3>().determinant()), 1.0, 1e-9);
    }
}

TEST(PointToPointStep, RefusesTooFewOrCollinearPairs) {
    const std::vector<float> line = {0, 0, 1, 0.1f, 0, 1, 0.2f, 0, 1, 0.3f, 0, 1};
    double T[16];
    EXPECT_EQ(amb_icp_point_to_point_step(line.data(), line.data(), 2, T), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_icp_point_to_point_step(line.data(), line.data(), 4, T), AMB_E_INVALID_ARGUMENT);
}

// Points on the six faces of a box: every motion is constrained by point-to-plane errors.
struct BoxSurface {
    std::vector<float> points, normals;
};

BoxSurface box_surface(std::mt19937 &random, int per_face) {
    std::uniform_real_distribution<float> along(-1.0f, 1.0f);
    const Eigen::Vector3f half(0.08f, 0.05f, 0.03f), centre(0.02f, -0.01f, 0.7f);
    BoxSurface s;
    for (int face = 0; face < 6; ++face) {
        const int axis = face / 2;
        const float sign = face % 2 ? 1.0f : -1.0f;
        for (int k = 0; k < per_face; ++k) {
            Eigen::Vector3f p(along(random), along(random), along(random));
            p[axis] = sign;
            p = centre + p.cwiseProduct(half);
            Eigen::Vector3f n = Eigen::Vector3f::Zero();
            n[axis] = sign;
            s.points.insert(s.points.end(), {p.x(), p.y(), p.z()});
            s.normals.insert(s.normals.end(), {n.x(), n.y(), n.z()});
        }
    }
    return s;
}

TEST(PointToPlaneStep, IteratedStepsConvergeToTheMotionAndOneStepIsSecondOrderClose) {
    std::mt19937 random(5);
    for (int trial = 0; trial < 10; ++trial) {
        const BoxSurface target = box_surface(random, 100);
        const Eigen::Isometry3d truth = random_motion(random, 0.1, 0.02);  // up to ~6 degrees, 2 cm
        // Sources: the target's points moved by the inverse motion, so truth maps them back onto the planes.
        std::vector<float> source = moved_points(truth.inverse(), target.points);
        const double initial_deg = Eigen::AngleAxisd(truth.linear()).angle() * 180 / M_PI;
        Eigen::Matrix4d total = Eigen::Matrix4d::Identity();
        for (int iteration = 0; iteration < 6; ++iteration) {
            double T[16];
            ASSERT_EQ(amb_icp_point_to_plane_step(source.data(), target.points.data(), target.normals.data(),
                                                  static_cast<int32_t>(source.size() / 3), T),
                      AMB_OK);
            const Eigen::Matrix4d step = Row4(Eigen::Map<const Row4>(T));
            total = step * total;
            source = moved_points(Eigen::Isometry3d(step), source);
            // A single linearised step already removes most of the motion (the error is second order).
            if (iteration == 0) {
                EXPECT_LT(rotation_error_deg(total, truth.matrix()), 0.1 * initial_deg + 0.01);
            }
        }
        // Point-to-plane only sees motion normal to the planes; on a box every motion shows on some face,
        // so the points themselves come back.
        EXPECT_LT(rotation_error_deg(total, truth.matrix()), 1e-3);
        EXPECT_LT((total.topRightCorner<3, 1>() - truth.translation()).norm(), 1e-5);
    }
}

TEST(PointToPlaneStep, RefusesPairsThatLeaveAMotionFree) {
    // All on one plane: sliding along it and turning about its normal are free.
    std::vector<float> points, normals;
    for (int i = 0; i < 50; ++i) {
        points.insert(points.end(), {0.01f * (i % 7), 0.01f * (i / 7), 1.0f});
        normals.insert(normals.end(), {0.0f, 0.0f, -1.0f});
    }
    double T[16];
    EXPECT_EQ(amb_icp_point_to_plane_step(points.data(), points.data(), normals.data(), 50, T), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_icp_point_to_plane_step(points.data(), points.data(), normals.data(), 5, T), AMB_E_INVALID_ARGUMENT);
}

}  // namespace
