// IdentifyKinematics (Sec. 4.2.4) on a robot whose kinematics the test knows: a camera on a 2-joint neck and
// a 7-joint arm, a tracker that sees the hand only inside the camera's field of view, with Kinect-like noise.
// The identified axes and the model's predictions are checked against that truth; a joint that does not
// turn as far as its readings say is measured again and then refused; a prismatic joint is recognised; geared
// joints with play are fitted on one side of it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "identify_kinematics.hpp"

namespace {

using namespace amb::host;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

Mat4 pose(const Mat3 &r, const Vec3 &t) {
    Mat4 m = Mat4::Identity();
    m.topLeftCorner<3, 3>() = r;
    m.topRightCorner<3, 1>() = t;
    return m;
}

struct WorldJoint {
    std::string name, group;
    bool prismatic = false;
    Vec3 direction, point;  // world frame, every true angle zero
    double gain = 1.0;      // how far the joint really moves per unit of its reading
};

// The robot's world: x forward, y left, z up. The neck carries the camera; the arm the hand.
struct World {
    std::vector<WorldJoint> joints;
    Mat4 camera_zero, hand_zero;
    std::vector<double> offsets;  // reading = true angle - offset

    World() {
        const Vec3 shoulder(0.1, 0.2, 0.0), elbow(0.1, 0.2, -0.28), wrist(0.35, 0.2, -0.28);
        joints = {{"neck_pan", "neck", false, Vec3::UnitZ(), Vec3(0, 0, 0.3)},
                  {"neck_tilt", "neck", false, Vec3::UnitY(), Vec3(0, 0, 0.35)},
                  {"shoulder_flexion", "arm", false, Vec3::UnitY(), shoulder},
                  {"shoulder_abduction", "arm", false, Vec3::UnitX(), shoulder},
                  {"shoulder_rotation", "arm", false, Vec3::UnitZ(), shoulder},
                  {"elbow_flexion", "arm", false, Vec3::UnitY(), elbow},
                  {"wrist_pronation", "arm", false, Vec3::UnitX(), elbow},
                  {"wrist_flexion", "arm", false, Vec3::UnitY(), wrist},
                  {"wrist_deviation", "arm", false, Vec3::UnitZ(), wrist}};
        Mat3 camera_axes;  // camera x right = -y, y down = -z, z forward = x; looking 40 degrees down
        camera_axes.col(0) = -Vec3::UnitY();
        camera_axes.col(1) = -Vec3::UnitZ();
        camera_axes.col(2) = Vec3::UnitX();
        camera_zero = pose(Eigen::AngleAxisd(40 * M_PI / 180, Vec3::UnitY()) * camera_axes, Vec3(0.05, 0.0, 0.4));
        hand_zero = pose(Mat3(Eigen::AngleAxisd(0.3, Vec3::UnitY())), wrist + Vec3(0.09, 0, 0));
        offsets.assign(joints.size(), 0.0);
        for (std::size_t i = 0; i < joints.size(); ++i) offsets[i] = 0.01 * (static_cast<double>(i) - 4.0);
    }

    Mat4 motion(const WorldJoint &j, double angle) const {
        const double q = j.gain * angle;
        if (j.prismatic) return pose(Mat3::Identity(), q * j.direction);
        const Mat3 r = Eigen::AngleAxisd(q, j.direction).toRotationMatrix();
        return pose(r, j.point - r * j.point);
    }

    // The hand as the camera sees it at the true angles.
    Mat4 seen(const std::vector<double> &angles) const {
        Mat4 camera = Mat4::Identity(), hand = Mat4::Identity();
        for (std::size_t i = 0; i < joints.size(); ++i)
            (joints[i].group == "neck" ? camera : hand) = (joints[i].group == "neck" ? camera : hand) * motion(joints[i], angles[i]);
        return (camera * camera_zero).inverse() * hand * hand_zero;
    }

