// Projective-association point-to-plane ICP (Sec. 4.2.3.1) against rendered scenes with known motions:
// accuracy, the z-buffer, outlier rejection, lost and not-converged statuses, no allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "amb/icp/projective_association.hpp"
#include "component_memory.hpp"
#include "synthetic_depth.hpp"

namespace {

using namespace amb::test;

// A model made of a frame's points and normals, moved into the object's frame.
struct Model {
    std::vector<float> positions, normals;
    amb_oriented_points view() const {
        return {positions.data(), normals.data(), static_cast<int32_t>(positions.size() / 3)};
    }
};

Model model_from(const amb_cloud *cloud, const Eigen::Isometry3d &T_cam_object) {
    Model m;
    const Eigen::Isometry3d T_object_cam = T_cam_object.inverse();
    for (int32_t i = 0; i < amb_cloud_size(cloud); ++i) {
        const Eigen::Vector3d p = T_object_cam * Eigen::Map<const Eigen::Vector3f>(amb_cloud_points(cloud) + 3 * i).cast<double>();
        const Eigen::Vector3f n_cam = Eigen::Map<const Eigen::Vector3f>(amb_cloud_normals(cloud) + 3 * i);
        if (n_cam.isZero()) continue;
        const Eigen::Vector3d n = T_object_cam.linear() * n_cam.cast<double>();
        m.positions.insert(m.positions.end(), {float(p.x()), float(p.y()), float(p.z())});
        m.normals.insert(m.normals.end(), {float(n.x()), float(n.y()), float(n.z())});
    }
    return m;
}

// The object seen at T_cam_object, and a model of it from that view.
struct TrackingScenario {
    Scene scene = hand_like_object();
    Component<amb_cloud> cloud = make_cloud();
    Component<amb_icp> icp = make_icp();
    Eigen::Isometry3d T_start = pose({1, 0.2, 0}, 0.3, {0.01, 0.03, 0.7});
    Model model;
    TrackingScenario() {
        const Rendering r = scene.render(kinect_camera(), T_start);
        const amb_depth_image depth = r.depth_view();
        EXPECT_EQ(amb_cloud_from_depth(cloud, &depth), AMB_OK);
        model = model_from(cloud, T_start);
    }
    // The object moved by a motion about its own centre (frame of the object).
    Eigen::Isometry3d moved(const Eigen::Isometry3d &motion) const { return T_start * motion; }
    int align_with(const Rendering &r, const Eigen::Isometry3d &guess, amb_icp_result &result) {
        const amb_depth_image depth = r.depth_view();
        EXPECT_EQ(amb_cloud_from_depth(cloud, &depth), AMB_OK);
        const amb_oriented_points m = model.view();
        return amb_icp_align(icp, &m, cloud, RowMajor(guess).m, &result);
    }
};

TEST(ProjectiveIcp, RecoversFrameToFrameMotionsToAFractionOfAMillimetre) {
    TrackingScenario s;
    ASSERT_EQ(s.cloud.status, AMB_OK);
    ASSERT_EQ(s.icp.status, AMB_OK);
    ASSERT_GT(s.model.positions.size(), 3u * 5000);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double worst_mm = 0, worst_deg = 0;
    for (int trial = 0; trial < 8; ++trial) {
        // Up to 3 degrees and 1 cm between frames: a hand turned slowly at 30 frames per second.
        const Eigen::Isometry3d motion = pose({unit(random), unit(random), unit(random)}, 0.05 * unit(random),
                                              0.01 * Eigen::Vector3d(unit(random), unit(random), unit(random)));
        const Eigen::Isometry3d truth = s.moved(motion);
        amb_icp_result result;
        ASSERT_EQ(s.align_with(s.scene.render(kinect_camera(), truth), s.T_start, result), AMB_OK)
            << amb_icp_last_error(s.icp);
        EXPECT_EQ(result.converged, 1);
        EXPECT_EQ(result.lost, 0);
        EXPECT_GT(result.inliers, 3000);
        EXPECT_LE(result.inliers, result.visible);
        EXPECT_LT(result.residual_m, 0.001);
        const Eigen::Isometry3d got = RowMajor(result.T_cam_model).isometry();
        worst_mm = std::max(worst_mm, 1000 * translation_error_m(got, truth));
        worst_deg = std::max(worst_deg, rotation_error_deg(got, truth));
    }
    // Noise-free but rounded to millimetres; the thesis's floor is 2 mm.
    EXPECT_LT(worst_mm, 0.3);
    EXPECT_LT(worst_deg, 0.1);
}

TEST(ProjectiveIcp, IsPreciseUnderKinectNoise) {
    TrackingScenario s;
    const Eigen::Isometry3d truth = s.moved(pose({0, 1, 0}, 0.03, {0.004, -0.003, 0.002}));
    std::vector<Eigen::Vector3d> positions;
    for (unsigned seed = 1; seed <= 10; ++seed) {
        amb_icp_result result;
        // sigma_z(0.7 m) = 0.0012 + 0.0019 (0.7 - 0.4)^2 m (Nguyen et al. 2012).
        ASSERT_EQ(s.align_with(s.scene.render(kinect_camera(), truth, 0.00137, seed), s.T_start, result), AMB_OK);
        const Eigen::Isometry3d got = RowMajor(result.T_cam_model).isometry();
        EXPECT_LT(translation_error_m(got, truth), 0.001);
        positions.push_back(got.translation());
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto &p : positions) mean += p / positions.size();
    Eigen::Vector3d variance = Eigen::Vector3d::Zero();
    for (const auto &p : positions) variance += (p - mean).cwiseAbs2() / (positions.size() - 1);
    EXPECT_LT(1000 * variance.cwiseSqrt().maxCoeff(), 0.5) << "precision (worst axis) in mm";
}

TEST(ProjectiveIcp, ZBufferLetsTheNearestVisibleModelPointWin) {
    // A frame that is a wall at 1 m; the model has three points on the ray of pixel (320, 240).
    std::vector<uint16_t> wall(640 * 480, 1000);
    auto cloud = make_cloud();
    const amb_depth_image depth{wall.data(), 640, 480, 640};
    ASSERT_EQ(amb_cloud_from_depth(cloud, &depth), AMB_OK);
    const float x = 0.5f / 525.0f;  // pixel 320 is half a pixel right of cx = 319.5
    const std::vector<float> positions = {x * 1.2f, x * 1.2f, 1.2f,  // behind, facing the camera
                                          x * 0.9f, x * 0.9f, 0.9f,  // nearest, but facing away
                                          x, x, 1.0f};               // on the wall, facing the camera
    const std::vector<float> normals = {0, 0, -1, 0, 0, 1, 0, 0, -1};
    const amb_oriented_points model{positions.data(), normals.data(), 3};
    std::vector<float> nearest(amb_cloud_size(cloud));
    std::vector<int32_t> match(amb_cloud_size(cloud));
    const amb::ModelPose identity{Eigen::Matrix3f::Identity(), Eigen::Vector3f::Zero()};
    const int32_t visible = amb::associate_projectively(model, identity, *cloud.handle, nearest.data(), match.data(), nullptr);
    EXPECT_EQ(visible, 2);
    const int32_t j = amb_cloud_point_at_pixel(cloud)[240 * 640 + 320];
    ASSERT_GE(j, 0);
    EXPECT_EQ(match[j], 2);
    EXPECT_FLOAT_EQ(nearest[j], 1.0f);
    int matched = 0;
    for (int32_t m : match) matched += m >= 0;
    EXPECT_EQ(matched, 1);
}

TEST(ProjectiveIcp, AssociationEqualsABruteForceZBufferForEveryStride) {
    // The hand's model seen from a moved pose: each frame point's match must be the nearest model point that
    // faces the camera and rounds to its pixel, found here one model point at a time in double precision.
    TrackingScenario s;
    const Rendering r = s.scene.render(kinect_camera(), s.moved(pose({0, 1, 0}, 0.2, {0.01, 0, 0})));
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(s.cloud, &depth), AMB_OK);
    const Eigen::Isometry3d T = s.T_start;
    const amb::ModelPose pose{T.linear().cast<float>(), T.translation().cast<float>()};
    const amb_oriented_points model = s.model.view();
    const int32_t n = amb_cloud_size(s.cloud);
    for (int32_t stride : {1, 3}) {
        std::vector<float> nearest(n);
        std::vector<int32_t> match(n);
        amb::associate_projectively(model, pose, *s.cloud.handle, nearest.data(), match.data(), nullptr, stride);
        std::vector<double> best(n, INFINITY);
        std::vector<int32_t> expected(n, -1);
        for (int32_t i = 0; i < model.count; i += stride) {
            const Eigen::Vector3d p = T * Eigen::Map<const Eigen::Vector3f>(model.positions + 3 * i).cast<double>();
            const Eigen::Vector3d normal = T.linear() * Eigen::Map<const Eigen::Vector3f>(model.normals + 3 * i).cast<double>();
            if (normal.dot(-p) <= 0 || p.z() <= 0) continue;
            const double u = 525.0 * p.x() / p.z() + 319.5, v = 525.0 * p.y() / p.z() + 239.5;
            const int pu = int(std::floor(u + 0.5)), pv = int(std::floor(v + 0.5));
            if (pu < 0 || pv < 0 || pu >= 640 || pv >= 480) continue;
            const int32_t j = amb_cloud_point_at_pixel(s.cloud)[pv * 640 + pu];
            if (j >= 0 && p.z() < best[j]) best[j] = p.z(), expected[j] = i;
        }
        int differ = 0, matched = 0;
        for (int32_t j = 0; j < n; ++j) differ += match[j] != expected[j], matched += expected[j] >= 0;
        ASSERT_GT(matched, 4000 / stride);
        // Float against double may round a point lying on a pixel's edge to the other pixel: at most 0.1%.
        EXPECT_LE(differ, matched / 1000 + 1) << "stride " << stride;
    }
}

