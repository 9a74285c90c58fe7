// BuildHandModel and TrackHand (Sec. 4.2.3) over a Robot and a Camera that render a synthetic hand: the
// wrist turns the hand about a known axis, so the model and the tracked poses have an analytic truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "build_hand_model.hpp"
#include "synthetic_depth.hpp"

namespace {

using amb::host::Status;

// A wrist joint and a flexion joint after it (and a neck joint that never moves) with trapezoid-free,
// constant-speed motions.
struct FakeWorld {
    double time = 0, wrist = 0, target = 0, speed = 0;
    double flexion = 0, flexion_target = 0, flexion_speed = 0;
    double limit = 1.75, flexion_limit = 1.0;
    double widest = 0;  // the largest |wrist| ever reached
    bool hand_gone = false;
    bool housing = false;  // a part beside the palm that the wrist does not turn
    bool forearm = false;  // a round cover about the wrist's axis: what the wrist turns, the flexion does not
    static double step_towards(double at, double target, double step) {
        return std::abs(target - at) <= step ? target : at + std::copysign(step, target - at);
    }
    void advance(double dt) {
        time += dt;
        wrist = step_towards(wrist, target, speed * dt);
        flexion = step_towards(flexion, flexion_target, flexion_speed * dt);
        widest = std::max(widest, std::abs(wrist));
    }
};

class FakeRobot : public amb::host::Robot {
public:
    explicit FakeRobot(FakeWorld &world) : world_(world) {}
    std::size_t joint_count() const override { return 3; }
    std::string joint_name(std::size_t j) const override {
        return j == 0 ? "neck_pan" : j == 1 ? "wrist_pronation" : "wrist_flexion";
    }
    Status command_positions(const double *targets, const double *speeds) override {
        if (std::abs(targets[1]) > world_.limit || std::abs(targets[2]) > world_.flexion_limit || targets[0] != 0.0)
            return Status::error(Status::Code::out_of_limits, "wrist_pronation: target beyond the limits");
        world_.target = targets[1], world_.speed = speeds[1];
        world_.flexion_target = targets[2], world_.flexion_speed = speeds[2];
        return Status::ok();
    }
    Status read_positions(double *positions, double *time_s) override {
        positions[0] = 0.0, positions[1] = world_.wrist, positions[2] = world_.flexion, *time_s = world_.time;
        return Status::ok();
    }
    Status wait_until_settled(double) override { return Status::ok(); }

private:
    FakeWorld &world_;
};

// The wrist's axis, in the hand's frame at the start: through a point 8 cm behind the palm's centre.
const Eigen::Vector3d kWristAxisPoint(0, 0.08, 0);
Eigen::Vector3d wrist_axis() { return Eigen::Vector3d(0, 1, 0.1).normalized(); }

// The hand seen at 0.7 m, turned by the wrist about its axis, and flexed after it about an axis across the
// palm's wrist end.
Eigen::Isometry3d T_cam_hand(double wrist, double flexion = 0) {
    return amb::test::pose({1, 0, 0}, 0.35, {0.0, 0.02, 0.7}) * Eigen::Translation3d(kWristAxisPoint) *
           Eigen::AngleAxisd(wrist, wrist_axis()) * Eigen::Translation3d(-kWristAxisPoint) *
           Eigen::Translation3d(0, 0.055, 0) * Eigen::AngleAxisd(flexion, Eigen::Vector3d::UnitX()) *
           Eigen::Translation3d(0, -0.055, 0);
}

// The forearm's end: a capsule about the wrist's axis, from 1.5 to 10 cm along it from the axis point.
amb::test::Scene forearm_scene() {
    amb::test::Scene forearm;
    forearm.add(amb::test::Capsule{kWristAxisPoint + 0.015 * wrist_axis(), kWristAxisPoint + 0.10 * wrist_axis(), 0.022});
    return forearm;
}

// The housing: a ball beside the palm's wrist end, off the wrist's axis, in the hand's frame at the start,
// where it stays.
amb::test::Scene housing_scene() {
    amb::test::Scene housing;
    housing.add(amb::test::Sphere{{0.035, 0.06, 0.0}, 0.018});
    return housing;
}

// How many of the model's surfels, in the hand's frame at the start (the model's frame is the first
// frame's camera frame), satisfy counted(p).
template <class Counted>
int count_surfels_in_hand_frame(amb::host::HandTracker &tracker, Counted counted) {
    const Eigen::Isometry3d T_hand_model = T_cam_hand(0).inverse();
    int n = 0;
    for (int32_t i = 0; i < amb_surfel_model_count(tracker.model()); ++i)
        n += counted(T_hand_model *
                     Eigen::Map<const Eigen::Vector3f>(amb_surfel_model_positions(tracker.model()) + 3 * i).cast<double>());
    return n;
}

class FakeCamera : public amb::host::Camera {
public:
    explicit FakeCamera(FakeWorld &world) : world_(world) {}
    amb_intrinsics intrinsics() const override { return amb::test::kinect_camera(); }
    Status grab(amb::host::Frame &frame, double) override {
        world_.advance(1.0 / 30.0);
        amb::test::Scene scene = world_.hand_gone ? amb::test::Scene() : amb::test::hand_like_object();
        scene.add(amb::test::Plane{{0, 0, 1}, 1.2});  // a wall behind
        rendering_ = scene.render(intrinsics(), T_cam_hand(world_.wrist, world_.flexion), 0.00137, ++frames_);
        // Neither moves with the hand; the forearm, round about the wrist's axis, looks the same at every
        // wrist angle.
        if (world_.housing) overlay(housing_scene().render(intrinsics(), T_cam_hand(0), 0.00137, frames_));
        if (world_.forearm) overlay(forearm_scene().render(intrinsics(), T_cam_hand(0), 0.00137, frames_));
        frame.depth_mm = rendering_.depth_mm.data();
        frame.rgb = rendering_.rgb.data();
        frame.width = 640, frame.height = 480, frame.time_s = world_.time, frame.index = frames_;
        return Status::ok();
    }
    std::uint64_t dropped_frames() const override { return 0; }
    const amb::test::Rendering &last() const { return rendering_; }

private:
    // still's nearer pixels over the rendering.
    void overlay(const amb::test::Rendering &still) {
        for (std::size_t i = 0; i < still.depth_mm.size(); ++i)
            if (still.depth_mm[i] > 0 && (rendering_.depth_mm[i] == 0 || still.depth_mm[i] < rendering_.depth_mm[i])) {
                rendering_.depth_mm[i] = still.depth_mm[i];
                for (int c = 0; c < 3; ++c) rendering_.rgb[3 * i + c] = still.rgb[3 * i + c];
            }
    }

