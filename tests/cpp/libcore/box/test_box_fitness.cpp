// The fitness of Sec. 6.4.2.2 against drawn frames: Eq. 6.6's matches at the true state, Eq. 6.7-6.9's
// histograms, and boxfit (Eq. 6.5) falling away from the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "amb/box/colour_histogram.hpp"
#include "amb/core/memory_layout.hpp"
#include "box_components.hpp"

namespace {

using namespace amb::test;

struct Scene {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    Eigen::Isometry3d pose = viewing_pose();
    double angle = 0.4;
    SyntheticFrame frame = draw_flap_box(kinect_colour_camera(), pose, angle, 1);
    amb_box_state truth = state_of(pose, angle);
    Scene() {
        const amb_box_frame f = frame.view();
        amb_box_tracker_learn_colour(tracker, model, &f, &truth);
    }
    amb_box_fitness fitness(const amb_box_state &s) {
        const amb_box_frame f = frame.view();
        amb_box_fitness out{};
        EXPECT_EQ(amb_box_tracker_fitness(tracker, model, &f, &s, &out), AMB_OK) << amb_box_tracker_last_error(tracker);
        return out;
    }
};

TEST(BoxFitness, TheTrueStateFitsItsFrameAlmostPerfectly) {
    Scene scene;
    const amb_box_fitness f = scene.fitness(scene.truth);
    EXPECT_EQ(f.edge_points_seen, amb_box_model_edge_point_count(scene.model));
    EXPECT_GT(f.edge, 0.9);
    EXPECT_GT(f.colour, 0.9);
    EXPECT_NEAR(f.box, 0.7 * f.edge + 0.3 * f.colour, 1e-12);  // Eq. 6.5 with lambda = 0.3
}

TEST(BoxFitness, FallsAsTheStateMovesAwayFromTheTruth) {
    Scene scene;
    double previous = scene.fitness(scene.truth).box;
    for (double shift : {0.003, 0.008, 0.015}) {
        Eigen::Isometry3d moved = scene.pose;
        moved.translate(Eigen::Vector3d(shift, 0.0, 0.0));
        const double here = scene.fitness(state_of(moved, scene.angle)).box;
        EXPECT_LT(here, previous) << shift;
        previous = here;
    }
    // A wrong flap angle fits worse as well.
    EXPECT_LT(scene.fitness(state_of(scene.pose, scene.angle + 0.2)).edge, scene.fitness(scene.truth).edge - 0.05);
}

TEST(BoxFitness, EdgeMatchesLieOnTheDrawnOutlineWithinAPixel) {
    Scene scene;
    const int32_t n = amb_box_model_edge_point_count(scene.model);
    std::vector<amb_box_edge_match> matches(static_cast<std::size_t>(n));
    const amb_box_frame f = scene.frame.view();
    ASSERT_EQ(amb_box_tracker_edge_matches(scene.tracker, scene.model, &f, &scene.truth, matches.data(), n), AMB_OK);
    int found = 0;
    for (const amb_box_edge_match &m : matches) {
        ASSERT_TRUE(m.visible);
        // D_i: 2.5 cm at about 0.6 m is about 525 * 0.025 / 0.6 = 22 pixels, foreshortened by the tilt.
        EXPECT_GT(m.search_px, 8.0);
        EXPECT_LT(m.search_px, 30.0);
        EXPECT_NEAR(std::hypot(m.normal_u, m.normal_v), 1.0, 1e-9);
        if (!m.found) continue;
        ++found;
        EXPECT_LE(std::fabs(m.distance_px), 1.0);
        EXPECT_NEAR(m.edgel_u, m.u + m.distance_px * m.normal_u, 1.0);  // the pixel the ray crossed
    }
    EXPECT_EQ(found, n);
    // Too little room is a capacity error.
    EXPECT_EQ(amb_box_tracker_edge_matches(scene.tracker, scene.model, &f, &scene.truth, matches.data(), n - 1), AMB_E_CAPACITY);
}

TEST(BoxFitness, ColourSamplesFallInsideAndOutsideTheDrawnBox) {
    Scene scene;
    std::vector<double> inside(2 * 300), outside(2 * 512);
    int32_t n_in = 0, n_out = 0;
    ASSERT_EQ(amb_box_tracker_colour_samples(scene.tracker, scene.model, &scene.truth, inside.data(), 300, &n_in,
                                             outside.data(), 512, &n_out),
              AMB_OK);
    EXPECT_EQ(n_in, amb_box_model_interior_sample_count(scene.model));
    EXPECT_EQ(n_out, amb_box_model_edge_point_count(scene.model));
    auto hue_at = [&](double u, double v) {
        const int i = static_cast<int>(std::lround(v)) * scene.frame.width + static_cast<int>(std::lround(u));
        return scene.frame.hue_saturation[2 * static_cast<std::size_t>(i)];
    };
    for (int s = 0; s < n_in; ++s) EXPECT_LT(hue_at(inside[2 * s], inside[2 * s + 1]), 40) << s;   // box: hue 15
    for (int s = 0; s < n_out; ++s) EXPECT_GT(hue_at(outside[2 * s], outside[2 * s + 1]), 60) << s;  // around: 100
}

TEST(BoxFitness, NothingToSeeFitsNothing) {
    Scene scene;
    SyntheticFrame blank = scene.frame;
    std::fill(blank.edges.begin(), blank.edges.end(), 0);
    const amb_box_frame f = blank.view();
    amb_box_fitness out{};
    ASSERT_EQ(amb_box_tracker_fitness(scene.tracker, scene.model, &f, &scene.truth, &out), AMB_OK);
    EXPECT_EQ(out.edge, 0.0);
    // A box behind the camera projects nothing at all.
    Eigen::Isometry3d behind = scene.pose;
    behind.translation().z() = -1.0;
    const amb_box_fitness none = scene.fitness(state_of(behind, 0.0));
    EXPECT_EQ(none.edge_points_seen, 0);
    EXPECT_EQ(none.box, 0.0);
}

TEST(BoxFitness, HellingerDistanceIsZeroForTheSameColoursAndOneForDisjointOnes) {
    const int bins = 8;
    amb::MemoryLayout count;
    amb::SampleHistogram::lay_out(count, bins, nullptr);
    amb::SampleHistogram::lay_out(count, bins, nullptr);
    amb::ReferenceHistogram::lay_out(count, bins, nullptr);
    std::vector<unsigned char> memory(count.bytes_used() + AMB_ALIGNMENT);
    void *base = memory.data() + (AMB_ALIGNMENT - reinterpret_cast<std::uintptr_t>(memory.data()) % AMB_ALIGNMENT);
    amb::MemoryLayout layout(base);
    amb::SampleHistogram a, b;
    amb::ReferenceHistogram reference;
    amb::SampleHistogram::lay_out(layout, bins, &a);
    amb::SampleHistogram::lay_out(layout, bins, &b);
    amb::ReferenceHistogram::lay_out(layout, bins, &reference);
    for (int i = 0; i < 30; ++i) a.add(i % 3);  // bins 0, 1, 2 equally
    reference.add(a);
    for (int i = 0; i < 7; ++i) b.add(i % 3);
    // Eq. 6.8 by hand for 10, 10, 10 against 3, 2, 2.
    const double similarity = (std::sqrt(10.0 * 3) + std::sqrt(10.0 * 2) * 2) / std::sqrt(30.0 * 7);
    EXPECT_NEAR(reference.hellinger_distance(b), std::sqrt(1.0 - similarity), 1e-12);
    b.clear();
    for (int i = 0; i < 5; ++i) b.add(5);
    EXPECT_DOUBLE_EQ(reference.hellinger_distance(b), 1.0);
    b.clear();
    EXPECT_DOUBLE_EQ(reference.hellinger_distance(b), 1.0);  // empty
    b.add(0);
    b.add(1);
    b.add(2);
    EXPECT_NEAR(reference.hellinger_distance(b), 0.0, 1e-7);
}

TEST(BoxFitness, RefusesFramesAndStatesThatDoNotFit) {
    Scene scene;
    amb_box_frame f = scene.frame.view();
    amb_box_fitness out{};
    f.width = 320;
    EXPECT_EQ(amb_box_tracker_fitness(scene.tracker, scene.model, &f, &scene.truth, &out), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_box_tracker_last_error(scene.tracker)).find("320x480"), std::string::npos);
    f = scene.frame.view();
    f.edges = nullptr;
    EXPECT_EQ(amb_box_tracker_fitness(scene.tracker, scene.model, &f, &scene.truth, &out), AMB_E_INVALID_ARGUMENT);
    f = scene.frame.view();
    amb_box_state skewed = scene.truth;
    skewed.T_cam_box[0] = 2.0;
    EXPECT_EQ(amb_box_tracker_fitness(scene.tracker, scene.model, &f, &skewed, &out), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_box_tracker_last_error(scene.tracker)).find("rigid"), std::string::npos);
    Model empty = make_model();
    EXPECT_EQ(amb_box_tracker_fitness(scene.tracker, empty, &f, &scene.truth, &out), AMB_E_STATE);
}

}  // namespace
