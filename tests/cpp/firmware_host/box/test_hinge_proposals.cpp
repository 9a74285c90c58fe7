// Automatic hinge proposals (beyond the thesis): from the cross's concave corners, and from a crease drawn
// across an arm where the outline gives no hint.
#include <gtest/gtest.h>

#include <cmath>

#include "box_outline.hpp"
#include "hinge_proposals.hpp"
#include "top_view_images.hpp"

namespace {

using namespace amb;

// Whether some proposal joins points within 5 mm of a and b (either way round).
bool proposed(const std::vector<host::HingeProposal> &proposals, const host::BoxOutline &outline, const Eigen::Vector2d &a,
              const Eigen::Vector2d &b) {
    for (const host::HingeProposal &p : proposals) {
        const Eigen::Vector2d &u = outline.points[static_cast<std::size_t>(p.first)], &v = outline.points[static_cast<std::size_t>(p.second)];
        if (((u - a).norm() < 0.005 && (v - b).norm() < 0.005) || ((u - b).norm() < 0.005 && (v - a).norm() < 0.005)) return true;
    }
    return false;
}

TEST(HingeProposals, JoinTheConcaveCornersAcrossEveryArm) {
    const host::TopView view = test::kinect_top_view();
    const cv::Mat image = test::draw_top_view(view, {test::cross_box()});
    host::BoxOutline outline;
    ASSERT_TRUE(host::outline_from_top_view(image, view, {}, outline));
    const auto proposals = host::propose_hinges(outline, image, view, {});
    EXPECT_TRUE(proposed(proposals, outline, {-0.06, 0.06}, {0.06, 0.06}));    // top arm
    EXPECT_TRUE(proposed(proposals, outline, {0.06, 0.06}, {0.06, -0.06}));    // right arm
    EXPECT_TRUE(proposed(proposals, outline, {-0.06, 0.06}, {-0.06, -0.06}));  // left arm
    EXPECT_TRUE(proposed(proposals, outline, {-0.02, -0.06}, {0.02, -0.06}));  // the narrow arm below
    for (const host::HingeProposal &p : proposals) {
        EXPECT_LT(p.first, p.second);
        EXPECT_TRUE(host::inside_outline(outline.points, p.first, p.second));
    }
}

TEST(HingeProposals, FindACreaseThatTheOutlineCannotShow) {
    const host::TopView view = test::kinect_top_view();
    const std::vector<Eigen::Vector2d> strip = {{-0.15, 0.05}, {0.15, 0.05}, {0.15, -0.05}, {-0.15, -0.05}};
    cv::Mat image = test::draw_top_view(view, {strip});
    host::BoxOutline outline;
    ASSERT_TRUE(host::outline_from_top_view(image, view, {}, outline));
    EXPECT_TRUE(host::propose_hinges(outline, image, view, {}).empty());  // a rectangle has no concave corner
    // A darker crease across the strip at x = 0.04.
    cv::line(image, test::image_point(view, {0.04, 0.05}), test::image_point(view, {0.04, -0.05}), cv::Scalar(150, 105, 65), 2);
    const auto proposals = host::propose_hinges(outline, image, view, {});
    ASSERT_EQ(proposals.size(), 1u);
    EXPECT_EQ(proposals[0].cue, host::HingeProposal::Cue::internal_edge);
    EXPECT_TRUE(proposed(proposals, outline, {0.04, 0.05}, {0.04, -0.05}));
}

}  // namespace