    FakeWorld &world_;
    amb::test::Rendering rendering_;
    unsigned frames_ = 0;
};

amb_pixel_rect hand_rect() {
    const amb::test::Rendering r = amb::test::hand_like_object().render(amb::test::kinect_camera(), T_cam_hand(0));
    amb_pixel_rect rect{640, 480, -1, -1};
    for (int v = 0; v < 480; ++v)
        for (int u = 0; u < 640; ++u)
            if (r.primitive[v * 640 + u] >= 0)
                rect = {std::min(rect.u_min, u), std::min(rect.v_min, v), std::max(rect.u_max, u), std::max(rect.v_max, v)};
    return rect;
}

std::unique_ptr<amb::host::HandTracker> tracker() {
    std::unique_ptr<amb::host::HandTracker> t;
    EXPECT_TRUE(amb::host::HandTracker::make(amb::host::hand_tracker_defaults(amb::test::kinect_camera(), 0.4, 4.0), t));
    return t;
}

amb::host::BuildHandModelConfig turn_config() {
    amb::host::BuildHandModelConfig c;
    c.wrist_joint = 1;
    c.turn_rad = 45 * M_PI / 180;
    c.speed_rad_s = 90 * M_PI / 180;  // 3 degrees a frame, to keep the test short
    return c;
}

Eigen::Matrix4d pose_of(const std::array<double, 16> &m) {
    return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m.data());
}

