// Sec. 4.2.3 normals: the weighted average of the four neighbouring polygons of the depth map, against the
// analytic normals of rendered planes and spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "amb/amb.h"
#include "synthetic_depth.hpp"

namespace {

using amb::test::kinect_camera;
using amb::test::pose;

struct Cloud {
    Cloud(double step_m, int erosion_px, int smoothing_px = 0) {
        amb_cloud_config c{};
        c.max_points = 640 * 480;
        c.camera = kinect_camera();
        c.min_depth_m = 0.4;
        c.max_depth_m = 4.0;
        c.max_depth_step_m = step_m;
        c.erosion_radius_px = erosion_px;
        c.normal_smoothing_px = smoothing_px;
        const std::size_t bytes = amb_cloud_bytes_required(&c);
        memory = std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT);
        status = amb_cloud_init(memory, bytes, &c, &cloud);
    }
    ~Cloud() { std::free(memory); }
    void *memory = nullptr;
    amb_cloud *cloud = nullptr;
    int status = AMB_E_STATE;
};

// Angles (degrees) between the cloud's normals and the true ones, and the mean normal's error.
struct NormalErrors {
    std::vector<double> degrees;
    double median() { std::sort(degrees.begin(), degrees.end()); return degrees[degrees.size() / 2]; }
    double quantile(double q) { std::sort(degrees.begin(), degrees.end()); return degrees[std::size_t(q * (degrees.size() - 1))]; }
};

NormalErrors normal_errors(const amb_cloud *cloud, const amb::test::Rendering &r) {
    NormalErrors e;
    const int32_t n = amb_cloud_size(cloud);
    for (int32_t i = 0; i < n; ++i) {
        const Eigen::Vector3f got = Eigen::Map<const Eigen::Vector3f>(amb_cloud_normals(cloud) + 3 * i);
        const Eigen::Vector3d truth = r.normals[amb_cloud_pixels(cloud)[i]];
        e.degrees.push_back(std::acos(std::clamp(got.cast<double>().dot(truth), -1.0, 1.0)) * 180.0 / M_PI);
    }
    return e;
}

// Rounding depth to 1 mm tilts each normal by about atan(0.4 mm / baseline), where the baseline is the
// two-pixel spacing (4 mm at 1 m, 11 mm at 3 m); far scenes keep that small enough to see the geometry.
TEST(CloudNormals, ATiltedPlaneGetsItsNormalThroughMillimetreRounding) {
    amb::test::Scene scene;
    const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, -1.0).normalized();
    scene.add(amb::test::Plane{n, n.dot(Eigen::Vector3d(0, 0, 3.0))});
    const amb::test::Rendering r = scene.render(kinect_camera(), Eigen::Isometry3d::Identity());
    Cloud c(0.02, 1);
    ASSERT_EQ(c.status, AMB_OK);
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(c.cloud, &depth), AMB_OK);
    ASSERT_GT(amb_cloud_size(c.cloud), 250000);
    // The mean of the normals (the rounding errors cancel) and each normal.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int32_t i = 0; i < amb_cloud_size(c.cloud); ++i)
        mean += Eigen::Map<const Eigen::Vector3f>(amb_cloud_normals(c.cloud) + 3 * i).cast<double>();
    EXPECT_LT(std::acos(std::min(1.0, mean.normalized().dot(n))) * 180 / M_PI, 0.2);
    NormalErrors e = normal_errors(c.cloud, r);
    EXPECT_LT(e.median(), 3.0);
    EXPECT_LT(e.quantile(0.99), 12.0);
}

TEST(CloudNormals, ASphereGetsItsRadialNormalsAndEveryNormalFacesTheCamera) {
    amb::test::Scene scene;
    scene.add(amb::test::Sphere{{0.05, -0.03, 3.0}, 0.5});
    const amb::test::Rendering r = scene.render(kinect_camera(), Eigen::Isometry3d::Identity());
    Cloud c(0.02, 1);
    ASSERT_EQ(c.status, AMB_OK);
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(c.cloud, &depth), AMB_OK);
    ASSERT_GT(amb_cloud_size(c.cloud), 20000);
    for (int32_t i = 0; i < amb_cloud_size(c.cloud); ++i) {
        const Eigen::Vector3f p = Eigen::Map<const Eigen::Vector3f>(amb_cloud_points(c.cloud) + 3 * i);
        const Eigen::Vector3f normal = Eigen::Map<const Eigen::Vector3f>(amb_cloud_normals(c.cloud) + 3 * i);
        ASSERT_NEAR(normal.norm(), 1.0f, 1e-5f);
        ASSERT_LT(normal.dot(p), 0.0f);
    }
    NormalErrors e = normal_errors(c.cloud, r);
    EXPECT_LT(e.median(), 3.0);
    EXPECT_LT(e.quantile(0.95), 10.0);
}

