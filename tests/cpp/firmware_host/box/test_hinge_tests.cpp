// The haptic test (Sec. 6.4.4.3) on effort profiles with known excess, the placement of a hinge on the
// ideal line (Fig. 6.6), and the frame preparation's images against what OpenCV makes of a known scene.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "frame_preparation.hpp"
#include "haptic_test.hpp"
#include "hinge_placement.hpp"

namespace {

using namespace amb;

TEST(HapticTest, NoiseAroundTheBaselineNeverStopsTheMotion) {
    std::vector<double> baseline(300);
    for (std::size_t i = 0; i < baseline.size(); ++i) baseline[i] = 1.0 + std::sin(0.02 * i);
    host::HapticTest test;
    ASSERT_TRUE(host::HapticTest::make(baseline, {}, test));
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 2.0);  // "very noisy": sigma 2 N at 100 Hz
    for (double b : baseline) EXPECT_FALSE(test.add({b + noise(rng), 0.5 * noise(rng), 0.5 * noise(rng)}));
    // Averaging 50 samples leaves about 2 / sqrt(50) = 0.3 N of the noise, and the magnitude of a noisy
    // vector is biased upwards by about 1 N here: well under zeta_h.
    EXPECT_LT(test.worst_excess_n(), 3.0);
    EXPECT_EQ(test.smoothed().size(), baseline.size());
}

TEST(HapticTest, StopsWhenTheSmoothedEffortExceedsTheBaselineByZetaH) {
    const std::vector<double> baseline(200, 1.0);
    host::HapticTest test;
    ASSERT_TRUE(host::HapticTest::make(baseline, {50, 4.0}, test));
    // 1 N for 100 samples, then 11 N: the average of the last 50 passes 5 N when more than 20 of them are
    // the larger, that is at the 21st.
    int stopped_at = -1;
    for (int i = 0; i < 200 && stopped_at < 0; ++i)
        if (test.add({i < 100 ? 1.0 : 11.0, 0.0, 0.0})) stopped_at = i;
    EXPECT_EQ(stopped_at, 120);
    EXPECT_TRUE(test.failed());
    test.begin();
    EXPECT_FALSE(test.failed());
    host::HapticTest bad;
    EXPECT_FALSE(host::HapticTest::make({}, {}, bad));
}

TEST(HingePlacement, PutsTheHingeOnTheIdealLine) {
    const Eigen::Vector2d a(0.03, -0.02), b(-0.05, 0.07), ideal_a(0.4, 0.1), ideal_b(0.4, 0.3);
    const host::PlanarPose pose = host::pose_for_hinge(a, b, ideal_a, ideal_b);
    const Eigen::Vector2d pa = pose.apply(a), pb = pose.apply(b);
    EXPECT_LT((0.5 * (pa + pb) - 0.5 * (ideal_a + ideal_b)).norm(), 1e-12);
    EXPECT_LT(((pb - pa).normalized() - (ideal_b - ideal_a).normalized()).norm(), 1e-12);
    EXPECT_NEAR((pb - pa).norm(), (b - a).norm(), 1e-12);
    const host::PlanarPose back = pose.then(pose.inverse());
    EXPECT_NEAR(back.x, 0.0, 1e-12);
    EXPECT_NEAR(back.y, 0.0, 1e-12);
    EXPECT_NEAR(back.yaw_rad, 0.0, 1e-12);
}

TEST(HingePlacement, RenumberingMakesTheLargerSideTheRoot) {
    // A clockwise 0.3 x 0.1 strip, a point every 0.05 m; hinge (1, 13) at x = -0.1 cuts off the big right part.
    std::vector<Eigen::Vector2d> strip;
    for (int i = 0; i <= 6; ++i) strip.emplace_back(-0.15 + 0.05 * i, 0.05);
    strip.emplace_back(0.15, 0.0);
    for (int i = 0; i <= 6; ++i) strip.emplace_back(0.15 - 0.05 * i, -0.05);
    strip.emplace_back(-0.15, 0.0);
    const auto [cut, rest] = host::side_areas(strip, 1, 13);
    EXPECT_NEAR(cut, 0.25 * 0.1, 1e-12);
    EXPECT_NEAR(rest, 0.05 * 0.1, 1e-12);
    const int start = host::start_for_held_larger_side(strip, 1, 13);
    ASSERT_NE(start, 0);
    const auto hinge = host::renumbered_hinge(1, 13, start, static_cast<int>(strip.size()));
    const auto renamed = host::renumbered(strip, start);
    const auto [flap, held] = host::side_areas(renamed, hinge.first, hinge.second);
    EXPECT_NEAR(flap, 0.05 * 0.1, 1e-12);
    EXPECT_NEAR(held, 0.25 * 0.1, 1e-12);
    EXPECT_EQ(renamed[static_cast<std::size_t>(hinge.second)], strip[1]);
    EXPECT_EQ(renamed[static_cast<std::size_t>(hinge.first)], strip[13]);
    EXPECT_EQ(host::start_for_held_larger_side(renamed, hinge.first, hinge.second), 0);
}

TEST(FramePreparation, EdgesGradientAndColourOfAKnownScene) {
    cv::Mat rgb(120, 160, CV_8UC3, cv::Scalar(40, 60, 160));
    cv::rectangle(rgb, cv::Rect(50, 30, 60, 50), cv::Scalar(200, 140, 60), cv::FILLED);
    host::BoxFramePreparer preparer(160, 120, {50, 120, 1.0});
    ASSERT_TRUE(preparer.prepare(rgb.ptr<std::uint8_t>(), static_cast<int>(rgb.step)));
    const amb_box_frame f = preparer.frame();
    ASSERT_EQ(f.width, 160);
    // The left side of the rectangle is an edge, with a gradient along u; the middle is no edge.
    int left_edges = 0;
    for (int v = 40; v < 70; ++v)
        for (int u = 48; u <= 51; ++u)
            if (f.edges[v * f.stride + u]) {
                ++left_edges;
                EXPECT_GT(std::abs(f.gradient_x[v * f.stride + u]), 4 * std::abs(f.gradient_y[v * f.stride + u]));
            }
    EXPECT_GE(left_edges, 30);
    EXPECT_EQ(f.edges[55 * f.stride + 80], 0);
    // Hue and saturation are OpenCV's for the colours far from the blur.
    cv::Mat inside(1, 1, CV_8UC3, cv::Scalar(200, 140, 60)), hsv;
    cv::cvtColor(inside, hsv, cv::COLOR_RGB2HSV);
    EXPECT_EQ(f.hue_saturation[2 * (55 * f.stride + 80)], hsv.at<cv::Vec3b>(0, 0)[0]);
    EXPECT_EQ(f.hue_saturation[2 * (55 * f.stride + 80) + 1], hsv.at<cv::Vec3b>(0, 0)[1]);
    EXPECT_FALSE(preparer.prepare(rgb.ptr<std::uint8_t>(), 10));
}

}  // namespace
