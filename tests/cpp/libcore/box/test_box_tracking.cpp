// Tracking (Eq. 6.10-6.14) and its initialisation (Sec. 6.4.3) over drawn sequences with known motion:
// the pose and the flap angle followed frame by frame, in full and in planar mode, without allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "box_components.hpp"

namespace {

using namespace amb::test;

double rotation_error_deg(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

// A point of the box's root face at its corner, where pose errors show most.
double corner_error_m(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) {
    const Eigen::Vector3d corner(-FlapBox::kHalfWidth, FlapBox::kHalfHeight, 0.0);
    return (a * corner - b * corner).norm();
}

// The mean distance (pixels) between the edge points projected at a tracked and at the true state.
double image_error_px(Tracker &tracker, Model &model, const amb_box_frame &f, const amb_box_state &tracked,
                      const amb_box_state &truth) {
    const int32_t n = amb_box_model_edge_point_count(model);
    std::vector<amb_box_edge_match> a(static_cast<std::size_t>(n)), b(static_cast<std::size_t>(n));
    amb_box_tracker_edge_matches(tracker, model, &f, &tracked, a.data(), n);
    amb_box_tracker_edge_matches(tracker, model, &f, &truth, b.data(), n);
    double sum = 0.0;
    for (int32_t i = 0; i < n; ++i) sum += std::hypot(a[i].u - b[i].u, a[i].v - b[i].v);
    return sum / n;
}

amb_box_track_options full_options() {
    amb_box_track_options o{};
    o.mode = AMB_BOX_TRACK_FULL;
    o.planar_hinge = -1;
    o.max_translation_m = 0.006;
    o.max_rotation_rad = 0.03;
    o.max_hinge_change_rad = 0.08;
    o.max_evaluations = 700;
    return o;
}

struct Sequence {
    std::vector<Eigen::Isometry3d> poses;
    std::vector<double> angles;
    std::vector<SyntheticFrame> frames;
};

// The box drifts and turns a little each frame (planar: only in its own plane) while the flap opens by
// flap_step_rad a frame from flap_start_rad.
Sequence moving_box(int count, bool planar, double flap_start_rad, double flap_step_rad) {
    Sequence s;
    Eigen::Isometry3d pose = viewing_pose();
    for (int t = 0; t < count; ++t) {
        const double phase = 0.3 * t;
        Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
        step.translation() = Eigen::Vector3d(0.002 * std::cos(phase), 0.0015 * std::sin(phase), planar ? 0.0 : 0.001);
        step.linear() = (planar ? Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ())
                                : Eigen::AngleAxisd(0.008, Eigen::Vector3d(std::sin(phase), 1.0, 0.5).normalized()))
                            .toRotationMatrix();
        if (t > 0) pose = pose * step;
        s.poses.push_back(pose);
        s.angles.push_back(flap_start_rad + t * flap_step_rad);
        s.frames.push_back(draw_flap_box(kinect_colour_camera(), pose, s.angles.back(), 100 + t));
    }
    return s;
}

void learn_colour(Tracker &tracker, Model &model, const Sequence &s) {
    const amb_box_frame f = s.frames[0].view();
    const amb_box_state truth = state_of(s.poses[0], s.angles[0]);
    ASSERT_EQ(amb_box_tracker_learn_colour(tracker, model, &f, &truth), AMB_OK);
}

TEST(BoxTracking, OneRoundOfFullTrackingRecoversTheMotionOfAFrame) {
    // The round of tracking that ends the initial search (Sec. 6.4.3): from each true state, the next.
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(11, false, 0.1, 2.0 * M_PI / 180.0);
    learn_colour(tracker, model, s);
    const amb_box_track_options options = full_options();
    double corner = 0.0, rotation = 0.0, angle = 0.0, worst_image = 0.0;
    for (std::size_t t = 1; t < s.frames.size(); ++t) {
        amb_box_state state = state_of(s.poses[t - 1], s.angles[t - 1]);
        const amb_box_frame f = s.frames[t].view();
        amb_box_track_result result{};
        ASSERT_EQ(amb_box_tracker_track(tracker, model, &f, &state, &options, &result), AMB_OK)
            << amb_box_tracker_last_error(tracker);
        EXPECT_LE(result.evaluations, options.max_evaluations);
        EXPECT_GT(result.fitness.box, 0.9);
        corner += corner_error_m(pose_of(state), s.poses[t]);
        rotation += rotation_error_deg(pose_of(state), s.poses[t]);
        angle += std::fabs(state.hinge_angles_rad[0] - s.angles[t]) * 180.0 / M_PI;
        worst_image = std::fmax(worst_image, image_error_px(tracker, model, f, state, state_of(s.poses[t], s.angles[t])));
    }
    const double frames = static_cast<double>(s.frames.size() - 1);
    std::printf("one round of full tracking: worst image error %.2f px; mean corner error %.2f mm, rotation %.2f deg, "
                "flap %.2f deg\n", worst_image, 1e3 * corner / frames, rotation / frames, angle / frames);
    EXPECT_LT(worst_image, 1.0);
    EXPECT_LT(corner / frames, 0.0025);
    EXPECT_LT(rotation / frames, 1.0);
    EXPECT_LT(angle / frames, 1.5);
}

TEST(BoxTracking, FollowsARigidBoxInSixDimensions) {
    // A flat, rigid box: its outline pins the pose down to about a pixel in the image; the tilt of a plane
    // seen from 0.6 m is the least certain part of it.
    Model model = make_flap_model();
    ASSERT_EQ(amb_box_model_set_hinges(model, nullptr, 0), AMB_OK);
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(20, false, 0.0, 0.0);
    learn_colour(tracker, model, s);
    amb_box_state state = state_of(s.poses[0], 0.0);
    const amb_box_track_options options = full_options();
    double worst_corner = 0.0, worst_rotation = 0.0, worst_image = 0.0;
    for (std::size_t t = 1; t < s.frames.size(); ++t) {
        const amb_box_frame f = s.frames[t].view();
        amb_box_track_result result{};
        ASSERT_EQ(amb_box_tracker_track(tracker, model, &f, &state, &options, &result), AMB_OK);
        worst_corner = std::fmax(worst_corner, corner_error_m(pose_of(state), s.poses[t]));
        worst_rotation = std::fmax(worst_rotation, rotation_error_deg(pose_of(state), s.poses[t]));
        worst_image = std::fmax(worst_image, image_error_px(tracker, model, f, state, state_of(s.poses[t], 0.0)));
    }
    std::printf("rigid tracking: worst image error %.2f px, corner error %.2f mm, rotation %.2f deg\n", worst_image,
                1e3 * worst_corner, worst_rotation);
    EXPECT_LT(worst_image, 1.5);
    EXPECT_LT(worst_corner, 0.007);
    EXPECT_LT(worst_rotation, 3.0);
}

TEST(BoxTracking, ThePlanarModeFollowsMotionInTheBoxPlaneAndOneHinge) {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(20, true, 0.1, 2.0 * M_PI / 180.0);
    learn_colour(tracker, model, s);
    amb_box_state state = state_of(s.poses[0], s.angles[0]);
    amb_box_track_options options = full_options();
    options.mode = AMB_BOX_TRACK_PLANAR;
    options.planar_hinge = 0;
    options.max_evaluations = 300;
    double worst_corner = 0.0, worst_angle = 0.0;
    std::int32_t most_evaluations = 0;
    for (std::size_t t = 1; t < s.frames.size(); ++t) {
        const amb_box_frame f = s.frames[t].view();
        amb_box_track_result result{};
        ASSERT_EQ(amb_box_tracker_track(tracker, model, &f, &state, &options, &result), AMB_OK);
        most_evaluations = std::max(most_evaluations, result.evaluations);
        worst_corner = std::fmax(worst_corner, corner_error_m(pose_of(state), s.poses[t]));
        worst_angle = std::fmax(worst_angle, std::fabs(state.hinge_angles_rad[0] - s.angles[t]) * 180.0 / M_PI);
    }
    std::printf("planar tracking: worst corner error %.2f mm, flap %.2f deg\n", 1e3 * worst_corner, worst_angle);
    EXPECT_LT(worst_corner, 0.0025);
    EXPECT_LT(worst_angle, 1.5);
    // Every step ends once its best state is known to 3^-4 of the search box, before the budget is spent.
    std::printf("planar tracking: at most %d of %d evaluations a step\n", most_evaluations, options.max_evaluations);
    EXPECT_LT(most_evaluations, options.max_evaluations);
    // Without the hinge in the search the flap stays where it was, and the fit shows it.
    amb_box_state stuck = state_of(s.poses[0], s.angles[0]);
    options.planar_hinge = -1;
    amb_box_track_result last{};
    for (std::size_t t = 1; t < s.frames.size(); ++t) {
        const amb_box_frame f = s.frames[t].view();
        ASSERT_EQ(amb_box_tracker_track(tracker, model, &f, &stuck, &options, &last), AMB_OK);
    }
    EXPECT_DOUBLE_EQ(stuck.hinge_angles_rad[0], s.angles[0]);
    const amb_box_frame f = s.frames.back().view();
    amb_box_fitness tracked{};
    amb_box_tracker_fitness(tracker, model, &f, &state, &tracked);
    EXPECT_LT(last.fitness.box, tracked.box - 0.05);
}

TEST(BoxTracking, MakesNoAllocationPerFrame) {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(12, false, 0.1, 2.0 * M_PI / 180.0);
    learn_colour(tracker, model, s);
    amb_box_state state = state_of(s.poses[0], s.angles[0]);
    const amb_box_track_options options = full_options();
    std::vector<amb_box_frame> views;
    for (const SyntheticFrame &frame : s.frames) views.push_back(frame.view());
    amb_box_track_result result{};
    CountAllocations scope;
    for (int round = 0; round < 3; ++round)
        for (std::size_t t = 1; t < views.size(); ++t) amb_box_tracker_track(tracker, model, &views[t], &state, &options, &result);
    EXPECT_EQ(scope.count(), 0u);
}

TEST(BoxTracking, ThePyramidSearchFindsTheBoxFromARoughGuess) {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(1, false, 0.3, 0.0);
    learn_colour(tracker, model, s);
    // The guess: 2 cm and 1.5 cm off sideways, 2 cm in depth, turned 5 degrees about the camera axis.
    Eigen::Isometry3d guess = s.poses[0];
    guess.translation() += Eigen::Vector3d(0.02, -0.015, 0.02);
    guess.linear() = Eigen::AngleAxisd(0.087, Eigen::Vector3d::UnitZ()) * guess.linear();
    amb_box_state state = state_of(guess, s.angles[0]);
    const amb_box_search_options search{0.03, 0.03, 0.12, 0.3, 200000};
    const amb_box_track_options refine = full_options();
    const amb_box_frame f = s.frames[0].view();
    amb_box_track_result result{};
    ASSERT_EQ(amb_box_tracker_initialise(tracker, model, &f, &state, &search, &refine, &result), AMB_OK)
        << amb_box_tracker_last_error(tracker);
    std::printf("initial search: %d evaluations, corner error %.2f mm, rotation %.2f deg\n", result.evaluations,
                1e3 * corner_error_m(pose_of(state), s.poses[0]), rotation_error_deg(pose_of(state), s.poses[0]));
    EXPECT_LT(corner_error_m(pose_of(state), s.poses[0]), 0.003);
    EXPECT_LT(rotation_error_deg(pose_of(state), s.poses[0]), 0.6);
    EXPECT_GT(result.fitness.box, 0.8);
}

TEST(BoxTracking, TheSearchReportsABoxThatIsNotThere) {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(1, false, 0.3, 0.0);
    learn_colour(tracker, model, s);
    SyntheticFrame empty = s.frames[0];
    std::fill(empty.edges.begin(), empty.edges.end(), 0);
    std::fill(empty.hue_saturation.begin(), empty.hue_saturation.end(), 90);
    amb_box_state state = state_of(s.poses[0], s.angles[0]);
    const amb_box_state before = state;
    const amb_box_search_options search{0.01, 0.0, 0.0, 0.3, 100000};
    const amb_box_track_options refine = full_options();
    const amb_box_frame f = empty.view();
    amb_box_track_result result{};
    EXPECT_EQ(amb_box_tracker_initialise(tracker, model, &f, &state, &search, &refine, &result), AMB_E_LOST);
    EXPECT_EQ(0, std::memcmp(&state, &before, sizeof state));
    // A search grid too large for its budget is refused before it starts.
    const amb_box_search_options huge{0.3, 0.3, 3.0, 0.3, 1000};
    EXPECT_EQ(amb_box_tracker_initialise(tracker, model, &f, &state, &huge, &refine, &result), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_box_tracker_last_error(tracker)).find("max_evaluations 1000"), std::string::npos);
}

