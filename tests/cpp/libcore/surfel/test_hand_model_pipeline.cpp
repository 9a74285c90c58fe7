// Sec. 4.2.3 end to end on a rendered hand: the box from the 2D hand box, ICP from frame to frame while
// the wrist turns, a merge every phi_model = 5 degrees; the model against the true surface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "amb/amb.h"
#include "component_memory.hpp"
#include "synthetic_depth.hpp"

namespace {

using namespace amb::test;

struct BuiltModel {
    double rms_m = 0;             // surfels to the true surface
    double final_error_m = 0;     // tracked pose against the truth after the last frame
    double final_error_deg = 0;
    int32_t surfels = 0;
    int lost_frames = 0;
};

// The hand turns by up to 90 degrees about a wrist axis 8 cm behind the palm's centre, a frame per degree,
// in front of a wall, with the Kinect's noise at 0.7 m.
BuiltModel build_while_turning(const amb_surfel_model_config &surfel_config, int degrees) {
    Scene scene = hand_like_object();
    const int hand_primitives = 6;
    scene.add(Plane{{0, 0, 1}, 0.35});
    const Eigen::Isometry3d T_cam_object0 = pose({1, 0, 0}, 0.35, {0.0, 0.02, 0.7});
    const Eigen::Vector3d wrist(0.0, 0.08, 0.0), wrist_axis(0.0, 1.0, 0.1);
    auto T_cam_object = [&](double angle) {
        return T_cam_object0 * Eigen::Translation3d(wrist) * Eigen::AngleAxisd(angle, wrist_axis.normalized()) *
               Eigen::Translation3d(-wrist);
    };
    auto cloud = make_cloud();
    auto icp = make_icp();
    auto model = make_surfel_model(surfel_config);
    EXPECT_EQ(cloud.status, AMB_OK);
    EXPECT_EQ(icp.status, AMB_OK);
    EXPECT_EQ(model.status, AMB_OK);

    // The 2D hand box from the first frame (as the wave detector gives it), and the 3D box from it.
    const Rendering first = scene.render(kinect_camera(), T_cam_object(0), 0.00137, 1);
    amb_pixel_rect rect{640, 480, -1, -1};
    for (int v = 0; v < 480; ++v)
        for (int u = 0; u < 640; ++u)
            if (first.primitive[v * 640 + u] >= 0 && first.primitive[v * 640 + u] < hand_primitives)
                rect = {std::min(rect.u_min, u), std::min(rect.v_min, v), std::max(rect.u_max, u), std::max(rect.v_max, v)};
    rect = {rect.u_min - 8, rect.v_min - 8, rect.u_max + 8, rect.v_max + 8};
    const amb_depth_image first_depth = first.depth_view();
    double near_m = 0;
    EXPECT_EQ(amb_cloud_depth_quantile(cloud, &first_depth, &rect, 0.02, &near_m), AMB_OK);
    amb_cloud_box box0;
    const amb_intrinsics camera = kinect_camera();
    EXPECT_EQ(amb_cloud_box_from_rect(&camera, &rect, near_m - 0.01, &box0), AMB_OK);
    const Eigen::Isometry3d T_cam_box0 = RowMajor(box0.T_cam_box).isometry();

    // The model's frame is the camera's at the first frame: T_cam_model starts at the identity.
    Eigen::Isometry3d T_cam_model = Eigen::Isometry3d::Identity(), at_last_merge = T_cam_model;
    BuiltModel built;
    for (int degree = 0; degree <= degrees; ++degree) {
        const Rendering r = degree == 0 ? first : scene.render(kinect_camera(), T_cam_object(degree * M_PI / 180), 0.00137, degree + 1);
        amb_cloud_box box = box0;
        const RowMajor moved(T_cam_model * T_cam_box0);
        std::copy(moved.m, moved.m + 16, box.T_cam_box);
        const amb_depth_image depth = r.depth_view();
        const amb_rgb_image rgb = r.rgb_view();
        EXPECT_EQ(amb_cloud_from_frame(cloud, &depth, &rgb, &box), AMB_OK);
        if (degree == 0) {
            EXPECT_EQ(amb_surfel_model_start(model, cloud, RowMajor(T_cam_model).m, nullptr), AMB_OK);
            continue;
        }
        const amb_oriented_points surfels = amb_surfel_model_points(model);
        amb_icp_result result;
        const int status = amb_icp_align(icp, &surfels, cloud, RowMajor(T_cam_model).m, &result);
        if (status == AMB_E_LOST) {
            ++built.lost_frames;
            continue;
        }
        T_cam_model = RowMajor(result.T_cam_model).isometry();
        // Sec. 4.2.3.2: merge every phi_model of rotation since the last merge.
        if (Eigen::AngleAxisd(at_last_merge.linear().transpose() * T_cam_model.linear()).angle() >= 5.0 * M_PI / 180) {
            EXPECT_EQ(amb_surfel_model_merge(model, cloud, RowMajor(T_cam_model).m, nullptr), AMB_OK);
            at_last_merge = T_cam_model;
        }
    }
    const Eigen::Isometry3d truth = T_cam_object(degrees * M_PI / 180) * T_cam_object0.inverse();
    built.final_error_m = translation_error_m(T_cam_model, truth);
    built.final_error_deg = rotation_error_deg(T_cam_model, truth);
    built.surfels = amb_surfel_model_count(model);
    double sum = 0;
    const Eigen::Isometry3d T_object_model = T_cam_object0.inverse();
    for (int32_t i = 0; i < built.surfels; ++i) {
        const Eigen::Vector3d p = T_object_model * Eigen::Map<const Eigen::Vector3f>(amb_surfel_model_positions(model) + 3 * i).cast<double>();
        const double d = scene.distance_to_surface(p);
        sum += d * d;
    }
    built.rms_m = std::sqrt(sum / std::max(1, built.surfels));
    return built;
}

TEST(HandModelPipeline, TrackingAndMergingWhileTheWristTurnsBuildsAnAccurateModel) {
    const BuiltModel built = build_while_turning(hand_surfel_config(200000), 60);
    std::printf("model: %d surfels, %.3f mm RMS to the surface; tracking after 60 degrees: %.3f mm, %.3f deg\n",
                built.surfels, 1000 * built.rms_m, 1000 * built.final_error_m, built.final_error_deg);
    EXPECT_EQ(built.lost_frames, 0);
    EXPECT_LT(1000 * built.final_error_m, 2.0) << "drift after 60 frames";
    EXPECT_LT(built.final_error_deg, 0.5);
    EXPECT_GT(built.surfels, 8000);
    // The thesis measured 4 mm against a 3dMD scan; one frame's noise here is 1.4 mm.
    EXPECT_LT(1000 * built.rms_m, 1.2);
}

}  // namespace
