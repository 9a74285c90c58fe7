// Sec. 4.2.3 filtering: the 3D box from the 2D hand box that follows the hand, erosion near depth
// discontinuities, and the depth quantile that places the box; against brute force and analytic scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "synthetic_depth.hpp"

namespace {

using amb::test::kinect_camera;
using amb::test::pose;

amb_cloud_config config(int max_points, double step_m, int erosion_px) {
    amb_cloud_config c{};
    c.max_points = max_points;
    c.camera = kinect_camera();
    c.min_depth_m = 0.4;
    c.max_depth_m = 4.0;
    c.max_depth_step_m = step_m;
    c.erosion_radius_px = erosion_px;
    return c;
}

struct Cloud {
    explicit Cloud(const amb_cloud_config &config) {
        bytes = amb_cloud_bytes_required(&config);
        memory = std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT);
        status = amb_cloud_init(memory, bytes, &config, &cloud);
    }
    ~Cloud() { std::free(memory); }
    std::size_t bytes = 0;
    void *memory = nullptr;
    amb_cloud *cloud = nullptr;
    int status = AMB_E_STATE;
};

// Depth with holes and steps: patches of constant depth at random levels, some patches empty.
std::vector<uint16_t> patchy_depth(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> level(0, 5);
    std::vector<uint16_t> depth(640 * 480);
    std::vector<int> patch_level(80 * 60);
    for (int &l : patch_level) l = level(random);
    for (int v = 0; v < 480; ++v)
        for (int u = 0; u < 640; ++u) {
            const int l = patch_level[(v / 8) * 80 + u / 8];
            // Level 0 is a hole; within a patch a gentle slope (1 mm per 4 px) that is no discontinuity.
            depth[v * 640 + u] = l == 0 ? 0 : static_cast<uint16_t>(700 + 40 * l + (u % 8) / 4);
        }
    return depth;
}

TEST(CloudErosion, KeepsExactlyThePixelsWhoseSquareHoldsOnlyReadingsFreeOfDiscontinuities) {
    for (int radius : {0, 1, 2, 3}) {
        Cloud c(config(640 * 480, 0.02, radius));
        ASSERT_EQ(c.status, AMB_OK);
        const std::vector<uint16_t> depth = patchy_depth(7 + radius);
        const amb_depth_image image{depth.data(), 640, 480, 640};
        ASSERT_EQ(amb_cloud_from_depth(c.cloud, &image), AMB_OK);

        // Brute force: a reading is "good" when no neighbour with a reading differs from it by > 20 mm.
        auto reading = [&](int u, int v) { return u >= 0 && v >= 0 && u < 640 && v < 480 && depth[v * 640 + u] != 0; };
        auto good = [&](int u, int v) {
            if (!reading(u, v)) return false;
            const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
            for (int k = 0; k < 4; ++k)
                if (reading(u + du[k], v + dv[k]) &&
                    std::abs(depth[(v + dv[k]) * 640 + u + du[k]] - depth[v * 640 + u]) > 20)
                    return false;
            return true;
        };
        std::vector<int32_t> expected;
        for (int v = 0; v < 480; ++v)
            for (int u = 0; u < 640; ++u) {
                bool keep = true;
                for (int dv = -radius; dv <= radius && keep; ++dv)
                    for (int du = -radius; du <= radius && keep; ++du) keep = good(u + du, v + dv);
                if (keep) expected.push_back(v * 640 + u);
            }
        ASSERT_GT(expected.size(), 1000u) << "the scene must leave something to keep";
        const int32_t n = amb_cloud_size(c.cloud);
        std::vector<int32_t> kept(amb_cloud_pixels(c.cloud), amb_cloud_pixels(c.cloud) + n);
        EXPECT_EQ(kept, expected) << "erosion radius " << radius;
        // The pixel map and the point list agree.
        const int32_t *at = amb_cloud_point_at_pixel(c.cloud);
        int mapped = 0;
        for (int i = 0; i < 640 * 480; ++i)
            if (at[i] >= 0) {
                ++mapped;
                EXPECT_EQ(kept[at[i]], i);
            }
        EXPECT_EQ(mapped, n);
    }
}

