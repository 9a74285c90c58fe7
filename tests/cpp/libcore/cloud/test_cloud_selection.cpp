// Selecting a cloud's points: by the image's blocks (the hand's wave), and dropping what an earlier frame
// shows staying where it is while the hand turned (a housing behind the hand), against the truth of which
// primitive each pixel saw.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "amb/amb.h"
#include "amb/cloud/rigid_transform.hpp"
#include "synthetic_depth.hpp"

namespace {

using amb::test::kinect_camera;
using amb::test::pose;

// What a frame of a hand turning in front of a still housing saw: the depth, and per pixel whether the
// hand (1), the housing (2), the wall behind (3) or nothing (0).
struct TurningHandFrame {
    std::vector<std::uint16_t> depth_mm;
    std::vector<int> seen;
    amb_depth_image view() const { return {depth_mm.data(), 640, 480, 640}; }
};

// The hand turns by angle_rad about an axis through the camera frame's (0, 0, 0.75) along x, as a wrist
// turns a hand about its forearm; the housing is a box behind it, on the axis, before a wall.
const Eigen::Vector3d kAxisPoint(0.0, 0.0, 0.75);

Eigen::Isometry3d hand_turn(double angle_rad) {
    return Eigen::Translation3d(kAxisPoint) * Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()) *
           Eigen::Translation3d(-kAxisPoint);
}

TurningHandFrame turning_hand_frame(double angle_rad) {
    const amb_intrinsics k = kinect_camera();
    const amb::test::Scene hand = amb::test::hand_like_object();
    amb::test::Scene housing;
    housing.add(amb::test::OrientedBox{Eigen::Isometry3d(Eigen::Translation3d(0.12, 0.0, 0.8)), {0.04, 0.06, 0.04}});
    housing.add(amb::test::Plane{{0.0, 0.0, 1.0}, 1.5});  // the wall behind
    const amb::test::Rendering h = hand.render(k, hand_turn(angle_rad) * pose({1, 0, 0}, -0.3, {-0.02, 0.0, 0.7}));
    const amb::test::Rendering s = housing.render(k, Eigen::Isometry3d::Identity());
    TurningHandFrame frame;
    frame.depth_mm.assign(640 * 480, 0);
    frame.seen.assign(640 * 480, 0);
    for (int i = 0; i < 640 * 480; ++i) {
        const bool hand_nearer = h.depth_mm[i] != 0 && (s.depth_mm[i] == 0 || h.depth_mm[i] < s.depth_mm[i]);
        if (hand_nearer) frame.depth_mm[i] = h.depth_mm[i], frame.seen[i] = 1;
        else if (s.depth_mm[i] != 0) frame.depth_mm[i] = s.depth_mm[i], frame.seen[i] = s.primitive[i] == 0 ? 2 : 3;
    }
    return frame;
}

// A cloud of a frame's depth (status: amb_cloud_init's, then amb_cloud_from_depth's).
struct Cloud {
    explicit Cloud(const TurningHandFrame &frame) {
        config.max_points = 640 * 480;
        config.camera = kinect_camera();
        config.min_depth_m = 0.4;
        config.max_depth_m = 4.0;
        config.max_depth_step_m = 0.02;
        bytes = amb_cloud_bytes_required(&config);
        memory = std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT);
        status = amb_cloud_init(memory, bytes, &config, &cloud);
        const amb_depth_image depth = frame.view();
        if (status == AMB_OK) status = amb_cloud_from_depth(cloud, &depth);
    }
    ~Cloud() { std::free(memory); }
    amb_cloud_config config{};
    std::size_t bytes = 0;
    void *memory = nullptr;
    amb_cloud *cloud = nullptr;
    int status = AMB_E_STATE;
};

void expect_consistent(const amb_cloud *cloud) {
    const int32_t n = amb_cloud_size(cloud);
    const int32_t *pixels = amb_cloud_pixels(cloud);
    const int32_t *at = amb_cloud_point_at_pixel(cloud);
    int32_t mapped = 0;
    for (int32_t i = 0; i < n; ++i) ASSERT_EQ(at[pixels[i]], i);
    for (int32_t p = 0; p < 640 * 480; ++p) mapped += at[p] >= 0;
    EXPECT_EQ(mapped, n);
}

TEST(CloudSelection, KeepsExactlyThePointsOfTheSetBlocks) {
    const Cloud c(turning_hand_frame(0.0));
    ASSERT_EQ(c.status, AMB_OK);
    std::vector<int32_t> before(amb_cloud_pixels(c.cloud), amb_cloud_pixels(c.cloud) + amb_cloud_size(c.cloud));
    std::vector<std::uint8_t> blocks(80 * 60, 0);
    for (int b = 0; b < 80 * 60; ++b) blocks[b] = (b * 7) % 3 == 0;
    ASSERT_EQ(amb_cloud_keep_blocks(c.cloud, blocks.data(), 80, 60), AMB_OK);
    std::vector<int32_t> expected;
    for (int32_t p : before)
        if (blocks[(p / 640 / 8) * 80 + (p % 640) / 8]) expected.push_back(p);
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(std::vector<int32_t>(amb_cloud_pixels(c.cloud), amb_cloud_pixels(c.cloud) + amb_cloud_size(c.cloud)), expected);
    expect_consistent(c.cloud);
}