TEST(ProjectiveIcp, KeptMatchesAreReprojectedWhereTheModelNowProjects) {
    // After a small motion the matches are kept and only their projections move: they must land where the
    // pinhole model puts the matched model points at the new pose, computed here in double precision.
    TrackingScenario s;
    const Rendering r = s.scene.render(kinect_camera(), s.T_start);
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(s.cloud, &depth), AMB_OK);
    const amb_oriented_points model = s.model.view();
    const int32_t n = amb_cloud_size(s.cloud);
    std::vector<float> nearest(n), u(n), v(n);
    std::vector<int32_t> match(n);
    const amb::Projections projections{u.data(), v.data()};
    const Eigen::Isometry3d start = s.T_start;
    amb::associate_projectively(model, {start.linear().cast<float>(), start.translation().cast<float>()}, *s.cloud.handle,
                                nearest.data(), match.data(), &projections);
    const Eigen::Isometry3d moved = s.moved(pose({0, 1, 0}, 0.002, {0.0003, 0, 0}));
    amb::reproject_matches(model, {moved.linear().cast<float>(), moved.translation().cast<float>()}, *s.cloud.handle,
                           match.data(), projections);
    int32_t matched = 0;
    double worst_px = 0;
    for (int32_t j = 0; j < n; ++j) {
        if (match[j] < 0) continue;
        ++matched;
        const Eigen::Vector3d p = moved * Eigen::Map<const Eigen::Vector3f>(model.positions + 3 * match[j]).cast<double>();
        const double pu = 525.0 * p.x() / p.z() + 319.5, pv = 525.0 * p.y() / p.z() + 239.5;
        worst_px = std::max({worst_px, std::abs(u[j] - pu), std::abs(v[j] - pv)});
    }
    ASSERT_GT(matched, 4000);
    EXPECT_LT(worst_px, 1e-3);
}

