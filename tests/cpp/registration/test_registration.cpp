// firmware_host/registration: kd-tree ICP (Eq. 5.2 and point-to-plane) against known motions of sampled
// surfaces, and PLY files (reading clouds in every encoding, surfel models written atomically).
#include <gtest/gtest.h>

#include <filesystem>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "kdtree_icp.hpp"
#include "point_cloud_ply.hpp"
#include "synthetic_depth.hpp"

namespace {

using amb::host::IcpMethod;
using amb::host::KdTreeIcp;
using amb::host::KdTreeIcpOptions;
using amb::host::PointCloud;
using amb::host::RegistrationResult;

// The hand-like object's surface as seen from a camera at T_cam_object: the true hit points, in the
// object's frame (an unorganised cloud; every second pixel).
PointCloud surface_seen_from(const Eigen::Isometry3d &T_cam_object) {
    const amb::test::Rendering r = amb::test::hand_like_object().render(amb::test::kinect_camera(), T_cam_object);
    PointCloud cloud;
    const Eigen::Isometry3d T_object_cam = T_cam_object.inverse();
    for (std::size_t i = 0; i < r.points.size(); i += 2) {
        if (r.primitive[i] < 0) continue;
        const Eigen::Vector3d p = T_object_cam * r.points[i];
        cloud.points.insert(cloud.points.end(), {float(p.x()), float(p.y()), float(p.z())});
    }
    return cloud;
}

PointCloud moved(const PointCloud &cloud, const Eigen::Isometry3d &T) {
    PointCloud out = cloud;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        Eigen::Vector3f::Map(&out.points[3 * i]) = (T * Eigen::Map<const Eigen::Vector3f>(&cloud.points[3 * i]).cast<double>()).cast<float>();
    return out;
}

double rotation_error_deg(const Eigen::Matrix4d &a, const Eigen::Isometry3d &b) {
    return Eigen::AngleAxisd(Eigen::Matrix3d(a.topLeftCorner<3, 3>().transpose() * b.linear())).angle() * 180 / M_PI;
}

TEST(KdTreeIcp, RecoversAKnownMotionBetweenTwoViewsOfASurfaceWithItsDefaults) {
    // Two views 30 degrees apart sample the surface differently and overlap in part: where they do not,
    // near pairs are wrong, which the coarse-to-fine gates and the weights are for.
    const PointCloud target = surface_seen_from(amb::test::pose({1, 0, 0}, 0.3, {0, 0, 0.7}));
    const PointCloud view = surface_seen_from(amb::test::pose({0.2, 1, 0}, 0.5, {0, 0, 0.7}));
    const Eigen::Isometry3d truth = amb::test::pose({0.3, 0.2, 1}, 0.4, {0.05, -0.02, 0.03});
    const PointCloud source = moved(view, truth.inverse());  // truth maps source into the target frame
    const Eigen::Isometry3d start = truth * amb::test::pose({1, -1, 0.5}, 3 * M_PI / 180, {0.004, 0.003, -0.002});
    for (IcpMethod method : {IcpMethod::point_to_plane, IcpMethod::point_to_point}) {
        KdTreeIcpOptions options;
        options.method = method;
        // Point-to-point pairs points, not surfaces, and slides along them slowly: it is given more
        // iterations, and gates from 1 cm to 2 mm, below its defaults' last (2 spacings, 2.7 mm here).
        if (method == IcpMethod::point_to_point) options.max_iterations = 200, options.max_distance_m = 0.01, options.min_distance_m = 0.002, options.loss = amb::host::RobustLoss::none;
        KdTreeIcp icp(options);
        ASSERT_TRUE(icp.set_target(target)) << "method " << int(method);
        RegistrationResult result;
        ASSERT_TRUE(icp.align(source, start.matrix(), result));
        EXPECT_TRUE(result.converged);
        EXPECT_GT(result.inlier_fraction, 0.5);
        const bool plane = method == IcpMethod::point_to_plane;
        EXPECT_LT(rotation_error_deg(result.T_target_source, truth), plane ? 0.05 : 0.3) << "method " << int(method);
        // Point-to-point pairs points, not surfaces: it is biased by the samples' spacing (about 2.6 mm here).
        EXPECT_LT((result.T_target_source.topRightCorner<3, 1>() - truth.translation()).norm(), plane ? 1e-4 : 1e-3);
    }
}

PointCloud grid_plane(float spacing_m, int side) {
    PointCloud plane;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j) plane.points.insert(plane.points.end(), {spacing_m * i, spacing_m * j, 0.5f});
    return plane;
}

