// The box model (Sec. 6.4.1): outlines and hinges are checked, faces form a tree and turn about their
// hinges as the true geometry does.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "box_components.hpp"

namespace {

using namespace amb::test;

std::string error_of(const Model &m) { return amb_box_model_last_error(m); }

TEST(BoxModel, CentresTheOutlineAndPointsItsNormalsOutwards) {
    Model model = make_model();
    // A clockwise square of side 0.1 m at (1, 2), a point at each corner and one in each side's middle.
    const std::vector<double> square = {1.0, 2.1, 1.05, 2.1, 1.1, 2.1, 1.1, 2.05, 1.1, 2.0, 1.05, 2.0, 1.0, 2.0, 1.0, 2.05};
    double centre[2];
    ASSERT_EQ(amb_box_model_set_outline(model, square.data(), 8, centre), AMB_OK) << error_of(model);
    EXPECT_NEAR(centre[0], 1.05, 1e-12);
    EXPECT_NEAR(centre[1], 2.05, 1e-12);
    const double *p = amb_box_model_edge_points(model), *n = amb_box_model_edge_normals(model);
    for (int i = 0; i < 8; ++i) {
        EXPECT_NEAR(p[2 * i], square[2 * i] - 1.05, 1e-12);
        // Outwards: the normal points away from the centre, and is unit.
        EXPECT_GT(n[2 * i] * p[2 * i] + n[2 * i + 1] * p[2 * i + 1], 0.0) << i;
        EXPECT_NEAR(std::hypot(n[2 * i], n[2 * i + 1]), 1.0, 1e-12);
    }
    // The middle of the top side (index 1) points straight up, the corner (index 2) diagonally.
    EXPECT_NEAR(n[2], 0.0, 1e-12);
    EXPECT_NEAR(n[3], 1.0, 1e-12);
    EXPECT_NEAR(n[4], std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(n[5], std::sqrt(0.5), 1e-12);
    EXPECT_GT(amb_box_model_interior_sample_count(model), 250);
    EXPECT_LE(amb_box_model_interior_sample_count(model), model_config().max_interior_samples);
}

TEST(BoxModel, RefusesOutlinesThatAreNotClockwiseSimplePolygons) {
    Model model = make_model();
    const std::vector<double> anticlockwise = {0, 0, 1, 0, 1, 1, 0, 1};
    EXPECT_EQ(amb_box_model_set_outline(model, anticlockwise.data(), 4, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(error_of(model).find("counter-clockwise"), std::string::npos);
    // Clockwise overall, but the edge out to (3, 1) crosses the right side.
    const std::vector<double> crossing = {0, 2, 2, 2, 2, 0, 0, 0, 3, 1};
    EXPECT_EQ(amb_box_model_set_outline(model, crossing.data(), 5, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(error_of(model).find("crosses itself"), std::string::npos);
    const std::vector<double> repeated = {0, 1, 1, 1, 1, 1, 1, 0, 0, 0};
    EXPECT_EQ(amb_box_model_set_outline(model, repeated.data(), 5, nullptr), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(error_of(model).find("coincide"), std::string::npos);
}

TEST(BoxModel, TooManyEdgePointsIsACapacityErrorThatKeepsTheModel) {
    amb_box_model_config config = model_config();
    config.max_edge_points = 300;
    Model model = make_model(config);
    const FlapBox box = flap_box();  // 400 points
    const std::vector<double> square = {0, 1, 1, 1, 1, 0, 0, 0};
    ASSERT_EQ(amb_box_model_set_outline(model, square.data(), 4, nullptr), AMB_OK);
    EXPECT_EQ(amb_box_model_set_outline(model, box.outline.data(), 400, nullptr), AMB_E_CAPACITY);
    EXPECT_NE(error_of(model).find("max_edge_points 300"), std::string::npos);
    EXPECT_EQ(amb_box_model_edge_point_count(model), 4);
    EXPECT_DOUBLE_EQ(amb_box_model_edge_points(model)[0], -0.5);
}

TEST(BoxModel, RefusesHingesThatCrossLeaveTheOutlineOrCutOffNothing) {
    Model model = make_model();
    // An L: the notch's corner (index 3) is concave, so 1 -> 5 runs outside.
    const std::vector<double> l_shape = {0, 2, 1, 2, 1, 1, 2, 1, 2, 0, 1, 0, 0, 0, 0, 1};
    ASSERT_EQ(amb_box_model_set_outline(model, l_shape.data(), 8, nullptr), AMB_OK) << error_of(model);
    const int32_t outside[2] = {1, 4};
    EXPECT_EQ(amb_box_model_set_hinges(model, outside, 1), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(error_of(model).find("leaves the outline"), std::string::npos);
    const int32_t neighbours[2] = {2, 3};
    EXPECT_EQ(amb_box_model_set_hinges(model, neighbours, 1), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(error_of(model).find("cuts off no face"), std::string::npos);
    const int32_t crossing[4] = {2, 5, 4, 7};
    EXPECT_EQ(amb_box_model_set_hinges(model, crossing, 2), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(error_of(model).find("cross"), std::string::npos);
    const int32_t same[4] = {2, 5, 2, 5};
    EXPECT_EQ(amb_box_model_set_hinges(model, same, 2), AMB_E_INVALID_ARGUMENT);
    const int32_t good[4] = {2, 5, 2, 7};
    ASSERT_EQ(amb_box_model_set_hinges(model, good, 2), AMB_OK) << error_of(model);
    EXPECT_EQ(amb_box_model_set_hinges(model, nullptr, 0), AMB_OK);
    EXPECT_EQ(amb_box_model_hinge_count(model), 0);
    amb_box_model_config small = model_config();
    small.max_hinges = 1;
    Model one = make_model(small);
    ASSERT_EQ(amb_box_model_set_outline(one, l_shape.data(), 8, nullptr), AMB_OK);
    EXPECT_EQ(amb_box_model_set_hinges(one, good, 2), AMB_E_CAPACITY);
}

TEST(BoxModel, NestedHingesMakeAFaceTree) {
    // A strip of three squares along x, clockwise; hinge (1, 6) cuts off the right two squares and hinge
    // (2, 5), inside it, the rightmost one.
    Model model = make_model();
    const std::vector<double> strip = {0, 1, 1, 1, 2, 1, 3, 1, 3, 0, 2, 0, 1, 0, 0, 0};
    ASSERT_EQ(amb_box_model_set_outline(model, strip.data(), 8, nullptr), AMB_OK);
    const int32_t hinges[4] = {2, 5, 1, 6};  // the child listed first on purpose
    ASSERT_EQ(amb_box_model_set_hinges(model, hinges, 2), AMB_OK) << error_of(model);
    const int32_t *faces = amb_box_model_edge_point_faces(model);
    const std::vector<int32_t> expected = {0, 0, 2, 1, 1, 2, 0, 0};  // hinge ends go to the parent's side
    for (int i = 0; i < 8; ++i) EXPECT_EQ(faces[i], expected[static_cast<std::size_t>(i)]) << i;

    // Both folded by 90 degrees: the middle square stands up about x = -0.5 (centred coordinates) and the
    // last one, turned twice, lies flat again one unit up, reaching back over the first square.
    const double angles[2] = {M_PI / 2, M_PI / 2}, flat_angles[2] = {0.0, 0.0};
    double folded[3 * 16], flat[3 * 16];
    ASSERT_EQ(amb_box_model_face_transforms(model, angles, folded), AMB_OK);
    ASSERT_EQ(amb_box_model_face_transforms(model, flat_angles, flat), AMB_OK);
    const double *p = amb_box_model_edge_points(model);
    auto place = [&](int face, int point) {
        const Eigen::Matrix4d to_box = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(folded + 16 * face);
        const Eigen::Matrix4d flat_face = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(flat + 16 * face);
        return Eigen::Vector3d((to_box * flat_face.inverse() * Eigen::Vector4d(p[2 * point], p[2 * point + 1], 0, 1)).head<3>());
    };
    const Eigen::Vector3d top_of_middle = place(2, 5);  // (2, 0): centred (0.5, -0.5), on hinge (2, 5)
    EXPECT_LT((top_of_middle - Eigen::Vector3d(-0.5, -0.5, 1.0)).norm(), 1e-12);
    const Eigen::Vector3d far_corner = place(1, 3);     // (3, 1): centred (1.5, 0.5)
    EXPECT_LT((far_corner - Eigen::Vector3d(-1.5, 0.5, 1.0)).norm(), 1e-12);
}

TEST(BoxModel, AFlapTurnsAboutItsHingeTowardsPlusZ) {
    Model model = make_flap_model();
    const FlapBox box = flap_box();
    ASSERT_EQ(amb_box_model_hinge_count(model), 1) << amb_box_model_last_error(model);
    const double angle = 0.7;
    double T[2 * 16], flat[2 * 16];
    const double zero = 0.0;
    amb_box_model_face_transforms(model, &angle, T);
    amb_box_model_face_transforms(model, &zero, flat);
    const Eigen::Matrix4d m = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(T + 16);
    const Eigen::Matrix4d f = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(flat + 16);
    const double *p = amb_box_model_edge_points(model);
    const int32_t *faces = amb_box_model_edge_point_faces(model);
    int on_flap = 0;
    for (int i = 0; i < amb_box_model_edge_point_count(model); ++i) {
        if (faces[i] != 1) continue;
        ++on_flap;
        const Eigen::Vector3d got = (m * f.inverse() * Eigen::Vector4d(p[2 * i], p[2 * i + 1], 0, 1)).head<3>();
        const Eigen::Vector3d want = posed_point(box.outline[2 * i], box.outline[2 * i + 1], angle);
        EXPECT_LT((got - want).norm(), 1e-12) << i;
    }
    EXPECT_EQ(on_flap, box.hinge[1] - box.hinge[0] - 1);
}

}  // namespace