TEST(ProjectiveIcp, TheCoarsePhaseEndsAtTheSameEstimate) {
    TrackingScenario s;
    const Eigen::Isometry3d truth = s.moved(pose({0.2, 1, 0}, 0.04, {0.006, -0.003, 0.004}));
    const Rendering r = s.scene.render(kinect_camera(), truth, 0.00137, 9);
    amb_icp_result fine, coarse;
    amb_icp_config all = hand_icp_config();
    all.coarse_stride = 1;
    s.icp = make_icp(all);
    ASSERT_EQ(s.align_with(r, s.T_start, fine), AMB_OK);
    s.icp = make_icp();  // coarse_stride 4
    ASSERT_EQ(s.align_with(r, s.T_start, coarse), AMB_OK);
    const Eigen::Isometry3d a = RowMajor(fine.T_cam_model).isometry(), b = RowMajor(coarse.T_cam_model).isometry();
    EXPECT_LT(1000 * translation_error_m(a, b), 0.05);
    EXPECT_LT(rotation_error_deg(a, b), 0.02);
    EXPECT_LT(1000 * translation_error_m(b, truth), 0.5);
}

TEST(ProjectiveIcp, RejectsAnOccluderByDistance) {
    TrackingScenario s;
    const Eigen::Isometry3d truth = s.moved(pose({0.3, 1, 0}, 0.04, {0.005, 0.0, 0.004}));
    Scene occluded = s.scene;
    // A ball 4 cm in front of the palm covers part of it.
    occluded.add(Sphere{{0.0, -0.02, -0.06}, 0.03});
    const Rendering r = occluded.render(kinect_camera(), truth);
    amb_icp_result result;
    ASSERT_EQ(s.align_with(r, s.T_start, result), AMB_OK);
    const Eigen::Isometry3d got = RowMajor(result.T_cam_model).isometry();
    EXPECT_LT(1000 * translation_error_m(got, truth), 0.5);
    // Accepting every pair lets the ball pull the estimate away (converged or not).
    amb_icp_config loose = hand_icp_config();
    loose.max_distance_m = 1.0;
    loose.max_normal_angle_rad = M_PI;
    s.icp = make_icp(loose);
    s.align_with(r, s.T_start, result);
    EXPECT_GT(1000 * translation_error_m(RowMajor(result.T_cam_model).isometry(), truth), 1.0);
}