TEST(KdTreeIcp, GatesHalveFromTheTargetsOwnPointSpacingOrFromTheGatesGiven) {
    // A plane leaves point-to-plane's motion along it free, so point-to-point registers these.
    const PointCloud target = grid_plane(0.005f, 40);
    RegistrationResult result;
    KdTreeIcpOptions options;
    options.method = IcpMethod::point_to_point;
    KdTreeIcp icp(options);
    ASSERT_TRUE(icp.set_target(target));
    EXPECT_NEAR(icp.target_point_spacing_m(), 0.005, 1e-6);
    ASSERT_TRUE(icp.align(target, Eigen::Matrix4d::Identity(), result));
    ASSERT_EQ(result.gates_m.size(), 5u);  // 32, 16, 8, 4 and 2 spacings
    for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(result.gates_m[k], 0.16 / double(1 << k), 1e-6);
    KdTreeIcpOptions given = options;
    given.max_distance_m = 0.1;
    given.min_distance_m = 0.03;
    KdTreeIcp between(given);
    ASSERT_TRUE(between.set_target(target));
    ASSERT_TRUE(between.align(target, Eigen::Matrix4d::Identity(), result));
    EXPECT_EQ(result.gates_m, (std::vector<double>{0.1, 0.05, 0.03}));
}

TEST(KdTreeIcp, PointsThatAreNotFiniteAreLeftOutAndCounted) {
    PointCloud target = grid_plane(0.005f, 40), source = moved(target, amb::test::pose({0, 0, 1}, 0.0, {0, 0, 0.002}));
    const float nan = std::nanf("");
    target.points[3 * 7] = nan;
    target.points[3 * 9 + 2] = HUGE_VALF;
    for (std::size_t i = 0; i < source.size(); i += 10) source.points[3 * i + 1] = nan;
    KdTreeIcpOptions options;
    options.method = IcpMethod::point_to_point;  // a plane leaves point-to-plane's motion along it free
    KdTreeIcp icp(options);
    ASSERT_TRUE(icp.set_target(target));
    EXPECT_EQ(icp.target_points_invalid(), 2u);
    RegistrationResult result;
    ASSERT_TRUE(icp.align(source, Eigen::Matrix4d::Identity(), result));
    EXPECT_EQ(result.source_points_invalid, 160u);
    EXPECT_EQ(result.source_points_used, 1440u);
    EXPECT_NEAR(result.T_target_source(2, 3), -0.002, 1e-6);
    EXPECT_TRUE(result.T_target_source.allFinite());
}

TEST(KdTreeIcp, TukeyWeightsHoldWhereAQuarterOfTheSourceIsALayerJustOffTheSurface) {
    // The source is the target's view moved, plus a quarter as many points again lying 1.2 to 1.8 point
    // spacings off the surface along its normal (a sleeve or a strap over the object): inside the last
    // gate (2 spacings), so only the weights can keep them from pulling the estimate off the surface.
    const PointCloud target = surface_seen_from(amb::test::pose({1, 0, 0}, 0.3, {0, 0, 0.7}));
    KdTreeIcp normals(KdTreeIcpOptions{});
    ASSERT_TRUE(normals.set_target(target));
    const double spacing = normals.target_point_spacing_m();
    const Eigen::Vector3d towards_camera = Eigen::Vector3d(0, 0, -0.7);
    PointCloud layered = target;
    std::mt19937 random(5);
    std::uniform_real_distribution<double> offset(1.2 * spacing, 1.8 * spacing);
    for (std::size_t i = 0; i < target.size(); i += 4) {
        const Eigen::Vector3f p = Eigen::Map<const Eigen::Vector3f>(&target.points[3 * i]);
        Eigen::Vector3f n = Eigen::Map<const Eigen::Vector3f>(&normals.target_normals()[3 * i]);
        if (n.cast<double>().dot(towards_camera - p.cast<double>()) < 0) n = -n;  // the side the camera saw
        const Eigen::Vector3f q = p + float(offset(random)) * n;
        layered.points.insert(layered.points.end(), {q.x(), q.y(), q.z()});
    }
    const Eigen::Isometry3d truth = amb::test::pose({0.3, 0.2, 1}, 0.1, {0.01, -0.005, 0.004});
    const PointCloud source = moved(layered, truth.inverse());
    double error_mm[2];
    for (const auto loss : {amb::host::RobustLoss::tukey, amb::host::RobustLoss::none}) {
        KdTreeIcpOptions options;
        options.loss = loss;
        KdTreeIcp icp(options);
        ASSERT_TRUE(icp.set_target(target));
        RegistrationResult result;
        ASSERT_TRUE(icp.align(source, Eigen::Matrix4d::Identity(), result));
        error_mm[int(loss)] = 1000 * (result.T_target_source.topRightCorner<3, 1>() - truth.translation()).norm();
    }
    const double tukey = error_mm[int(amb::host::RobustLoss::tukey)], plain = error_mm[int(amb::host::RobustLoss::none)];
    EXPECT_LT(tukey, 0.25 * 1000 * spacing) << "plain least squares: " << plain << " mm";
    EXPECT_LT(tukey, plain / 2) << "the weights are what holds it";
}