TEST(BoxTracking, TheStepObjectiveIsTheFitnessOfTheMovedState) {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(1, false, 0.3, 0.0);
    learn_colour(tracker, model, s);
    const amb_box_frame f = s.frames[0].view();
    amb_box_track_options o = full_options();
    o.mode = AMB_BOX_TRACK_PLANAR;
    o.planar_hinge = 0;
    // From a state 3 mm off along the box's x and 0.05 rad off on the flap, the step (3 mm, 0, 0, 0.05) lands
    // on the truth.
    Eigen::Isometry3d off = s.poses[0];
    off.translate(Eigen::Vector3d(-0.003, 0.0, 0.0));
    const amb_box_state from = state_of(off, 0.25);
    const double x[4] = {0.003, 0.0, 0.0, 0.05};
    amb_box_fitness moved{}, truth{};
    ASSERT_EQ(amb_box_tracker_motion_fitness(tracker, model, &f, &from, &o, x, 4, &moved), AMB_OK);
    const amb_box_state true_state = state_of(s.poses[0], 0.3);
    ASSERT_EQ(amb_box_tracker_fitness(tracker, model, &f, &true_state, &truth), AMB_OK);
    EXPECT_NEAR(moved.box, truth.box, 1e-9);
    EXPECT_EQ(amb_box_tracker_motion_fitness(tracker, model, &f, &from, &o, x, 7, &moved), AMB_E_INVALID_ARGUMENT);
}