TEST(ProjectiveIcp, TheFineGateStopsASurfaceThatStayedBehindFromPulling) {
    // The model holds a wrist beside the hand (as the hand's box may); the hand has turned by 17 degrees
    // about the wrist's end, the last 2 since the frame before, and the wrist stayed where it was.
    const Capsule wrist{{0.0, 0.075, 0.0}, {0.0, 0.14, 0.0}, 0.02};
    const Eigen::Vector3d pivot(0.0, 0.06, 0.0), axis(1.0, 0.4, 0.0);
    auto turn_about_pivot = [&](double angle_rad) {
        Eigen::Isometry3d motion = pose(axis, angle_rad, Eigen::Vector3d::Zero());
        motion.translation() = pivot - motion.linear() * pivot;
        return motion;
    };
    const Eigen::Isometry3d motion = turn_about_pivot(0.3), previous = turn_about_pivot(0.265);
    TrackingScenario s;
    Scene first = s.scene, after = s.scene;
    first.add(wrist);
    after.add(Capsule{motion.inverse() * wrist.a, motion.inverse() * wrist.b, wrist.radius});
    const Rendering first_view = first.render(kinect_camera(), s.T_start);
    const amb_depth_image first_depth = first_view.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(s.cloud, &first_depth), AMB_OK);
    s.model = model_from(s.cloud, s.T_start);
    const Eigen::Isometry3d truth = s.moved(motion);
    const Rendering r = after.render(kinect_camera(), truth);
    auto error_after = [&](double fine_max_distance_m, double &mm, double &deg) {
        amb_icp_config c = hand_icp_config();
        c.fine_max_distance_m = fine_max_distance_m;
        s.icp = make_icp(c);
        amb_icp_result result;
        ASSERT_EQ(s.align_with(r, s.moved(previous), result), AMB_OK);
        const Eigen::Isometry3d got = RowMajor(result.T_cam_model).isometry();
        mm = 1000 * translation_error_m(got, truth);
        deg = rotation_error_deg(got, truth);
    };
    double wide_mm, wide_deg, fine_mm, fine_deg;
    error_after(0.0, wide_mm, wide_deg);
    error_after(0.005, fine_mm, fine_deg);
    // With the 2 cm gate throughout, the wrist holds the hand back by about 2 degrees; with the 5 mm gate only
    // its part within 5 mm of where the model puts it (near the pivot) still pulls.
    EXPECT_GT(wide_deg, 1.5);
    EXPECT_LT(fine_deg, wide_deg / 4);
    EXPECT_LT(fine_mm, wide_mm / 1.5);
}

TEST(ProjectiveIcp, RejectsPairsWhoseNormalsDisagree) {
    // The hand, and a model of it whose palm (normals along the object's z axis) has normals tilted by
    // 60 degrees: with a 45-degree limit exactly those pairs are outliers.
    TrackingScenario s;
    Model tilted = s.model;
    const Eigen::Matrix3f tilt = Eigen::AngleAxisf(float(60 * M_PI / 180), Eigen::Vector3f::UnitX()).toRotationMatrix();
    int32_t flat = 0;
    for (std::size_t i = 0; i < tilted.normals.size(); i += 3) {
        Eigen::Map<Eigen::Vector3f> n(&tilted.normals[i]);
        if (std::abs(n.z()) < std::cos(10 * M_PI / 180)) continue;
        n = tilt * n;
        ++flat;
    }
    const int32_t curved = static_cast<int32_t>(tilted.positions.size() / 3) - flat;
    ASSERT_GT(flat, 2000);
    const Rendering r = s.scene.render(kinect_camera(), s.T_start);
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(s.cloud, &depth), AMB_OK);
    const amb_oriented_points view = tilted.view();
    amb_icp_result result;
    amb_icp_align(s.icp, &view, s.cloud, RowMajor(s.T_start).m, &result);  // 45 degrees
    EXPECT_GT(result.inliers, 0);
    EXPECT_LE(result.inliers, curved);
    amb_icp_config wide = hand_icp_config();
    wide.max_normal_angle_rad = 75 * M_PI / 180;
    s.icp = make_icp(wide);
    amb_icp_align(s.icp, &view, s.cloud, RowMajor(s.T_start).m, &result);
    EXPECT_GT(result.inliers, curved + flat / 2);
}