TEST(BuildHandModel, TurnsTheWristBothWaysAndBuildsAnAccurateModel) {
    FakeWorld world;
    FakeRobot robot(world);
    FakeCamera camera(world);
    auto t = tracker();
    amb::host::BuildHandModelReport report;
    ASSERT_TRUE(amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, turn_config(), report));
    EXPECT_EQ(report.lost_frames, 0);
    EXPECT_GE(report.frames, 60);
    // 180 degrees turned; frames 3 degrees apart put a merge at the first frame past each 5: every 6.
    EXPECT_GE(report.merges, 25);
    EXPECT_LE(report.merges, 31);
    EXPECT_NEAR(world.widest, 45 * M_PI / 180, 1e-9) << "the wrist went no farther than asked";
    EXPECT_NEAR(world.wrist, 0.0, 1e-9) << "and came back";
    EXPECT_NEAR(report.seconds, world.time - 1.0 / 30.0, 1e-9);
    // The model (its frame is the first frame's camera frame) against the hand's true surface.
    const amb::test::Scene hand = amb::test::hand_like_object();
    const Eigen::Isometry3d T_hand_model = T_cam_hand(0).inverse();
    const int32_t n = amb_surfel_model_count(t->model());
    double sum = 0;
    int near = 0;
    for (int32_t i = 0; i < n; ++i) {
        const double d = hand.distance_to_surface(
            T_hand_model * Eigen::Map<const Eigen::Vector3f>(amb_surfel_model_positions(t->model()) + 3 * i).cast<double>());
        sum += d * d, near += d < 0.005;
    }
    EXPECT_GT(n, 8000);
    EXPECT_GT(near, 0.98 * n) << "surfels off the hand";
    EXPECT_LT(1000 * std::sqrt(sum / n), 1.5);
    // Back at the start, the tracked pose is the identity again.
    const Eigen::Isometry3d final_pose(t->T_cam_model());
    const Eigen::Isometry3d truth = T_cam_hand(world.wrist) * T_cam_hand(0).inverse();
    EXPECT_LT(1000 * (final_pose.translation() - truth.translation()).norm(), 2.0);
    EXPECT_LT(Eigen::AngleAxisd(final_pose.linear().transpose() * truth.linear()).angle() * 180 / M_PI, 0.5);
}

TEST(BuildHandModel, RemovesWhatTheWristDoesNotTurn) {
    // Surfels off the hand (farther than 5 mm from it: the housing, seen at every angle of the turn), the
    // model's frame being the first frame's camera frame; with the votes off (the thesis) and on.
    auto off_hand_surfels = [](double tolerance_m, int &removed) {
        FakeWorld world;
        world.housing = true;
        FakeRobot robot(world);
        FakeCamera camera(world);
        auto t = tracker();
        amb::host::BuildHandModelConfig config = turn_config();
        config.left_behind_tolerance_m = tolerance_m;
        amb::host::BuildHandModelReport report;
        EXPECT_TRUE(amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, config, report));
        EXPECT_EQ(report.lost_frames, 0);
        removed = report.left_behind;
        const amb::test::Scene hand = amb::test::hand_like_object();
        return count_surfels_in_hand_frame(*t, [&](const Eigen::Vector3d &p) { return hand.distance_to_surface(p) > 0.005; });
    };
    int removed_off = -1, removed_on = -1;
    const int kept_by_thesis = off_hand_surfels(0.0, removed_off), kept = off_hand_surfels(0.003, removed_on);
    EXPECT_EQ(removed_off, 0);
    EXPECT_GT(kept_by_thesis, 1000) << "the housing is in the hand's box";
    EXPECT_GT(removed_on, 0);
    RecordProperty("off_hand_surfels_thesis", std::to_string(kept_by_thesis));
    RecordProperty("off_hand_surfels_with_votes", std::to_string(kept));
    // What is made in the last degrees of the turn back has moved too little since to show it stayed.
    EXPECT_LT(kept, kept_by_thesis / 5) << kept << " of " << kept_by_thesis << " surfels off the hand left";
    FakeWorld world;
    FakeRobot robot(world);
    FakeCamera camera(world);
    auto t = tracker();
    amb::host::BuildHandModelConfig config = turn_config();
    config.left_behind_tolerance_m = -1.0;
    amb::host::BuildHandModelReport report;
    const Status s = amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, config, report);
    EXPECT_EQ(s.code(), Status::Code::invalid_argument);
    EXPECT_NE(s.message().find("left_behind_tolerance_m"), std::string::npos);
}

// The blocks (8 x 8 pixels) that hold some of the hand at the start and none of the housing: what a wave
// of the hand marks.
std::vector<std::uint8_t> hand_blocks() {
    const amb::test::Rendering hand = amb::test::hand_like_object().render(amb::test::kinect_camera(), T_cam_hand(0));
    const amb::test::Rendering still = housing_scene().render(amb::test::kinect_camera(), T_cam_hand(0));
    std::vector<std::uint8_t> blocks(80 * 60, 0), housing(80 * 60, 0);
    for (int i = 0; i < 640 * 480; ++i) {
        const int block = (i / 640 / 8) * 80 + (i % 640) / 8;
        blocks[block] |= hand.primitive[i] >= 0;
        housing[block] |= still.primitive[i] >= 0;
    }
    for (int b = 0; b < 80 * 60; ++b) blocks[b] &= !housing[b];
    return blocks;
}