TEST(CloudBox, BoxFromRectHoldsTheRectsFrustumToTheDiagonalDepth) {
    const amb_intrinsics k = kinect_camera();
    const amb_pixel_rect rect{300, 200, 379, 259};  // 80 x 60 px
    amb_cloud_box box;
    ASSERT_EQ(amb_cloud_box_from_rect(&k, &rect, 0.8, &box), AMB_OK);
    // Sec. 4.2.3: depth extent = the 2D diagonal at the hand's depth: 100 px at 0.8 m and f = 525.
    const double diagonal = 0.8 * 100.0 / 525.0;
    EXPECT_NEAR(2 * box.half_size_m[2], diagonal, 1e-12);
    EXPECT_NEAR(box.T_cam_box[11] - box.half_size_m[2], 0.8, 1e-12);
    // Every corner of the rect's frustum between the two depths lies in the box, and the box is tight.
    double worst_slack = 1.0;
    for (double z : {0.8, 0.8 + diagonal})
        for (double u : {299.5, 379.5})
            for (double v : {199.5, 259.5}) {
                const double x = (u - k.cx) * z / k.fx, y = (v - k.cy) * z / k.fy;
                const double sx = box.half_size_m[0] - std::abs(x - box.T_cam_box[3]);
                const double sy = box.half_size_m[1] - std::abs(y - box.T_cam_box[7]);
                EXPECT_GE(sx, -1e-12);
                EXPECT_GE(sy, -1e-12);
                worst_slack = std::min({worst_slack, sx, sy});
            }
    EXPECT_NEAR(worst_slack, 0.0, 1e-12);
    const amb_pixel_rect outside{600, 200, 700, 259};
    EXPECT_EQ(amb_cloud_box_from_rect(&k, &outside, 0.8, &box), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_cloud_box_from_rect(&k, &rect, 0.0, &box), AMB_E_INVALID_ARGUMENT);
}

TEST(CloudBox, DepthQuantileMatchesSorting) {
    Cloud c(config(1000, 0.0, 0));
    ASSERT_EQ(c.status, AMB_OK);
    const std::vector<uint16_t> depth = patchy_depth(3);
    const amb_depth_image image{depth.data(), 640, 480, 640};
    const amb_pixel_rect rect{100, 50, 299, 199};
    std::vector<uint16_t> readings;
    for (int v = rect.v_min; v <= rect.v_max; ++v)
        for (int u = rect.u_min; u <= rect.u_max; ++u)
            if (depth[v * 640 + u]) readings.push_back(depth[v * 640 + u]);
    std::sort(readings.begin(), readings.end());
    for (double fraction : {0.0, 0.05, 0.5, 0.93, 1.0}) {
        double got = 0;
        ASSERT_EQ(amb_cloud_depth_quantile(c.cloud, &image, &rect, fraction, &got), AMB_OK);
        const std::size_t rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(fraction * readings.size())));
        EXPECT_NEAR(got, readings[rank - 1] * 1e-3, 1e-12) << "fraction " << fraction;
    }
    const std::vector<uint16_t> empty(640 * 480, 0);
    const amb_depth_image nothing{empty.data(), 640, 480, 640};
    double got = 0;
    EXPECT_EQ(amb_cloud_depth_quantile(c.cloud, &nothing, &rect, 0.5, &got), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_cloud_last_error(c.cloud)).find("no depth reading"), std::string::npos);
}