TEST(BoxTracking, RefusesBadOptionsWithReasons) {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    const Sequence s = moving_box(1, false, 0.3, 0.0);
    amb_box_state state = state_of(s.poses[0], s.angles[0]);
    const amb_box_frame f = s.frames[0].view();
    amb_box_track_result result{};
    amb_box_track_options o = full_options();
    o.max_evaluations = tracker_config().max_evaluations + 1;
    EXPECT_EQ(amb_box_tracker_track(tracker, model, &f, &state, &o, &result), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_box_tracker_last_error(tracker)).find("max_evaluations"), std::string::npos);
    o = full_options();
    o.mode = AMB_BOX_TRACK_PLANAR;
    o.planar_hinge = 1;
    EXPECT_EQ(amb_box_tracker_track(tracker, model, &f, &state, &o, &result), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_box_tracker_last_error(tracker)).find("planar_hinge 1"), std::string::npos);
    o = full_options();
    o.max_rotation_rad = 0.0;
    EXPECT_EQ(amb_box_tracker_track(tracker, model, &f, &state, &o, &result), AMB_E_INVALID_ARGUMENT);
    amb_box_tracker_config bad = tracker_config();
    bad.lambda = 1.5;
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_box_tracker_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("lambda"), std::string::npos);
    bad = tracker_config();
    bad.pyramid_levels = 7;
    EXPECT_EQ(amb_box_tracker_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
}

}  // namespace