TEST(BuildHandModel, StartsFromTheWavesBlocksAndMergesNothingTheReferenceViewsShowStill) {
    // Surfels off the hand with the votes' removal off, so that only the start and the merges decide.
    auto off_hand_surfels = [](bool blocks_and_static_test, amb::host::BuildHandModelReport &report) {
        FakeWorld world;
        world.housing = true;
        FakeRobot robot(world);
        FakeCamera camera(world);
        amb::host::HandTrackerConfig options = amb::host::hand_tracker_defaults(amb::test::kinect_camera(), 0.4, 4.0);
        options.static_tolerance_m = blocks_and_static_test ? 0.003 : 0.0;
        std::unique_ptr<amb::host::HandTracker> t;
        EXPECT_TRUE(amb::host::HandTracker::make(options, t));
        const std::vector<std::uint8_t> mask = hand_blocks();
        const amb::host::HandBlocks blocks{mask.data(), 80, 60};
        amb::host::BuildHandModelConfig config = turn_config();
        config.left_behind_tolerance_m = 0.0;
        EXPECT_TRUE(amb::host::build_hand_model(robot, camera, *t, hand_rect(), blocks_and_static_test ? &blocks : nullptr,
                                                config, report));
        EXPECT_EQ(report.lost_frames, 0);
        const amb::test::Scene hand = amb::test::hand_like_object();
        return count_surfels_in_hand_frame(*t, [&](const Eigen::Vector3d &p) { return hand.distance_to_surface(p) > 0.005; });
    };
    amb::host::BuildHandModelReport whole_box, selected;
    const int thesis = off_hand_surfels(false, whole_box), kept = off_hand_surfels(true, selected);
    RecordProperty("off_hand_surfels_whole_box", std::to_string(thesis));
    RecordProperty("off_hand_surfels_selected", std::to_string(kept));
    EXPECT_GT(thesis, 1000) << "the housing is in the hand's box";
    // What stays is what the camera's noise (1.4 mm here) hides from a 3 mm test, and what lies too near the
    // axis for the turn since a reference view to move it: measured 0.46 of the whole box's.
    EXPECT_LT(kept, 0.6 * thesis) << kept << " of " << thesis << " surfels off the hand left";
    // The merges wait for 15 degrees of turn from a reference view, and the model still grows as the turn
    // shows more of the hand.
    EXPECT_LE(selected.merges, whole_box.merges);
    EXPECT_GE(selected.merges, whole_box.merges / 2);
}

TEST(HandTracker, KeepsAFixedNumberOfReferenceViews) {
    FakeWorld world;
    FakeCamera camera(world);
    amb::host::HandTrackerConfig options = amb::host::hand_tracker_defaults(amb::test::kinect_camera(), 0.4, 4.0);
    options.static_tolerance_m = 0.003;
    options.static_references = 2;
    std::unique_ptr<amb::host::HandTracker> t;
    ASSERT_TRUE(amb::host::HandTracker::make(options, t));
    amb::host::Frame frame;
    ASSERT_TRUE(camera.grab(frame, 1.0));
    EXPECT_EQ(t->add_static_reference(frame).code(), Status::Code::invalid_argument) << "before start";
    ASSERT_TRUE(t->start(frame, hand_rect()));
    EXPECT_TRUE(t->add_static_reference(frame));
    EXPECT_TRUE(t->add_static_reference(frame));
    const Status full = t->add_static_reference(frame);
    EXPECT_EQ(full.code(), Status::Code::fault);
    EXPECT_NE(full.message().find("2 reference views"), std::string::npos);
    std::vector<std::uint8_t> none(80 * 60, 0);
    const amb::host::HandBlocks empty{none.data(), 80, 60};
    EXPECT_EQ(t->start(frame, hand_rect(), &empty).code(), Status::Code::not_found);
}