    // Joint i's axis in the frame of the camera at the angles, as the camera sees the hand turn about it.
    std::pair<Vec3, Vec3> seen_axis(const std::vector<double> &angles, std::size_t i) const {
        Mat4 camera = Mat4::Identity(), before = Mat4::Identity();
        for (std::size_t k = 0; k < joints.size(); ++k) {
            if (joints[k].group == "neck") camera = camera * motion(joints[k], angles[k]);
            if (k < i && joints[k].group == joints[i].group) before = before * motion(joints[k], angles[k]);
        }
        const Mat4 cam_world = (camera * camera_zero).inverse();
        const Mat4 line = cam_world * before;
        const Vec3 u = line.topLeftCorner<3, 3>() * joints[i].direction;
        const Vec3 c = line.topLeftCorner<3, 3>() * joints[i].point + line.topRightCorner<3, 1>();
        return {joints[i].group == "neck" ? Vec3(-u) : u, c};
    }

    IdentifyKinematicsConfig config() const {
        IdentifyKinematicsConfig c;
        c.robot = "test_robot";
        for (const WorldJoint &w : joints) {
            JointConfig j;
            j.name = w.name;
            j.group = w.group;
            j.limits = w.prismatic ? JointRange{-0.15, 0.15} : JointRange{-1.2, 1.2};
            j.max_speed_rad_s = 0.6;
            c.joints.push_back(j);
        }
        return c;
    }
};

// Joints that move linearly at their commanded speed, 30 frames a second. With play, each link lags its
// motor: it keeps its angle while it lies within play / 2 of the motor's (the play operator).
class FakeRobot : public Robot {
public:
    FakeRobot(const World &world, std::vector<double> start) : world_(world), angles_(std::move(start)), targets_(angles_) {
        speeds_.assign(angles_.size(), 0.0);
    }
    std::size_t joint_count() const override { return angles_.size(); }
    std::string joint_name(std::size_t j) const override { return world_.joints[j].name; }
    Status command_positions(const double *targets, const double *speeds) override {
        for (std::size_t i = 0; i < angles_.size(); ++i) {
            targets_[i] = targets[i] + world_.offsets[i];
            speeds_[i] = speeds[i];
        }
        ++commands;
        return Status::ok();
    }
    Status read_positions(double *positions, double *time_s) override {
        for (std::size_t i = 0; i < angles_.size(); ++i) positions[i] = angles_[i] - world_.offsets[i];
        *time_s = time;
        return Status::ok();
    }
    Status wait_until_settled(double) override {
        for (std::size_t i = 0; i < angles_.size(); ++i)
            if (angles_[i] != targets_[i]) return Status::error(Status::Code::timeout, "moving");
        return Status::ok();
    }
    void advance(double dt) {
        time += dt;
        for (std::size_t i = 0; i < angles_.size(); ++i) {
            const double step = speeds_[i] * dt, left = targets_[i] - angles_[i];
            const double before = angles_[i];
            angles_[i] = std::fabs(left) <= step ? targets_[i] : angles_[i] + std::copysign(step, left);
            if (!lag_.empty()) lag_[i] = std::clamp(lag_[i] - (angles_[i] - before), -0.5 * play_, 0.5 * play_);
        }
    }
    // The links' true angles.
    std::vector<double> angles() const {
        std::vector<double> links = angles_;
        for (std::size_t i = 0; i < links.size() && i < lag_.size(); ++i) links[i] += lag_[i];
        return links;
    }
    // Gives every joint play of this width, each link at its lower end as if its joint had last moved up.
    void set_play(double play) {
        play_ = play;
        lag_.assign(angles_.size(), -0.5 * play);
    }
    double time = 0.0;
    int commands = 0;

private:
    const World &world_;
    std::vector<double> angles_, targets_, speeds_, lag_;
    double play_ = 0.0;
};

// The tracker: the true pose with Kinect-like noise while the hand is in the field of view.
class FakeTracker : public HandPoseSource {
public:
    FakeTracker(const World &world, FakeRobot &robot, unsigned seed) : world_(world), robot_(robot), rng_(seed) {}
    Status next(HandObservation &o) override {
        robot_.advance(1.0 / 30.0);
        const Mat4 truth = world_.seen(robot_.angles());
        const Vec3 p = truth.topRightCorner<3, 1>();
        o.time_s = robot_.time;
        o.visible = p.z() > 0.4 && std::fabs(p.x() / p.z()) < 0.55 && std::fabs(p.y() / p.z()) < 0.42;
        o.converged = o.visible;
        std::normal_distribution<double> n;
        const Vec3 w(n(rng_), n(rng_), n(rng_));
        Mat4 measured = truth;
        measured.topLeftCorner<3, 3>() =
            Eigen::AngleAxisd(0.15 * M_PI / 180 * w.norm(), w.normalized()).toRotationMatrix() * truth.topLeftCorner<3, 3>();
        measured.topRightCorner<3, 1>() += 1e-3 * Vec3(n(rng_), n(rng_), n(rng_));
        Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(o.T_cam_hand.data()) = measured;
        return Status::ok();
    }

private:
    const World &world_;
    FakeRobot &robot_;
    std::mt19937 rng_;
};

std::vector<double> start_angles() { return {0.35, 0.1, -0.3, 0.2, -0.1, -0.5, 0.2, 0.1, 0.0}; }

Vec3 vec(const double *v) { return Vec3(v[0], v[1], v[2]); }

double line_distance(const Vec3 &p, const Vec3 &c, const Vec3 &u) {
    const Vec3 d = p - c;
    return (d - d.dot(u) * u).norm();
}

TEST(IdentifyKinematics, BuildsTheCameraSpaceModelOfNeckAndArm) {
    World world;
    FakeRobot robot(world, start_angles());
    FakeTracker tracker(world, robot, 1);
    std::unique_ptr<IdentifyKinematics> ik;
    const Status s = run_identify_kinematics(robot, tracker, world.config(), 30 * 60 * 20, ik);
    ASSERT_TRUE(s) << s.message();
    EXPECT_LT(robot.time, 20 * 60.0);  // the thesis took about 20 minutes for 9 joints

    const KinematicModel &model = ik->model();
    ASSERT_EQ(model.joints.size(), 9u);
    EXPECT_EQ(model.joints[0].name, "neck_tilt");  // the camera's end of the chain first
    EXPECT_EQ(model.joints[1].name, "neck_pan");
    EXPECT_EQ(model.joints[2].name, "shoulder_flexion");
    for (const ModelJoint &j : model.joints) {
        const std::size_t r = static_cast<std::size_t>(j.joint.robot_joint);
        const auto [u, c] = world.seen_axis(start_angles(), r);
        const double direction_error = std::acos(std::min(1.0, vec(j.joint.direction).dot(u)));
        EXPECT_LT(direction_error, 0.5 * M_PI / 180) << j.name;  // signed: oriented by the readings
        EXPECT_LT(line_distance(vec(j.joint.point), c, u), 2e-3) << j.name;
        EXPECT_EQ(j.joint.type, AMB_JOINT_REVOLUTE) << j.name;
        EXPECT_NEAR(j.joint.reference_position, start_angles()[r] - world.offsets[r], 1e-12) << j.name;
    }
    // The thesis's first-to-last screw is kept beside the fit for comparison.
    for (const JointIdentification &id : ik->joints()) EXPECT_EQ(id.endpoints.kind, AMB_SCREW_ROTATION) << id.name;

    // Predictions of the hand at other poses (Sec. 4.3.4), in the robot's readings.
    std::unique_ptr<ModelChain> chain;
    ASSERT_TRUE(ModelChain::make(model, chain));
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> change(-0.3, 0.3);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> angles = start_angles(), readings(9);
        for (double &a : angles) a += change(rng);
        for (std::size_t i = 0; i < 9; ++i) readings[i] = angles[i] - world.offsets[i];
        double predicted[16];
        ASSERT_EQ(amb_chain_forward(chain->chain(), readings.data(), predicted), AMB_OK);
        const Mat4 truth = world.seen(angles);
        EXPECT_LT((Vec3(predicted[3], predicted[7], predicted[11]) - truth.topRightCorner<3, 1>()).norm(), 5e-3);
    }
}