TEST(KdTreeIcp, OptionsOutOfRangeAreRefused) {
    const PointCloud target = grid_plane(0.005f, 10);
    for (const auto change : std::initializer_list<void (*)(KdTreeIcpOptions &)>{
             [](KdTreeIcpOptions &o) { o.max_distance_m = -1; }, [](KdTreeIcpOptions &o) { o.fine_gate_spacings = 0; },
             [](KdTreeIcpOptions &o) { o.max_iterations = 0; }, [](KdTreeIcpOptions &o) { o.min_distance_m = std::nan(""); }}) {
        KdTreeIcpOptions options;
        change(options);
        EXPECT_EQ(KdTreeIcp(options).set_target(target).code(), amb::host::Status::Code::invalid_argument);
    }
    PointCloud same;
    for (int i = 0; i < 10; ++i) same.points.insert(same.points.end(), {0.1f, 0.2f, 0.3f});
    const amb::host::Status coincide = KdTreeIcp(KdTreeIcpOptions{}).set_target(same);
    EXPECT_NE(coincide.message().find("coincide"), std::string::npos) << coincide.message();
}

TEST(KdTreeIcp, EstimatesTargetNormalsFromNeighbours) {
    // A plane z = 0.5 sampled on a grid: every estimated normal is +-z.
    PointCloud plane;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) plane.points.insert(plane.points.end(), {0.005f * i, 0.005f * j, 0.5f});
    KdTreeIcp icp(KdTreeIcpOptions{});
    ASSERT_TRUE(icp.set_target(plane));
    ASSERT_EQ(icp.target_normals().size(), plane.points.size());
    for (std::size_t i = 0; i < plane.size(); ++i) ASSERT_NEAR(std::abs(icp.target_normals()[3 * i + 2]), 1.0f, 1e-4f);
}

TEST(KdTreeIcp, RefusesTooFewPointsAndNonRigidStarts) {
    KdTreeIcp icp(KdTreeIcpOptions{});
    PointCloud few;
    few.points = {0, 0, 0, 1, 0, 0};
    EXPECT_EQ(icp.set_target(few).code(), amb::host::Status::Code::invalid_argument);
    const PointCloud target = surface_seen_from(amb::test::pose({1, 0, 0}, 0.3, {0, 0, 0.7}));
    ASSERT_TRUE(icp.set_target(target));
    RegistrationResult result;
    Eigen::Matrix4d skewed = Eigen::Matrix4d::Identity();
    skewed(0, 1) = 0.5;
    const amb::host::Status status = icp.align(target, skewed, result);
    EXPECT_EQ(status.code(), amb::host::Status::Code::invalid_argument);
    EXPECT_NE(status.message().find("not rigid"), std::string::npos);
}

class PlyFiles : public ::testing::Test {
protected:
    void SetUp() override {
        char pattern[] = "/tmp/amb_ply_XXXXXX";
        ASSERT_NE(::mkdtemp(pattern), nullptr);
        folder_ = pattern;
    }
    void TearDown() override { std::system(("rm -rf '" + folder_ + "'").c_str()); }
    std::string path(const std::string &name) const { return folder_ + "/" + name; }
    void write(const std::string &name, const std::string &bytes) const {
        std::ofstream(path(name), std::ios::binary) << bytes;
    }
    std::string folder_;
};

