// Screw transforms and decomposition (Sec. 4.2.4.1-4.2.4.2, Eq. 4.10-4.19): property tests over random
// screws and the special cases the thesis names (theta ~ 0, theta = pi, a test point on the axis).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "amb/amb.h"
#include "kinematics_support.hpp"

namespace {

using namespace amb::test;

struct ScrewCase {
    Vec3 direction, point;
    double angle, displacement;
};

amb_screw to_c(const ScrewCase &s) {
    amb_screw c{};
    for (int k = 0; k < 3; ++k) {
        c.direction[k] = s.direction[k];
        c.point[k] = s.point[k];
    }
    c.angle_rad = s.angle;
    c.displacement_m = s.displacement;
    return c;
}

// The transform of a screw built independently of libcore: rotate about the line, then slide along it.
Mat4 reference_transform(const ScrewCase &s) {
    const Mat3 r = Eigen::AngleAxisd(s.angle, s.direction).toRotationMatrix();
    return make_pose(r, s.point - r * s.point + s.displacement * s.direction);
}

Mat4 to_transform(const ScrewCase &s) {
    amb_screw c = to_c(s);
    double t[16];
    EXPECT_EQ(amb_screw_to_transform(&c, t, nullptr, 0), AMB_OK);
    return from_row_major(t);
}

amb_screw decompose(const Mat4 &t, const Vec3 &reference, double min_angle = 0.0) {
    amb_screw out{};
    char why[AMB_ERROR_TEXT_BYTES] = "";
    const std::vector<double> m = row_major(t);
    EXPECT_EQ(amb_screw_from_transform(m.data(), reference.data(), min_angle, &out, why, sizeof why), AMB_OK) << why;
    return out;
}

Vec3 vec(const double *v) { return Vec3(v[0], v[1], v[2]); }

// Expects the decomposition to describe the same screw as s (the sense folded into angle in [0, pi]).
void expect_same_screw(const amb_screw &got, const ScrewCase &s, const Vec3 &reference, double tolerance) {
    const double sense = vec(got.direction).dot(s.direction) >= 0.0 ? 1.0 : -1.0;
    EXPECT_EQ(got.kind, AMB_SCREW_ROTATION);
    EXPECT_NEAR((vec(got.direction) - sense * s.direction).norm(), 0.0, tolerance);
    EXPECT_NEAR(got.angle_rad, sense * s.angle, tolerance);
    EXPECT_NEAR(got.displacement_m, sense * s.displacement, tolerance);
    EXPECT_NEAR(distance_to_line(vec(got.point), s.point, s.direction), 0.0, tolerance);
    // The point is the one nearest the reference: reference - point is perpendicular to the axis.
    EXPECT_NEAR((reference - vec(got.point)).dot(s.direction), 0.0, tolerance);
}

TEST(ScrewTransform, MatchesRotationAboutTheLineThenSlidingAlongIt) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), length(-0.5, 0.5);
    for (int trial = 0; trial < 500; ++trial) {
        const ScrewCase s{random_unit(rng), Vec3(length(rng), length(rng), length(rng)), angle(rng), length(rng)};
        EXPECT_LT((to_transform(s) - reference_transform(s)).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(ScrewDecomposition, RecoversRandomScrews) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> angle(1e-3, M_PI - 1e-3), length(-1.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial) {
        const ScrewCase s{random_unit(rng), Vec3(length(rng), length(rng), 1.0 + length(rng)), angle(rng),
                          length(rng)};
        const Vec3 reference(length(rng), length(rng), length(rng));
        const amb_screw got = decompose(reference_transform(s), reference);
        expect_same_screw(got, s, reference, 1e-9);
        // And the screw rebuilds the transform.
        ScrewCase back{vec(got.direction), vec(got.point), got.angle_rad, got.displacement_m};
        EXPECT_LT((to_transform(back) - reference_transform(s)).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(ScrewDecomposition, IsWellConditionedForTinyRotations) {
    // Relative error of the axis position stays near machine precision down to micro-radians, because the
    // centre is computed from the chord and cot(theta/2), not from nearly parallel bisecting planes.
    std::mt19937 rng(3);
    for (double theta : {1e-3, 1e-5, 1e-7}) {
        for (int trial = 0; trial < 50; ++trial) {
            const ScrewCase s{random_unit(rng), Vec3(0.1, -0.2, 0.9), theta, 0.0};
            const amb_screw got = decompose(reference_transform(s), Vec3(0.0, 0.0, 0.8));
            EXPECT_NEAR(distance_to_line(vec(got.point), s.point, s.direction), 0.0, 1e-15 / theta);
            EXPECT_NEAR(got.angle_rad, theta, 1e-15);
        }
    }
}

TEST(ScrewDecomposition, NoRotationIsATranslationAndNoMotionIsIdentity) {
    const Vec3 reference(0.3, 0.1, 0.7);
    const amb_screw slide = decompose(make_pose(Mat3::Identity(), Vec3(0.0, 0.06, -0.08)), reference);
    EXPECT_EQ(slide.kind, AMB_SCREW_TRANSLATION);
    EXPECT_NEAR((vec(slide.direction) - Vec3(0.0, 0.6, -0.8)).norm(), 0.0, 1e-15);
    EXPECT_NEAR(slide.displacement_m, 0.1, 1e-15);
    EXPECT_EQ(slide.angle_rad, 0.0);
    EXPECT_EQ(vec(slide.point), reference);  // any tracked position is on a prismatic axis

    const amb_screw still = decompose(Mat4::Identity(), reference);
    EXPECT_EQ(still.kind, AMB_SCREW_IDENTITY);
    EXPECT_EQ(still.displacement_m, 0.0);

    // A rotation below min_angle_rad (tracking noise on a prismatic joint) is taken as none.
    const ScrewCase noisy{Vec3::UnitX(), Vec3(0.0, 0.0, 1.0), 2e-4, 0.05};
    const amb_screw prismatic = decompose(reference_transform(noisy), reference, 1e-3);
    EXPECT_EQ(prismatic.kind, AMB_SCREW_TRANSLATION);
    const amb_screw rotation = decompose(reference_transform(noisy), reference, 1e-4);
    EXPECT_EQ(rotation.kind, AMB_SCREW_ROTATION);
}

TEST(ScrewDecomposition, HalfTurnUsesTheMidpointRule) {
    std::mt19937 rng(4);
    for (int trial = 0; trial < 200; ++trial) {
        const ScrewCase s{random_unit(rng), Vec3(0.2, 0.1, 1.0), M_PI, 0.03};
        const Vec3 reference(0.0, 0.0, 0.5);
        const amb_screw got = decompose(reference_transform(s), reference);
        EXPECT_NEAR(got.angle_rad, M_PI, 1e-12);
        // At theta = pi either sense is the same rotation; the displacement's sign follows the direction.
        EXPECT_NEAR(std::fabs(vec(got.direction).dot(s.direction)), 1.0, 1e-12);
        EXPECT_NEAR(distance_to_line(vec(got.point), s.point, s.direction), 0.0, 1e-12);
        // And just short of a half turn the point is as good.
        const ScrewCase near{s.direction, s.point, M_PI - 1e-9, 0.03};
        expect_same_screw(decompose(reference_transform(near), reference), near, reference, 1e-9);
    }
}

TEST(ScrewDecomposition, ATestPointOnTheAxisIsReplacedByAnother) {
    // The reference (the first test point) lies on the axis, and so in turn does the second candidate.
    const Vec3 on_axis(0.1, 0.2, 0.8);
    for (const Vec3 &direction : {Vec3(Vec3::UnitZ()), Vec3(Vec3::UnitX()), Vec3(Vec3(1.0, 1.0, 0.0).normalized())}) {
        const ScrewCase s{direction, on_axis, 0.7, -0.02};
        expect_same_screw(decompose(reference_transform(s), on_axis), s, on_axis, 1e-12);
    }
}

TEST(ScrewDecomposition, RefusesWhatIsNotARigidTransform) {
    char why[AMB_ERROR_TEXT_BYTES];
    amb_screw out{};
    Mat4 scaled = Mat4::Identity();
    scaled(0, 0) = 1.01;
    std::vector<double> m = row_major(scaled);
    EXPECT_EQ(amb_screw_from_transform(m.data(), nullptr, 0.0, &out, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("not orthonormal"), std::string::npos) << why;

    Mat4 mirrored = Mat4::Identity();
    mirrored(2, 2) = -1.0;
    m = row_major(mirrored);
    EXPECT_EQ(amb_screw_from_transform(m.data(), nullptr, 0.0, &out, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("reflection"), std::string::npos) << why;

    Mat4 projective = Mat4::Identity();
    projective(3, 0) = 0.5;
    m = row_major(projective);
    EXPECT_EQ(amb_screw_from_transform(m.data(), nullptr, 0.0, &out, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("last row"), std::string::npos) << why;

    amb_screw long_axis{};
    long_axis.direction[0] = 2.0;
    double t[16];
    EXPECT_EQ(amb_screw_to_transform(&long_axis, t, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("length 2"), std::string::npos) << why;
}

}  // namespace