TEST(CloudSelection, RefusesBlocksThatDoNotTileTheImage) {
    const Cloud c(turning_hand_frame(0.0));
    ASSERT_EQ(c.status, AMB_OK);
    const int32_t n = amb_cloud_size(c.cloud);
    std::vector<std::uint8_t> blocks(81 * 60, 1);
    EXPECT_EQ(amb_cloud_keep_blocks(c.cloud, blocks.data(), 81, 60), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_cloud_keep_blocks(c.cloud, blocks.data(), 0, 60), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_cloud_size(c.cloud), n);
}

TEST(CloudSelection, DropsTheStillHousingAndKeepsTheTurningHand) {
    const double turned = 20.0 * M_PI / 180.0;
    const TurningHandFrame reference = turning_hand_frame(0.0), now = turning_hand_frame(turned);
    const amb_depth_image reference_depth = reference.view();
    const Cloud c(now);
    ASSERT_EQ(c.status, AMB_OK);
    // Where this frame's points were in the reference, had they turned with the hand.
    const Eigen::Matrix4d ref_now = hand_turn(turned).inverse().matrix();
    double T_ref_now[16];
    amb::transform_to_row_major(ref_now, T_ref_now);
    // The housing points the reference can tell: seen there at their own pixel, and moved by the turn
    // well beyond twice the tolerance (those near the axis are not). The wall, sliding along itself where
    // it is nearest the axis, is partly indistinguishable from a turning surface and is not counted.
    std::vector<std::uint8_t> tellable(640 * 480, 0);
    int hand_before = 0, housing_tellable = 0;
    for (int32_t i = 0; i < amb_cloud_size(c.cloud); ++i) {
        const int32_t pixel = amb_cloud_pixels(c.cloud)[i];
        const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3f>(amb_cloud_points(c.cloud) + 3 * i).cast<double>();
        const double moved = ((ref_now.topLeftCorner<3, 3>() * p + ref_now.topRightCorner<3, 1>()) - p).norm();
        hand_before += now.seen[pixel] == 1;
        tellable[pixel] = now.seen[pixel] == 2 && reference.seen[pixel] == 2 && moved > 0.008;
        housing_tellable += tellable[pixel];
    }
    ASSERT_GT(hand_before, 1000);
    ASSERT_GT(housing_tellable, 1000);
    const int32_t before = amb_cloud_size(c.cloud);
    int32_t dropped = 0;
    ASSERT_EQ(amb_cloud_drop_static(c.cloud, &reference_depth, T_ref_now, 0.003, &dropped), AMB_OK);
    EXPECT_EQ(dropped, before - amb_cloud_size(c.cloud));
    int hand_after = 0, tellable_after = 0;
    for (int32_t i = 0; i < amb_cloud_size(c.cloud); ++i) {
        hand_after += now.seen[amb_cloud_pixels(c.cloud)[i]] == 1;
        tellable_after += tellable[amb_cloud_pixels(c.cloud)[i]];
    }
    EXPECT_GE(hand_after, 0.99 * hand_before);
    EXPECT_LE(tellable_after, 0.05 * housing_tellable);
    expect_consistent(c.cloud);
}

TEST(CloudSelection, DropsNothingWhenTheHandHasNotTurned) {
    const TurningHandFrame frame = turning_hand_frame(0.0);
    const amb_depth_image depth = frame.view();
    const Cloud c(frame);
    ASSERT_EQ(c.status, AMB_OK);
    const int32_t n = amb_cloud_size(c.cloud);
    double identity[16];
    amb::transform_to_row_major(Eigen::Matrix4d::Identity(), identity);
    int32_t dropped = -1;
    ASSERT_EQ(amb_cloud_drop_static(c.cloud, &depth, identity, 0.003, &dropped), AMB_OK);
    EXPECT_EQ(dropped, 0);
    EXPECT_EQ(amb_cloud_size(c.cloud), n);
}

TEST(CloudSelection, RefusesABadReferenceAndKeepsTheCloud) {
    const TurningHandFrame frame = turning_hand_frame(0.0);
    const amb_depth_image depth = frame.view();
    const Cloud c(frame);
    ASSERT_EQ(c.status, AMB_OK);
    const int32_t n = amb_cloud_size(c.cloud);
    double identity[16], sheared[16];
    amb::transform_to_row_major(Eigen::Matrix4d::Identity(), identity);
    Eigen::Matrix4d shear = Eigen::Matrix4d::Identity();
    shear(0, 1) = 0.3;
    amb::transform_to_row_major(shear, sheared);
    const amb_depth_image small{frame.depth_mm.data(), 320, 240, 320};
    EXPECT_EQ(amb_cloud_drop_static(c.cloud, &small, identity, 0.003, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_cloud_drop_static(c.cloud, &depth, sheared, 0.003, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_cloud_drop_static(c.cloud, &depth, identity, 0.0, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_cloud_drop_static(c.cloud, &depth, identity, NAN, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_cloud_size(c.cloud), n);
    EXPECT_NE(std::string(amb_cloud_last_error(c.cloud)).find("tolerance_m"), std::string::npos);
}

}  // namespace