TEST_F(PlyFiles, ReadsCloudsInAsciiAndBothBinaryOrdersAndSkipsOtherElements) {
    const std::string header_tail =
        "element vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty uchar flag\n"
        "property float nx\nproperty float ny\nproperty float nz\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n";
    write("ascii.ply", "ply\r\nformat ascii 1.0\ncomment two points\n" + header_tail +
                           "1 2 3 7 0 0 1\n4.5 5 6 7 0 1 0\n3 0 1 1\n");
    auto binary = [&](bool little) {
        std::string bytes = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") + " 1.0\n" + header_tail;
        auto put_float = [&](float f) {
            char b[4];
            std::memcpy(b, &f, 4);
            if (!little) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
            bytes.append(b, 4);
        };
        const float rows[2][6] = {{1, 2, 3, 0, 0, 1}, {4.5f, 5, 6, 0, 1, 0}};
        for (const auto &row : rows) {
            for (int k = 0; k < 3; ++k) put_float(row[k]);
            bytes.push_back(char(7));
            for (int k = 3; k < 6; ++k) put_float(row[k]);
        }
        bytes.push_back(char(0));  // an empty face list
        return bytes;
    };
    write("little.ply", binary(true));
    write("big.ply", binary(false));
    for (const char *name : {"ascii.ply", "little.ply", "big.ply"}) {
        PointCloud cloud;
        ASSERT_TRUE(amb::host::read_point_cloud_ply(path(name), cloud)) << name;
        EXPECT_EQ(cloud.points, (std::vector<float>{1, 2, 3, 4.5f, 5, 6})) << name;
        EXPECT_EQ(cloud.normals, (std::vector<float>{0, 0, 1, 0, 1, 0})) << name;
    }
}

