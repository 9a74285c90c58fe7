// Least-squares joint axes from whole sweeps (Sec. 4.2.4, 5.1.5): exact on exact data, more accurate than
// the thesis's first-to-last screw under Kinect-like tracking noise, with an honest uncertainty, prismatic
// joints recognised, the sense taken from the readings, fixed capacity and no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "kinematics_support.hpp"

namespace {

using namespace amb::test;

amb_axis_fit_config fit_config(int max_poses) { return {max_poses, 2.0 * M_PI / 180.0}; }

struct Sweep {
    Vec3 direction = Vec3(0.3, -0.9, 0.2).normalized();
    Vec3 point = Vec3(0.05, 0.1, 0.9);
    Mat4 hand_start = make_pose(Mat3(Eigen::AngleAxisd(0.4, Vec3::UnitY())), Vec3(0.2, 0.25, 0.7));
    double range = 1.0;            // readings from -range/2 to +range/2 and back
    int poses = 121;           // odd: the middle pose is the far end
    double rotation_noise = 0.0;   // per axis, rad
    double position_noise = 0.0;   // per axis, m
    double sense = 1.0;            // -1: the hand turns the other way about direction as readings grow
    double pitch = 0.0;            // m per rad along direction
    bool prismatic = false;
};

double reading_at(const Sweep &s, int k) {
    const double phase = 2.0 * k / (s.poses - 1.0);  // out and back
    return s.range * (phase <= 1.0 ? phase - 0.5 : 1.5 - phase);
}

Mat4 motion(const Sweep &s, double reading) {
    const double q = s.sense * reading;
    if (s.prismatic) return make_pose(Mat3::Identity(), q * s.direction);
    const Mat3 r = Eigen::AngleAxisd(q, s.direction).toRotationMatrix();
    return make_pose(r, s.point - r * s.point + s.pitch * q * s.direction);
}

Mat4 noisy(const Mat4 &pose, const Sweep &s, std::mt19937 &rng) {
    std::normal_distribution<double> unit;
    const Vec3 w(unit(rng), unit(rng), unit(rng)), p(unit(rng), unit(rng), unit(rng));
    Mat4 out = pose;
    if (w.norm() > 0.0)
        out.topLeftCorner<3, 3>() =
            Eigen::AngleAxisd(s.rotation_noise * w.norm(), w.normalized()).toRotationMatrix() * pose.topLeftCorner<3, 3>();
    out.topRightCorner<3, 1>() += s.position_noise * p;
    return out;
}

// Feeds a sweep into the fit; returns the first and last tracked poses.
std::pair<Mat4, Mat4> feed(amb_axis_fit *fit, const Sweep &s, std::mt19937 &rng) {
    amb_axis_fit_reset(fit);
    Mat4 first, last;
    for (int k = 0; k < s.poses; ++k) {
        const Mat4 pose = noisy(motion(s, reading_at(s, k)) * s.hand_start, s, rng);
        const std::vector<double> m = row_major(pose);
        EXPECT_EQ(amb_axis_fit_add(fit, m.data(), reading_at(s, k)), AMB_OK);
        if (k == 0) first = pose;
        if (k == s.poses / 2) last = pose;  // the far end of the sweep, as the thesis would use
    }
    return {first, last};
}

Vec3 vec(const double *v) { return Vec3(v[0], v[1], v[2]); }

double angle_between_lines(const Vec3 &a, const Vec3 &b) { return std::acos(std::min(1.0, std::fabs(a.dot(b)))); }

TEST(AxisFit, IsExactOnExactSweeps) {
    AxisFitInMemory fit(fit_config(400));
    ASSERT_EQ(fit.status, AMB_OK);
    std::mt19937 rng(1);
    Sweep s;
    feed(fit.handle, s, rng);
    amb_axis_estimate e{};
    const Vec3 hand = s.hand_start.topRightCorner<3, 1>();
    ASSERT_EQ(amb_axis_fit_solve(fit.handle, hand.data(), &e), AMB_OK) << amb_axis_fit_last_error(fit.handle);
    EXPECT_EQ(e.joint.type, AMB_JOINT_REVOLUTE);
    EXPECT_EQ(e.poses, s.poses);
    EXPECT_NEAR((vec(e.joint.direction) - s.direction).norm(), 0.0, 1e-12);
    EXPECT_NEAR(distance_to_line(vec(e.joint.point), s.point, s.direction), 0.0, 1e-12);
    EXPECT_NEAR((hand - vec(e.joint.point)).dot(s.direction), 0.0, 1e-12);  // nearest the hand
    EXPECT_NEAR(e.motion_per_reading, 1.0, 1e-12);
    EXPECT_NEAR(e.motion_range, s.range, 1e-12);
    EXPECT_NEAR(e.pitch_m_per_rad, 0.0, 1e-12);
    EXPECT_LT(e.direction_sigma_rad, 1e-9);
    EXPECT_LT(e.point_sigma_m, 1e-9);
}

TEST(AxisFit, BeatsTheFirstToLastScrewUnderTrackingNoiseAndKnowsItsUncertainty) {
    // Kinect-like tracking noise (Table 4.1: about 1 mm and 0.1-0.2 degrees per pose), a 40 degree sweep.
    AxisFitInMemory fit(fit_config(400));
    ASSERT_EQ(fit.status, AMB_OK);
    std::mt19937 rng(2);
    Sweep s;
    s.range = 40.0 * M_PI / 180.0;
    s.rotation_noise = 0.15 * M_PI / 180.0;
    s.position_noise = 1e-3;
    const Vec3 hand = s.hand_start.topRightCorner<3, 1>();
    double fit_dir2 = 0, fit_pos2 = 0, screw_dir2 = 0, screw_pos2 = 0, sigma_dir2 = 0, sigma_pos2 = 0;
    const int trials = 200;
    for (int trial = 0; trial < trials; ++trial) {
        const auto [first, last] = feed(fit.handle, s, rng);
        amb_axis_estimate e{};
        ASSERT_EQ(amb_axis_fit_solve(fit.handle, hand.data(), &e), AMB_OK);
        ASSERT_EQ(e.joint.type, AMB_JOINT_REVOLUTE);
        fit_dir2 += std::pow(angle_between_lines(vec(e.joint.direction), s.direction), 2);
        fit_pos2 += std::pow(distance_to_line(vec(e.joint.point), s.point, s.direction), 2);
        sigma_dir2 += e.direction_sigma_rad * e.direction_sigma_rad;
        sigma_pos2 += e.point_sigma_m * e.point_sigma_m;

        // The thesis's way: the screw from the first tracked pose to the far end of the sweep.
        const std::vector<double> relative = row_major(last * first.inverse());
        amb_screw screw{};
        ASSERT_EQ(amb_screw_from_transform(relative.data(), hand.data(), 0.0, &screw, nullptr, 0), AMB_OK);
        screw_dir2 += std::pow(angle_between_lines(vec(screw.direction), s.direction), 2);
        // Both measured at the point nearest the hand on the estimated axis.
        screw_pos2 += std::pow(distance_to_line(vec(screw.point), s.point, s.direction), 2);
    }
    const double fit_dir = std::sqrt(fit_dir2 / trials), screw_dir = std::sqrt(screw_dir2 / trials);
    const double fit_pos = std::sqrt(fit_pos2 / trials), screw_pos = std::sqrt(screw_pos2 / trials);
    RecordProperty("fit_direction_rms_deg", std::to_string(fit_dir * 180 / M_PI));
    RecordProperty("screw_direction_rms_deg", std::to_string(screw_dir * 180 / M_PI));
    EXPECT_LT(fit_dir, 0.5 * screw_dir) << fit_dir << " vs " << screw_dir;
    EXPECT_LT(fit_pos, 0.5 * screw_pos) << fit_pos << " vs " << screw_pos;
    // The stated standard deviations match the spread actually seen within a factor of two.
    const double sigma_dir = std::sqrt(sigma_dir2 / trials), sigma_pos = std::sqrt(sigma_pos2 / trials);
    EXPECT_GT(sigma_dir, 0.5 * fit_dir) << sigma_dir << " vs " << fit_dir;
    EXPECT_LT(sigma_dir, 2.0 * fit_dir) << sigma_dir << " vs " << fit_dir;
    EXPECT_GT(sigma_pos, 0.5 * fit_pos) << sigma_pos << " vs " << fit_pos;
    EXPECT_LT(sigma_pos, 2.0 * fit_pos) << sigma_pos << " vs " << fit_pos;
}

TEST(AxisFit, OrientsTheAxisSoThatMotionFollowsTheReadings) {
    AxisFitInMemory fit(fit_config(400));
    std::mt19937 rng(3);
    Sweep s;
    s.sense = -1.0;  // Sec. 5.1.5: the measured angle is the negative of the commanded one
    feed(fit.handle, s, rng);
    amb_axis_estimate e{};
    ASSERT_EQ(amb_axis_fit_solve(fit.handle, nullptr, &e), AMB_OK);
    EXPECT_NEAR((vec(e.joint.direction) + s.direction).norm(), 0.0, 1e-12);
    EXPECT_NEAR(e.motion_per_reading, 1.0, 1e-12);
}

TEST(AxisFit, MeasuresTheGainAndThePitchOfABadJoint) {
    AxisFitInMemory fit(fit_config(400));
    std::mt19937 rng(4);
    Sweep s;
    s.sense = 0.5;    // the joint turns half as far as its readings say
    s.pitch = 0.01;   // and slides 1 cm per radian
    feed(fit.handle, s, rng);
    amb_axis_estimate e{};
    ASSERT_EQ(amb_axis_fit_solve(fit.handle, nullptr, &e), AMB_OK);
    EXPECT_NEAR(e.motion_per_reading, 0.5, 1e-12);
    EXPECT_NEAR(e.pitch_m_per_rad, 0.01, 1e-12);
    EXPECT_NEAR(distance_to_line(vec(e.joint.point), s.point, s.direction), 0.0, 1e-12);
}

TEST(AxisFit, TheReadingsAnglesKeepATrackersShortTurnsFromMovingTheAxis) {
    // A hand 0.7 m from the axis; the tracker's rotations turn 1.5% short (its positions are right), and
    // the last tenth of the sweep is tracked 3 mm off (a poorly seen end), with Kinect-like noise.
    Sweep s;
    s.point = Vec3(0.0, 0.7, 1.0);
    s.direction = Vec3(1.0, 0.0, 0.2).normalized();
    s.hand_start = make_pose(Mat3::Identity(), Vec3(0.0, 0.0, 0.9));
    s.poses = 301;
    s.rotation_noise = 0.02 * M_PI / 180.0;
    s.position_noise = 0.3e-3;
    const double short_by = 0.015;
    const Vec3 hand = s.hand_start.topRightCorner<3, 1>();
    std::mt19937 rng(8);
    std::vector<std::vector<double>> poses;
    std::vector<double> readings;
    for (int k = 0; k < s.poses; ++k) {
        const double reading = s.range * (static_cast<double>(k) / (s.poses - 1) - 0.5);
        Mat4 tracked = noisy(motion(s, reading) * s.hand_start, s, rng);
        tracked.topLeftCorner<3, 3>() = Eigen::AngleAxisd(-short_by * reading, s.direction).toRotationMatrix() *
                                        tracked.topLeftCorner<3, 3>();
        if (k > 9 * s.poses / 10) tracked.topRightCorner<3, 1>() += Vec3(0.0, 3e-3, 0.0);
        poses.push_back(row_major(tracked));
        readings.push_back(reading);
    }
    auto fitted = [&](int angles_from_readings) {
        amb_axis_fit_config config = fit_config(400);
        config.angles_from_readings = angles_from_readings;
        AxisFitInMemory fit(config);
        EXPECT_EQ(fit.status, AMB_OK);
        for (int k = 0; k < s.poses; ++k) EXPECT_EQ(amb_axis_fit_add(fit.handle, poses[k].data(), readings[k]), AMB_OK);
        amb_axis_estimate e{};
        EXPECT_EQ(amb_axis_fit_solve(fit.handle, hand.data(), &e), AMB_OK);
        return e;
    };
    const amb_axis_estimate by_rotations = fitted(0), by_readings = fitted(1);
    const double rotations_off = distance_to_line(vec(by_rotations.joint.point), s.point, s.direction);
    const double readings_off = distance_to_line(vec(by_readings.joint.point), s.point, s.direction);
    RecordProperty("point_error_by_rotations_mm", std::to_string(1e3 * rotations_off));
    RecordProperty("point_error_by_readings_mm", std::to_string(1e3 * readings_off));
    EXPECT_GT(rotations_off, 5e-3) << "the scale error times the lever";
    EXPECT_LT(readings_off, 1.5e-3) << "the run of frames 3 mm off, weighted down, moves it by a fraction of that";
    EXPECT_LT(readings_off, 0.1 * rotations_off);
    EXPECT_LT(angle_between_lines(vec(by_readings.joint.direction), s.direction), 0.05 * M_PI / 180.0);
    EXPECT_GT(vec(by_readings.joint.direction).dot(s.direction), 0.0) << "still oriented by the readings";
    EXPECT_NEAR(by_readings.motion_per_reading, 1.0 - short_by, 2e-3) << "the tracker's own gain is still reported";
    // Nearest the reference along the axis.
    EXPECT_NEAR((vec(by_readings.joint.point) - hand).dot(vec(by_readings.joint.direction)), 0.0, 1e-9);
}

TEST(AxisFit, AJointTurningLessThanItsReadingsSayIsMeasuredShortWithTheReadingsAnglesToo) {
    // A joint whose turn is 10% short of its readings (a slipping gear), on a 0.7 m lever. The fit by the
    // readings' angles can explain the hand's positions by an axis nearer the hand (the same arc on a
    // shorter lever), so only the tracked rotations tell the turn was short: the gain reported is theirs,
    // and IdentifyKinematics refuses the sweep.
    Sweep s;
    s.point = Vec3(0.0, 0.7, 1.0);
    s.direction = Vec3(1.0, 0.0, 0.2).normalized();
    s.hand_start = make_pose(Mat3::Identity(), Vec3(0.0, 0.0, 0.9));
    s.poses = 201;
    s.rotation_noise = 0.02 * M_PI / 180.0;
    s.position_noise = 0.3e-3;
    std::mt19937 rng(9);
    amb_axis_fit_config config = fit_config(400);
    config.angles_from_readings = 1;
    AxisFitInMemory fit(config);
    ASSERT_EQ(fit.status, AMB_OK);
    for (int k = 0; k < s.poses; ++k) {
        const double reading = s.range * (static_cast<double>(k) / (s.poses - 1) - 0.5);
        const Mat4 tracked = noisy(motion(s, 0.9 * reading) * s.hand_start, s, rng);
        ASSERT_EQ(amb_axis_fit_add(fit.handle, row_major(tracked).data(), reading), AMB_OK);
    }
    amb_axis_estimate e{};
    ASSERT_EQ(amb_axis_fit_solve(fit.handle, s.hand_start.topRightCorner<3, 1>().eval().data(), &e), AMB_OK);
    EXPECT_NEAR(e.motion_per_reading, 0.9, 2e-3);
}

TEST(AxisFit, RecognisesAPrismaticJointAndItsDirection) {
    AxisFitInMemory fit(fit_config(400));
    std::mt19937 rng(5);
    Sweep s;
    s.prismatic = true;
    s.range = 0.2;  // metres
    s.rotation_noise = 0.15 * M_PI / 180.0;
    s.position_noise = 1e-3;
    s.sense = -1.0;
    feed(fit.handle, s, rng);
    amb_axis_estimate e{};
    ASSERT_EQ(amb_axis_fit_solve(fit.handle, nullptr, &e), AMB_OK);
    EXPECT_EQ(e.joint.type, AMB_JOINT_PRISMATIC);
    const double error = angle_between_lines(vec(e.joint.direction), s.direction);
    EXPECT_LT(error, 0.5 * M_PI / 180.0);
    EXPECT_LT(vec(e.joint.direction).dot(s.direction), 0.0);  // oriented by the readings
    EXPECT_NEAR(e.motion_per_reading, 1.0, 0.02);
    EXPECT_LT(error, 4.0 * e.direction_sigma_rad);
    EXPECT_GT(error, 0.05 * e.direction_sigma_rad);
}

TEST(AxisFit, CapacityIsAnErrorThatKeepsThePoses) {
    AxisFitInMemory fit(fit_config(5));
    ASSERT_EQ(fit.status, AMB_OK);
    std::mt19937 rng(6);
    Sweep s;
    s.poses = 5;
    feed(fit.handle, s, rng);
    const std::vector<double> m = row_major(s.hand_start);
    EXPECT_EQ(amb_axis_fit_add(fit.handle, m.data(), 0.0), AMB_E_CAPACITY);
    EXPECT_NE(std::string(amb_axis_fit_last_error(fit.handle)).find("max_poses 5"), std::string::npos);
    EXPECT_EQ(amb_axis_fit_count(fit.handle), 5);
    amb_axis_estimate e{};
    EXPECT_EQ(amb_axis_fit_solve(fit.handle, nullptr, &e), AMB_OK);
    EXPECT_NEAR((vec(e.joint.direction) - s.direction).norm(), 0.0, 1e-9);
}

TEST(AxisFit, ExplainsWhatItCannotFit) {
    AxisFitInMemory fit(fit_config(10));
    amb_axis_estimate e{};
    const std::vector<double> still = row_major(Mat4::Identity());
    ASSERT_EQ(amb_axis_fit_add(fit.handle, still.data(), 0.3), AMB_OK);
    EXPECT_EQ(amb_axis_fit_solve(fit.handle, nullptr, &e), AMB_E_STATE);
    EXPECT_NE(std::string(amb_axis_fit_last_error(fit.handle)).find("at least 3"), std::string::npos);
    ASSERT_EQ(amb_axis_fit_add(fit.handle, still.data(), 0.3), AMB_OK);
    ASSERT_EQ(amb_axis_fit_add(fit.handle, still.data(), 0.3), AMB_OK);
    EXPECT_EQ(amb_axis_fit_solve(fit.handle, nullptr, &e), AMB_E_STATE);
    EXPECT_NE(std::string(amb_axis_fit_last_error(fit.handle)).find("did not move"), std::string::npos);

    Mat4 sheared = Mat4::Identity();
    sheared(0, 1) = 0.2;
    const std::vector<double> bad = row_major(sheared);
    EXPECT_EQ(amb_axis_fit_add(fit.handle, bad.data(), 0.0), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_axis_fit_last_error(fit.handle)).find("T_cam_hand"), std::string::npos);
    EXPECT_EQ(amb_axis_fit_count(fit.handle), 3);