// The worst axis position error of the model against the world's axes at the links' start angles, metres.
double worst_axis_position_error(const World &world, const KinematicModel &model, const std::vector<double> &links) {
    double worst = 0.0;
    for (const ModelJoint &j : model.joints) {
        const auto [u, c] = world.seen_axis(links, static_cast<std::size_t>(j.joint.robot_joint));
        worst = std::max(worst, line_distance(vec(j.joint.point), c, u));
    }
    return worst;
}

TEST(IdentifyKinematics, FitsGearedJointsOnOneSideOfTheirPlay) {
    // Play of 0.03 rad: the links lag their encoders one way going up and the other way going down. Fitting
    // every pose mixes both sides; fitting the upward moves past the play keeps the axes within 2 mm.
    double worst[2] = {0.0, 0.0};
    for (const int take_up : {0, 1}) {
        World world;
        FakeRobot robot(world, start_angles());
        robot.set_play(0.03);
        const std::vector<double> links = robot.angles();
        FakeTracker tracker(world, robot, 1);
        IdentifyKinematicsConfig config = world.config();
        config.take_up = take_up ? 0.04 : 0.0;
        std::unique_ptr<IdentifyKinematics> ik;
        const Status s = run_identify_kinematics(robot, tracker, config, 30 * 60 * 20, ik);
        ASSERT_TRUE(s) << s.message();
        worst[take_up] = worst_axis_position_error(world, ik->model(), links);
    }
    EXPECT_LT(worst[1], 2e-3);
    EXPECT_GT(worst[0], 2.0 * worst[1]) << "the play should be seen in a fit of every pose";
}