// The hand-like object in front of a wall and above a table; the box from its 2D box keeps it alone, and
// moved with the object's motion it keeps it alone after the motion too.
TEST(CloudBox, TheBoxKeepsTheHandAndFollowsItsMotion) {
    amb::test::Scene scene = amb::test::hand_like_object();
    scene.add(amb::test::Plane{{0, 0, 1}, 0.45});   // a wall 45 cm behind the object
    scene.add(amb::test::Plane{{0, 1, 0}, 0.2});    // a table below it
    const int object_primitives = 6;
    const amb_intrinsics k = kinect_camera();
    const Eigen::Isometry3d T_cam_object = pose({1, 0.3, 0}, 0.25, {0.0, 0.0, 0.7});
    const amb::test::Rendering first = scene.render(k, T_cam_object);

    // The 2D hand box: the object's pixels, padded by 5 px as a wave detector's blocks would be.
    amb_pixel_rect rect{640, 480, -1, -1};
    int object_pixels = 0;
    for (int v = 0; v < 480; ++v)
        for (int u = 0; u < 640; ++u)
            if (first.primitive[v * 640 + u] >= 0 && first.primitive[v * 640 + u] < object_primitives) {
                rect = {std::min(rect.u_min, u), std::min(rect.v_min, v), std::max(rect.u_max, u), std::max(rect.v_max, v)};
                ++object_pixels;
            }
    rect = {rect.u_min - 5, rect.v_min - 5, rect.u_max + 5, rect.v_max + 5};
    Cloud c(config(640 * 480, 0.02, 1));
    ASSERT_EQ(c.status, AMB_OK);
    const amb_depth_image image = first.depth_view();
    double near_m = 0;
    ASSERT_EQ(amb_cloud_depth_quantile(c.cloud, &image, &rect, 0.01, &near_m), AMB_OK);
    amb_cloud_box box;
    ASSERT_EQ(amb_cloud_box_from_rect(&k, &rect, near_m - 0.01, &box), AMB_OK);

    auto check = [&](const amb::test::Rendering &r, const amb_cloud_box &b, double min_kept_fraction) {
        const amb_depth_image view = r.depth_view();
        const amb_rgb_image colour = r.rgb_view();
        EXPECT_EQ(amb_cloud_from_frame(c.cloud, &view, &colour, &b), AMB_OK);
        const int32_t n = amb_cloud_size(c.cloud);
        int on_object = 0, visible = 0;
        for (int32_t i = 0; i < n; ++i) {
            const int32_t pixel = amb_cloud_pixels(c.cloud)[i];
            on_object += r.primitive[pixel] >= 0 && r.primitive[pixel] < object_primitives;
            for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(amb_cloud_colours(c.cloud)[3 * i + ch], r.rgb[3 * pixel + ch]);
        }
        for (int p : r.primitive) visible += p >= 0 && p < object_primitives;
        EXPECT_EQ(on_object, n) << "every kept point lies on the object";
        EXPECT_GE(n, min_kept_fraction * visible) << n << " of " << visible << " object pixels kept";
        return n;
    };
    check(first, box, 0.85);

    // The object turns 40 degrees about an axis through it and moves 15 cm; the box moves with it.
    const Eigen::Isometry3d motion = pose({0.2, 1, 0.1}, 0.7, {0.15, -0.02, 0.03});
    const Eigen::Isometry3d T_cam_object2 = Eigen::Translation3d(T_cam_object.translation()) * motion *
                                            Eigen::Translation3d(-T_cam_object.translation()) * T_cam_object;
    const amb::test::Rendering second = scene.render(k, T_cam_object2);
    const Eigen::Isometry3d camera_motion = T_cam_object2 * T_cam_object.inverse();
    Eigen::Matrix4d box_pose = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(box.T_cam_box);
    amb_cloud_box moved = box;
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(moved.T_cam_box) = camera_motion.matrix() * box_pose;
    const int32_t with_moved_box = check(second, moved, 0.85);
    // Without moving the box, part of the object falls outside it: the test above is not vacuous.
    const amb_depth_image view2 = second.depth_view();
    ASSERT_EQ(amb_cloud_from_frame(c.cloud, &view2, nullptr, &box), AMB_OK);
    int on_object = 0;
    for (int32_t i = 0; i < amb_cloud_size(c.cloud); ++i) {
        const int p = second.primitive[amb_cloud_pixels(c.cloud)[i]];
        on_object += p >= 0 && p < object_primitives;
    }
    EXPECT_LT(on_object, 0.8 * with_moved_box);
}