TEST(ProjectiveIcp, ReportsLostWhenTheObjectIsGoneAndNotConvergedAtTheIterationLimit) {
    TrackingScenario s;
    Scene wall;
    wall.add(Plane{{0, 0, 1}, 1.5});
    amb_icp_result result;
    EXPECT_EQ(s.align_with(wall.render(kinect_camera(), Eigen::Isometry3d::Identity()), s.T_start, result), AMB_E_LOST);
    EXPECT_EQ(result.lost, 1);
    EXPECT_NE(std::string(amb_icp_last_error(s.icp)).find("lost"), std::string::npos);
    EXPECT_LT(translation_error_m(RowMajor(result.T_cam_model).isometry(), s.T_start), 1e-12) << "lost keeps the guess";

    amb_icp_config one = hand_icp_config();
    one.max_iterations = 1;
    s.icp = make_icp(one);
    const Eigen::Isometry3d truth = s.moved(pose({0, 1, 0}, 0.05, {0.01, 0, 0}));
    EXPECT_EQ(s.align_with(s.scene.render(kinect_camera(), truth), s.T_start, result), AMB_E_NOT_CONVERGED);
    EXPECT_EQ(result.converged, 0);
    EXPECT_EQ(result.iterations, 1);
    // One step moved towards the truth.
    EXPECT_LT(translation_error_m(RowMajor(result.T_cam_model).isometry(), truth),
              0.9 * translation_error_m(s.T_start, truth));
}

TEST(ProjectiveIcp, RefusesBadConfigsAndArguments) {
    amb_icp_config c = hand_icp_config();
    char why[AMB_ERROR_TEXT_BYTES];
    c.min_inliers = 3;
    EXPECT_EQ(amb_icp_check_config(&c, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("min_inliers"), std::string::npos);
    c = hand_icp_config();
    c.max_normal_angle_rad = 4.0;
    EXPECT_EQ(amb_icp_check_config(&c, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("max_normal_angle_rad"), std::string::npos);
    EXPECT_EQ(amb_icp_bytes_required(&c), 0u);
    c = hand_icp_config();
    c.fine_max_distance_m = 0.03;  // wider than max_distance_m
    EXPECT_EQ(amb_icp_check_config(&c, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("fine_max_distance_m"), std::string::npos);

    TrackingScenario s;
    const double skewed[16] = {1, 0.2, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const amb_oriented_points m = s.model.view();
    amb_icp_result result;
    EXPECT_EQ(amb_icp_align(s.icp, &m, s.cloud, skewed, &result), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_icp_last_error(s.icp)).find("rigid"), std::string::npos);
    amb_icp_config small = hand_icp_config();
    small.max_points = 100;
    auto icp = make_icp(small);
    EXPECT_EQ(amb_icp_align(icp, &m, s.cloud, RowMajor(s.T_start).m, &result), AMB_E_CAPACITY);
}

TEST(ProjectiveIcp, MakesNoAllocationAcrossHundredsOfFrames) {
    TrackingScenario s;
    const Rendering a = s.scene.render(kinect_camera(), s.moved(pose({0, 1, 0}, 0.02, {0.003, 0, 0})));
    const Rendering b = s.scene.render(kinect_camera(), s.moved(pose({1, 0, 0}, -0.02, {0, 0.003, 0})));
    const amb_oriented_points m = s.model.view();
    const amb_depth_image depth[2] = {a.depth_view(), b.depth_view()};
    CountAllocations scope;
    for (int frame = 0; frame < 300; ++frame) {
        ASSERT_EQ(amb_cloud_from_depth(s.cloud, &depth[frame % 2]), AMB_OK);
        amb_icp_result result;
        ASSERT_EQ(amb_icp_align(s.icp, &m, s.cloud, RowMajor(s.T_start).m, &result), AMB_OK);
    }
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