TEST(RemoveWhatStaysBehind, TurnsTheDistalJointWithinItsLimitsAndRemovesThePartThatStays) {
    // The model built with the votes off keeps the housing; the wrist joint then stands in for a joint
    // between it and the hand (the housing stays while it turns).
    FakeWorld world;
    world.housing = true;
    FakeRobot robot(world);
    FakeCamera camera(world);
    auto t = tracker();
    amb::host::BuildHandModelConfig build = turn_config();
    build.left_behind_tolerance_m = 0.0;
    amb::host::BuildHandModelReport built;
    ASSERT_TRUE(amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, build, built));
    const amb::test::Scene housing = housing_scene(), hand = amb::test::hand_like_object();
    auto on_housing = [&] {
        return count_surfels_in_hand_frame(*t, [&](const Eigen::Vector3d &p) {
            return housing.distance_to_surface(p) < 0.002 && hand.distance_to_surface(p) > 0.005;
        });
    };
    // (The copies of the housing made at other angles of the wrist turn lie off it in the model: they are
    // not where it stays, and these turns cannot show them staying there.)
    const int before = on_housing();
    ASSERT_GT(before, 200) << "the housing is in the model";
    world.widest = 0;
    amb::host::DistalTurnsConfig config;
    config.joints = {{1, -1.0, 0.3}};  // the limits stop the turn up at 0.25 rad
    config.turn_rad = 0.6;              // the housing is a small ball 3.5 cm from the axis: turned far enough
                                        // to leave where it was
    amb::host::DistalTurnsReport report;
    ASSERT_TRUE(amb::host::remove_what_stays_behind(robot, camera, *t, config, report));
    EXPECT_EQ(report.lost_frames, 0);
    EXPECT_GT(report.removed, 0);
    EXPECT_NEAR(world.widest, 0.6, config.arrived_rad) << "0.6 down; up only to 0.25, the limit less the margin";
    EXPECT_NEAR(world.wrist, 0.0, 1e-9) << "and back";
    const int after = on_housing();
    RecordProperty("housing_surfels_before", std::to_string(before));
    RecordProperty("housing_surfels_after", std::to_string(after));
    EXPECT_LT(after, before / 2) << after << " of " << before << " housing surfels left";

    config.joints = {{1, 0.3, -0.5}};
    const Status s = amb::host::remove_what_stays_behind(robot, camera, *t, config, report);
    EXPECT_EQ(s.code(), Status::Code::invalid_argument);
    EXPECT_NE(s.message().find("distal joint 1"), std::string::npos);
    config.joints = {{1, -1.0, 0.3}};
    config.wrist_turn_rad = 0.5;
    config.wrist_joint = 7;
    const Status no_wrist = amb::host::remove_what_stays_behind(robot, camera, *t, config, report);
    EXPECT_EQ(no_wrist.code(), Status::Code::invalid_argument);
    EXPECT_NE(no_wrist.message().find("wrist_turn_rad"), std::string::npos);
}

TEST(RemoveWhatStaysBehind, TurnsTheWristToShowAllRoundWhatTheWristTurnsAboutItsAxis) {
    // The forearm, round about the wrist's axis, looks to the wrist turn as if it followed the hand: the
    // model holds it all round. From the start's wrist angle the flexion's turns see only its front half; with
    // the wrist turned each way they see the rest.
    auto surfels_left_on_forearm = [](double wrist_turn_rad, int &built_on_forearm) {
        FakeWorld world;
        world.forearm = true;
        FakeRobot robot(world);
        FakeCamera camera(world);
        auto t = tracker();
        amb::host::BuildHandModelReport built;
        EXPECT_TRUE(amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, turn_config(), built));
        const amb::test::Scene forearm = forearm_scene(), hand = amb::test::hand_like_object();
        auto on_forearm = [&] {
            return count_surfels_in_hand_frame(*t, [&](const Eigen::Vector3d &p) {
                return forearm.distance_to_surface(p) < 0.003 && hand.distance_to_surface(p) > 0.005;
            });
        };
        built_on_forearm = on_forearm();
        amb::host::DistalTurnsConfig config;
        config.joints = {{2, -1.0, 1.0}};
        config.turn_rad = 0.35;
        config.speed_rad_s = turn_config().speed_rad_s;
        config.rounds = 1;
        config.wrist_joint = 1;
        config.wrist_limits = {-1.75, 1.75};
        config.wrist_turn_rad = wrist_turn_rad;
        amb::host::DistalTurnsReport report;
        EXPECT_TRUE(amb::host::remove_what_stays_behind(robot, camera, *t, config, report));
        EXPECT_EQ(report.lost_frames, 0);
        EXPECT_NEAR(world.wrist, 0.0, 1e-9) << "the wrist is back";
        EXPECT_NEAR(world.flexion, 0.0, 1e-9) << "and the flexion";
        EXPECT_LE(world.widest, std::max(wrist_turn_rad, turn_config().turn_rad) + 1e-9);
        return on_forearm();
    };
    int built_still = 0, built_turned = 0;
    const int still = surfels_left_on_forearm(0.0, built_still);
    const int turned = surfels_left_on_forearm(M_PI / 4, built_turned);
    ASSERT_GT(built_still, 300) << "the forearm is in the model";
    RecordProperty("forearm_surfels_built", std::to_string(built_still));
    RecordProperty("forearm_surfels_left_wrist_still", std::to_string(still));
    RecordProperty("forearm_surfels_left_wrist_turned", std::to_string(turned));
    // Measured: 102 of 940 left with the wrist still, 20 of 941 with it turned.
    EXPECT_GT(still, built_still / 20) << "the far side stays, unseen where it is";
    EXPECT_LT(turned, still / 3) << turned << " of " << built_turned << " forearm surfels left, " << still
                                 << " of " << built_still << " with the wrist still";
}