TEST_F(PlyFiles, BadFilesAreRefusedWithTheFileAndTheFault) {
    write("not.ply", "hello\n");
    write("noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float a\nend_header\n1\n");
    write("short.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
    PointCloud cloud;
    const auto expect = [&](const std::string &name, const char *what) {
        const amb::host::Status s = amb::host::read_point_cloud_ply(path(name), cloud);
        EXPECT_FALSE(s);
        EXPECT_NE(s.message().find(name), std::string::npos) << s.message();
        EXPECT_NE(s.message().find(what), std::string::npos) << s.message();
    };
    expect("not.ply", "not a PLY file");
    expect("noxyz.ply", "no x, y and z");
    expect("short.ply", "ends early");
    EXPECT_EQ(amb::host::read_point_cloud_ply(path("missing.ply"), cloud).code(), amb::host::Status::Code::io_error);
}

TEST_F(PlyFiles, CountsThatCannotBeReadAreRefusedAtOnce) {
    const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
    // A binary element of 2^64 - 1 rows and no properties: walked, it would spin for ever.
    write("empty_rows.ply", "ply\nformat binary_little_endian 1.0\nelement junk 18446744073709551615\n"
                            "element vertex 0\n" + xyz + "end_header\n");
    write("too_many.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n" + xyz + "end_header\n" +
                          std::string(24, '\0'));
    write("negative.ply", "ply\nformat ascii 1.0\nelement vertex -1\n" + xyz + "end_header\n");
    write("negative_list.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                               "property list int float extra\nend_header\n1 2 3 -1\n");
    PointCloud cloud;
    const auto refused = [&](const std::string &name) {
        const amb::host::Status s = amb::host::read_point_cloud_ply(path(name), cloud);
        EXPECT_FALSE(s) << name;
        return s.message();
    };
    EXPECT_NE(refused("empty_rows.ply").find("element 'junk' has rows but no properties"), std::string::npos);
    EXPECT_NE(refused("too_many.ply").find("more than the file's bytes hold"), std::string::npos);
    EXPECT_NE(refused("negative.ply").find("bad element line"), std::string::npos);
    EXPECT_NE(refused("negative_list.ply").find("bad list length"), std::string::npos);
}

TEST_F(PlyFiles, VerticesWithoutAFinitePositionAreDroppedAndSurfelsRefused) {
    // Binary rows of floats, as scanners write them, with NaN and infinity where there was no return.
    auto floats = [](std::initializer_list<float> values) {
        std::string bytes;
        for (float f : values) bytes.append(reinterpret_cast<const char *>(&f), 4);
        return bytes;
    };
    const float nan = std::nanf(""), inf = HUGE_VALF;
    const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
    write("holes.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz + "end_header\n" +
                       floats({1, 2, 3, nan, 0, 0, 4, 5, inf}));
    PointCloud cloud;
    ASSERT_TRUE(amb::host::read_point_cloud_ply(path("holes.ply"), cloud));
    EXPECT_EQ(cloud.points, (std::vector<float>{1, 2, 3}));
    write("bad_surfel.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2\n" + xyz +
                            "property float nx\nproperty float ny\nproperty float nz\nproperty float radius\nend_header\n" +
                            floats({0, 0, 1, 0, 0, -1, 0.001f, 0, 0, 1, 0, 0, -1, nan}));
    amb::host::SurfelModelData model;
    const amb::host::Status s = amb::host::read_surfel_ply(path("bad_surfel.ply"), model);
    EXPECT_NE(s.message().find("surfel 1 has a position, normal or radius that is not finite"), std::string::npos)
        << s.message();
}

TEST_F(PlyFiles, SurfelsOfColoursOrCountsNoByteOrIntHoldsAreRefusedAndBytesInMemoryRead) {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                             "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                             "property float radius\nproperty float red\nproperty float green\nproperty float blue\n"
                             "property double confidence\nend_header\n";
    amb::host::SurfelModelData model;
    auto refusal = [&](const std::string &row) {
        const amb::host::Status s = amb::host::parse_surfel_ply(head + row, "model.ply", model);
        return s ? std::string() : s.message();
    };
    EXPECT_EQ(refusal("0 0 0.5 0 0 -1 0.002 200 100 50 3\n"), "");
    ASSERT_EQ(model.size(), 1u);
    EXPECT_EQ(model.colours, (std::vector<std::uint8_t>{200, 100, 50}));
    EXPECT_EQ(model.confirmations, (std::vector<std::int32_t>{3}));
    EXPECT_NE(refusal("0 0 0.5 0 0 -1 0.002 300 100 50 3\n").find("model.ply: surfel 0 has a colour outside 0..255"),
              std::string::npos);
    EXPECT_NE(refusal("0 0 0.5 0 0 -1 0.002 2.5 100 50 3\n").find("colour outside 0..255"), std::string::npos);
    EXPECT_NE(refusal("0 0 0.5 0 0 -1 0.002 1 1 1 1e300\n").find("confidence that is not a count"), std::string::npos);
    EXPECT_NE(refusal("0 0 0.5 0 0 -1 1e300 1 1 1 1\n").find("not finite"), std::string::npos)
        << "a radius beyond a float's range";
    EXPECT_EQ(model.size(), 0u) << "nothing of a refused model is kept";
    PointCloud cloud;
    ASSERT_TRUE(amb::host::parse_point_cloud_ply(
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\nend_header\n"
        "1 2 3\n1e300 0 0\n", "cloud.ply", cloud));
    EXPECT_EQ(cloud.points, (std::vector<float>{1, 2, 3})) << "a point beyond a float's range is dropped";
}

TEST_F(PlyFiles, SurfelModelsRoundTripAndAreReplacedAtomically) {
    amb::host::SurfelModelData model;
    std::mt19937 random(3);
    std::uniform_real_distribution<float> unit(-1, 1);
    for (int i = 0; i < 500; ++i) {
        Eigen::Vector3f n(unit(random), unit(random), unit(random));
        n.normalize();
        model.positions.insert(model.positions.end(), {unit(random), unit(random), 1 + unit(random)});
        model.normals.insert(model.normals.end(), {n.x(), n.y(), n.z()});
        model.radii.push_back(0.001f * (1 + i % 3));
        model.colours.insert(model.colours.end(), {uint8_t(i), uint8_t(2 * i), uint8_t(255 - i % 256)});
        model.confirmations.push_back(1 + i % 7);
    }
    const std::string file = path("hand.ply");
    ASSERT_TRUE(amb::host::write_surfel_ply(file, model));
    amb::host::SurfelModelData back;
    ASSERT_TRUE(amb::host::read_surfel_ply(file, back));
    EXPECT_EQ(back.positions, model.positions);
    EXPECT_EQ(back.normals, model.normals);
    EXPECT_EQ(back.radii, model.radii);
    EXPECT_EQ(back.colours, model.colours);
    EXPECT_EQ(back.confirmations, model.confirmations);
    for (const auto &entry : std::filesystem::directory_iterator(folder_))
        EXPECT_EQ(entry.path().string(), file) << "no temporary file is left";
    // A write that cannot complete leaves the old model in place: here the folder refuses new files.
    ASSERT_EQ(::chmod(folder_.c_str(), 0500), 0);
    model.radii[0] = 0.5f;
    const amb::host::Status refused = amb::host::write_surfel_ply(file, model);
    ::chmod(folder_.c_str(), 0700);
    if (::geteuid() != 0) {  // root may write anywhere
        EXPECT_EQ(refused.code(), amb::host::Status::Code::io_error);
        ASSERT_TRUE(amb::host::read_surfel_ply(file, back));
        EXPECT_EQ(back.radii[0], 0.001f);
    }
    model.colours.pop_back();
    EXPECT_EQ(amb::host::write_surfel_ply(file, model).code(), amb::host::Status::Code::invalid_argument);
}

}  // namespace