TEST(IdentifyKinematics, RemeasuresAJointThatDisagreesWithItsReadingsThenRefusesIt) {
    World world;
    world.joints[5].gain = 0.8;  // the elbow turns 20% less than it reads
    FakeRobot robot(world, start_angles());
    FakeTracker tracker(world, robot, 3);
    std::unique_ptr<IdentifyKinematics> ik;
    IdentifyKinematicsConfig config = world.config();
    config.max_attempts = 2;
    const Status s = run_identify_kinematics(robot, tracker, config, 30 * 60 * 20, ik);
    EXPECT_FALSE(s);
    EXPECT_NE(s.message().find("elbow_flexion: measured motion per reading 0.800, not 1"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("after 2 sweeps"), std::string::npos) << s.message();
    EXPECT_EQ(ik->joints().size(), 5u);  // the joints before it were identified
}

TEST(IdentifyKinematics, RecognisesAPrismaticJointWithItsDirection) {
    World world;
    world.joints[4] = {"forearm_slide", "arm", true, Vec3(0.0, 0.6, -0.8), Vec3::Zero()};
    std::vector<double> start = start_angles();
    start[4] = 0.0;
    FakeRobot robot(world, start);
    FakeTracker tracker(world, robot, 4);
    std::unique_ptr<IdentifyKinematics> ik;
    const Status s = run_identify_kinematics(robot, tracker, world.config(), 30 * 60 * 20, ik);
    ASSERT_TRUE(s) << s.message();
    for (const ModelJoint &j : ik->model().joints) {
        if (j.name != "forearm_slide") {
            EXPECT_EQ(j.joint.type, AMB_JOINT_REVOLUTE) << j.name;
            continue;
        }
        EXPECT_EQ(j.joint.type, AMB_JOINT_PRISMATIC);
        const auto [u, c] = world.seen_axis(start, 4);
        EXPECT_LT(std::acos(std::min(1.0, vec(j.joint.direction).dot(u))), 0.5 * M_PI / 180);
    }
}

TEST(IdentifyKinematics, FailsClearlyWhenTheHandIsNeverSeen) {
    World world;
    std::vector<double> start = start_angles();
    start[0] = 1.1;  // the neck looks away from the hand
    FakeRobot robot(world, start);
    FakeTracker tracker(world, robot, 5);
    std::unique_ptr<IdentifyKinematics> ik;
    const Status s = run_identify_kinematics(robot, tracker, world.config(), 30 * 60, ik);
    EXPECT_FALSE(s);
    EXPECT_NE(s.message().find("not tracked at the initial pose"), std::string::npos) << s.message();
}

}  // namespace