    amb_axis_fit_config bad_config = fit_config(2);
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_axis_fit_check_config(&bad_config, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("max_poses"), std::string::npos);
    EXPECT_EQ(amb_axis_fit_bytes_required(&bad_config), 0u);
    bad_config = fit_config(10);
    bad_config.angles_from_readings = 2;
    EXPECT_EQ(amb_axis_fit_check_config(&bad_config, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("angles_from_readings"), std::string::npos);
}

TEST(AxisFit, MakesNoAllocationWhileFittingSweeps) {
    amb_axis_fit_config config = fit_config(400);
    config.angles_from_readings = 1;  // the rotation fit and the refinement after it
    AxisFitInMemory fit(config);
    std::mt19937 rng(7);
    Sweep s;
    s.rotation_noise = 1e-3;
    s.position_noise = 1e-3;
    std::vector<std::vector<double>> poses;
    for (int k = 0; k < s.poses; ++k) poses.push_back(row_major(noisy(motion(s, reading_at(s, k)) * s.hand_start, s, rng)));
    amb_axis_estimate e{};
    CountAllocations scope;
    for (int sweep = 0; sweep < 50; ++sweep) {
        amb_axis_fit_reset(fit.handle);
        for (int k = 0; k < s.poses; ++k) ASSERT_EQ(amb_axis_fit_add(fit.handle, poses[k].data(), reading_at(s, k)), AMB_OK);
        ASSERT_EQ(amb_axis_fit_solve(fit.handle, nullptr, &e), AMB_OK);
    }
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