TEST(CloudNormals, PolygonsAcrossADiscontinuityAreNotUsed) {
    // A box in front of a wall: without erosion its edge pixels keep the normals of their own surface
    // because the polygons reaching over the 30 cm step are left out.
    amb::test::Scene scene;
    scene.add(amb::test::OrientedBox{Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.7)), {0.1, 0.1, 0.05}});
    scene.add(amb::test::Plane{{0, 0, 1}, 1.0});
    const amb::test::Rendering r = scene.render(kinect_camera(), Eigen::Isometry3d::Identity());
    Cloud joined(0.0, 0), split(0.02, 0);
    ASSERT_EQ(joined.status, AMB_OK);
    ASSERT_EQ(split.status, AMB_OK);
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(joined.cloud, &depth), AMB_OK);
    ASSERT_EQ(amb_cloud_from_depth(split.cloud, &depth), AMB_OK);
    // With steps detected, the edge pixels are themselves at a discontinuity and dropped (radius 0 keeps
    // only pixels free of discontinuities); what is left has the surface's own normal.
    NormalErrors e_split = normal_errors(split.cloud, r), e_joined = normal_errors(joined.cloud, r);
    EXPECT_LT(e_split.quantile(1.0), 1.0);
    EXPECT_GT(e_joined.quantile(1.0), 30.0) << "joining across the step must bend the edge normals";
    EXPECT_LT(amb_cloud_size(split.cloud), amb_cloud_size(joined.cloud));
}

TEST(CloudNormals, SmoothingTheDepthFirstSteadiesNormalsUnderKinectNoise) {
    // A sphere the size of a fist at 0.7 m with the Kinect's noise there (sigma 1.37 mm): the thesis's
    // normals of the raw depth against the same polygons over depth averaged on 5 x 5 pixels.
    amb::test::Scene scene;
    scene.add(amb::test::Sphere{{0.0, 0.0, 0.75}, 0.05});
    const amb::test::Rendering r = scene.render(kinect_camera(), Eigen::Isometry3d::Identity(), 0.00137, 4);
    Cloud raw(0.02, 2), smoothed(0.02, 2, 2);
    ASSERT_EQ(raw.status, AMB_OK);
    ASSERT_EQ(smoothed.status, AMB_OK);
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(raw.cloud, &depth), AMB_OK);
    ASSERT_EQ(amb_cloud_from_depth(smoothed.cloud, &depth), AMB_OK);
    ASSERT_EQ(amb_cloud_size(raw.cloud), amb_cloud_size(smoothed.cloud)) << "smoothing changes no point";
    for (int32_t i = 0; i < 3 * amb_cloud_size(raw.cloud); ++i)
        ASSERT_EQ(amb_cloud_points(raw.cloud)[i], amb_cloud_points(smoothed.cloud)[i]);
    NormalErrors e_raw = normal_errors(raw.cloud, r), e_smoothed = normal_errors(smoothed.cloud, r);
    EXPECT_GT(e_raw.median(), 20.0) << "the noise this test is about";
    EXPECT_LT(e_smoothed.median(), 8.0);
    EXPECT_LT(e_smoothed.median(), 0.3 * e_raw.median());
}

TEST(CloudNormals, SmoothingRadiusIsBoundedByTheErosion) {
    amb_cloud_config c{};
    c.max_points = 10;
    c.camera = kinect_camera();
    c.min_depth_m = 0.4;
    c.max_depth_m = 4.0;
    c.erosion_radius_px = 1;
    c.normal_smoothing_px = 3;
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_cloud_check_config(&c, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("normal_smoothing_px 3"), std::string::npos);
    c.normal_smoothing_px = 2;
    EXPECT_EQ(amb_cloud_check_config(&c, why, sizeof why), AMB_OK);
}

TEST(CloudNormals, AnIsolatedReadingHasNoNormal) {
    std::vector<uint16_t> depth(640 * 480, 0);
    depth[100 * 640 + 100] = 1000;
    depth[200 * 640 + 200] = 1000;  // and a pair joined along one edge only: still no polygon
    depth[200 * 640 + 201] = 1000;
    Cloud c(0.02, 0);
    ASSERT_EQ(c.status, AMB_OK);
    const amb_depth_image image{depth.data(), 640, 480, 640};
    ASSERT_EQ(amb_cloud_from_depth(c.cloud, &image), AMB_OK);
    ASSERT_EQ(amb_cloud_size(c.cloud), 3);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(amb_cloud_normals(c.cloud)[i], 0.0f);
}

}  // namespace