TEST(TrackHand, ReportsThePoseFrameByFrameAndLostWhenTheHandLeaves) {
    FakeWorld world;
    FakeRobot robot(world);
    FakeCamera camera(world);
    auto t = tracker();
    amb::host::BuildHandModelReport report;
    ASSERT_TRUE(amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, turn_config(), report));
    const double targets[3] = {0.0, 20 * M_PI / 180, 0.0}, speeds[3] = {0.5, 0.5, 0.5};
    ASSERT_TRUE(robot.command_positions(targets, speeds));
    // The hand frame the behaviours see: on the hand (the first view's centroid), the first camera's axes.
    const Eigen::Isometry3d T_model_hand(t->T_model_hand());
    EXPECT_TRUE(T_model_hand.linear().isIdentity(0));
    EXPECT_LT(amb::test::hand_like_object().distance_to_surface(T_cam_hand(0).inverse() * T_model_hand.translation()), 0.03);
    amb::host::TrackHand track(camera, *t);
    amb::host::HandObservation seen;
    int largest = t->largest_cloud();
    EXPECT_GT(largest, 1000) << "the build's frames count";
    for (int frame = 0; frame < 30; ++frame) {
        ASSERT_TRUE(track.next(seen));
        ASSERT_TRUE(seen.visible) << "frame " << frame;
        largest = std::max(largest, static_cast<int>(amb_cloud_size(t->cloud())));
        EXPECT_EQ(t->largest_cloud(), largest) << "frame " << frame;
        const Eigen::Isometry3d got(pose_of(seen.T_cam_hand));
        const Eigen::Isometry3d truth = T_cam_hand(world.wrist) * T_cam_hand(0).inverse() * T_model_hand;
        EXPECT_LT(1000 * (got.translation() - truth.translation()).norm(), 2.0) << "frame " << frame;
        EXPECT_DOUBLE_EQ(seen.time_s, world.time);
    }
    world.hand_gone = true;
    ASSERT_TRUE(track.next(seen));
    EXPECT_FALSE(seen.visible);
}

TEST(BuildHandModel, RefusesABadConfigurationAndStopsWhenTheRobotRefuses) {
    FakeWorld world;
    FakeRobot robot(world);
    FakeCamera camera(world);
    auto t = tracker();
    amb::host::BuildHandModelReport report;
    amb::host::BuildHandModelConfig config = turn_config();
    config.wrist_joint = 5;
    Status s = amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, config, report);
    EXPECT_EQ(s.code(), Status::Code::invalid_argument);
    EXPECT_NE(s.message().find("wrist_joint 5"), std::string::npos);
    config = turn_config();
    config.turn_rad = 2.0;  // beyond the fake robot's 1.75 rad
    s = amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, config, report);
    EXPECT_EQ(s.code(), Status::Code::out_of_limits);
    EXPECT_EQ(world.widest, 0.0) << "nothing moved";
}

TEST(BuildHandModel, AHandCloudBeyondTheTrackersPointsIsACapacityError) {
    FakeWorld world;
    FakeRobot robot(world);
    FakeCamera camera(world);
    amb::host::HandTrackerConfig options = amb::host::hand_tracker_defaults(amb::test::kinect_camera(), 0.4, 4.0);
    options.cloud.max_points = options.icp.max_points = options.surfels.max_points = 500;
    std::unique_ptr<amb::host::HandTracker> t;
    ASSERT_TRUE(amb::host::HandTracker::make(options, t));
    amb::host::BuildHandModelReport report;
    const Status s = amb::host::build_hand_model(robot, camera, *t, hand_rect(), nullptr, turn_config(), report);
    EXPECT_FALSE(s);
    EXPECT_NE(s.message().find("exceed max_points 500"), std::string::npos) << s.message();
    EXPECT_EQ(world.widest, 0.0) << "nothing moved";
}

}  // namespace
