// The outline of Sec. 6.4.4 from top-down images of known polygons: edge points on the true outline,
// clockwise, evenly spaced, corners found and told concave from convex; several pieces and holes refused.
#include <gtest/gtest.h>

#include <cmath>

#include "box_outline.hpp"
#include "top_view_images.hpp"

namespace {

using namespace amb;

double distance_to_polygon(const std::vector<Eigen::Vector2d> &polygon, const Eigen::Vector2d &q) {
    double best = HUGE_VAL;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Eigen::Vector2d a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + t * (b - a) - q).norm());
    }
    return best;
}

TEST(BoxOutline, EdgePointsLieOnTheTrueOutlineClockwiseAndEvenlySpaced) {
    const host::TopView view = test::kinect_top_view();
    const std::vector<Eigen::Vector2d> truth = test::cross_box();
    const cv::Mat image = test::draw_top_view(view, {truth});
    host::BoxOutline outline;
    ASSERT_TRUE(host::outline_from_top_view(image, view, host::OutlineSettings{}, outline).is_ok());
    double worst = 0.0, twice_area = 0.0;
    const auto &p = outline.points;
    for (std::size_t i = 0; i < p.size(); ++i) {
        worst = std::max(worst, distance_to_polygon(truth, p[i]));
        const Eigen::Vector2d &next = p[(i + 1) % p.size()];
        twice_area += p[i].x() * next.y() - next.x() * p[i].y();
        EXPECT_NEAR((next - p[i]).norm(), 0.003, 0.0012) << i;
    }
    // A pixel is 1.33 mm on the table; the corners are rounded by the pixel grid.
    EXPECT_LT(worst, 0.0015);
    EXPECT_LT(twice_area, 0.0);  // clockwise
    EXPECT_NEAR(-0.5 * twice_area, 0.12 * 0.12 + 3 * 0.12 * 0.06 + 0.04 * 0.06, 0.0008);
}

TEST(BoxOutline, FindsTheCornersAndWhichAreConcave) {
    const host::TopView view = test::kinect_top_view();
    const std::vector<Eigen::Vector2d> truth = test::cross_box();
    host::BoxOutline outline;
    ASSERT_TRUE(host::outline_from_top_view(test::draw_top_view(view, {truth}), view, host::OutlineSettings{}, outline));
    ASSERT_EQ(outline.corners.size(), truth.size());
    int concave = 0;
    for (const host::OutlineCorner &c : outline.corners) {
        const Eigen::Vector2d &q = outline.points[static_cast<std::size_t>(c.point)];
        std::size_t nearest = 0;
        for (std::size_t i = 1; i < truth.size(); ++i)
            if ((truth[i] - q).norm() < (truth[nearest] - q).norm()) nearest = i;
        EXPECT_LT((truth[nearest] - q).norm(), 0.004);
        // Concave: where the top arm meets the side arms, and the narrow arm's root.
        const bool truly_concave = std::fabs(std::fabs(truth[nearest].x()) - 0.06) < 1e-9 && std::fabs(std::fabs(truth[nearest].y()) - 0.06) < 1e-9;
        const bool narrow_root = std::fabs(std::fabs(truth[nearest].x()) - 0.02) < 1e-9 && std::fabs(truth[nearest].y() + 0.06) < 1e-9;
        EXPECT_EQ(c.concave, truly_concave || narrow_root) << truth[nearest].transpose();
        concave += c.concave;
    }
    EXPECT_EQ(concave, 4);
}

TEST(BoxOutline, RefusesTwoPiecesAHoleAndAnEmptyTable) {
    const host::TopView view = test::kinect_top_view();
    host::BoxOutline outline;
    const std::vector<Eigen::Vector2d> a = {{-0.15, 0.05}, {-0.05, 0.05}, {-0.05, -0.05}, {-0.15, -0.05}};
    const std::vector<Eigen::Vector2d> b = {{0.05, 0.05}, {0.15, 0.05}, {0.15, -0.05}, {0.05, -0.05}};
    host::Status s = host::outline_from_top_view(test::draw_top_view(view, {a, b}), view, {}, outline);
    EXPECT_EQ(s.code(), host::Status::Code::invalid_argument);
    EXPECT_NE(s.message().find("2 separate regions"), std::string::npos);
    cv::Mat ring = test::draw_top_view(view, {{{-0.1, 0.1}, {0.1, 0.1}, {0.1, -0.1}, {-0.1, -0.1}}});
    cv::rectangle(ring, cv::Rect(300, 220, 40, 40), cv::Scalar(60, 90, 120), cv::FILLED);
    s = host::outline_from_top_view(ring, view, {}, outline);
    EXPECT_NE(s.message().find("hole"), std::string::npos);
    s = host::outline_from_top_view(test::draw_top_view(view, {}), view, {}, outline);
    EXPECT_EQ(s.code(), host::Status::Code::not_found);
    s = host::outline_from_top_view(cv::Mat(10, 10, CV_8UC3), view, {}, outline);
    EXPECT_NE(s.message().find("10x10"), std::string::npos);
}

}  // namespace