TEST(CloudBox, BadFramesAreRefusedWithTheReasonAndTheCloudKept) {
    Cloud c(config(640 * 480, 0.02, 1));
    ASSERT_EQ(c.status, AMB_OK);
    std::vector<uint16_t> depth(640 * 480, 900);
    const amb_depth_image image{depth.data(), 640, 480, 640};
    ASSERT_EQ(amb_cloud_from_depth(c.cloud, &image), AMB_OK);
    const int32_t before = amb_cloud_size(c.cloud);
    std::vector<uint8_t> rgb(320 * 240 * 3);
    const amb_rgb_image small{rgb.data(), 320, 240, 960};
    EXPECT_EQ(amb_cloud_from_frame(c.cloud, &image, &small, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_cloud_last_error(c.cloud)).find("colour image is 320x240"), std::string::npos);
    amb_cloud_box skewed{{1, 0.5, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.8, 0, 0, 0, 1}, {0.1, 0.1, 0.1}};
    EXPECT_EQ(amb_cloud_from_frame(c.cloud, &image, nullptr, &skewed), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_cloud_last_error(c.cloud)).find("not a rigid transform"), std::string::npos);
    amb_cloud_box flat{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.8, 0, 0, 0, 1}, {0.1, 0.0, 0.1}};
    EXPECT_EQ(amb_cloud_from_frame(c.cloud, &image, nullptr, &flat), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_cloud_last_error(c.cloud)).find("half size 1"), std::string::npos);
    EXPECT_EQ(amb_cloud_size(c.cloud), before);
    amb_cloud_config bad = config(10, 0.0005, 1);
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_cloud_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("max_depth_step_m"), std::string::npos);
    bad = config(10, 0.02, -1);
    EXPECT_EQ(amb_cloud_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("erosion_radius_px"), std::string::npos);
}

TEST(CloudBox, OverCapacityInsideTheBoxKeepsThePreviousCloud) {
    Cloud c(config(500, 0.02, 0));
    ASSERT_EQ(c.status, AMB_OK);
    std::vector<uint16_t> depth(640 * 480, 900);
    const amb_depth_image image{depth.data(), 640, 480, 640};
    amb_cloud_box small{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.9, 0, 0, 0, 1}, {0.015, 0.015, 0.05}};
    ASSERT_EQ(amb_cloud_from_frame(c.cloud, &image, nullptr, &small), AMB_OK);
    const int32_t before = amb_cloud_size(c.cloud);
    EXPECT_GT(before, 200);
    const std::vector<float> points(amb_cloud_points(c.cloud), amb_cloud_points(c.cloud) + 3 * before);
    amb_cloud_box large = small;
    large.half_size_m[0] = large.half_size_m[1] = 0.1;
    EXPECT_EQ(amb_cloud_from_frame(c.cloud, &image, nullptr, &large), AMB_E_CAPACITY);
    EXPECT_EQ(amb_cloud_size(c.cloud), before);
    EXPECT_EQ(std::vector<float>(amb_cloud_points(c.cloud), amb_cloud_points(c.cloud) + 3 * before), points);
    EXPECT_GE(amb_cloud_point_at_pixel(c.cloud)[amb_cloud_pixels(c.cloud)[0]], 0);
}

TEST(CloudBox, MakesNoAllocationAcrossHundredsOfBoxedColourFrames) {
    const amb::test::Rendering r = amb::test::hand_like_object().render(kinect_camera(), pose({1, 0, 0}, 0.3, {0, 0, 0.7}));
    Cloud c(config(640 * 480, 0.02, 2));
    ASSERT_EQ(c.status, AMB_OK);
    const amb_depth_image depth = r.depth_view();
    const amb_rgb_image rgb = r.rgb_view();
    amb_cloud_box box{{1, 0, 0, 0, 0, 1, 0, -0.04, 0, 0, 1, 0.7, 0, 0, 0, 1}, {0.12, 0.12, 0.12}};
    amb::test::CountAllocations scope;
    for (int frame = 0; frame < 300; ++frame) {
        box.T_cam_box[3] = 0.001 * (frame % 10);
        ASSERT_EQ(amb_cloud_from_frame(c.cloud, &depth, &rgb, &box), AMB_OK);
    }
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_GT(amb_cloud_size(c.cloud), 1000);
}

}  // namespace
