// synthetic_box.hpp: a flat box with one flap, posed and drawn by the test itself (analytic geometry, a
// polygon filler, label-boundary edges and a Sobel gradient), so that the tracker is measured against
// ground truth it did not compute.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "amb/amb.h"

namespace amb::test {

// A 0.24 m x 0.16 m rectangle, its outline an edge point every 4 mm, clockwise seen from above, centred
// on the origin; the hinge runs across its middle, x = 0, and cuts off the flap x >= 0.
struct FlapBox {
    static constexpr double kHalfWidth = 0.12, kHalfHeight = 0.08, kHingeX = 0.0, kSpacing = 0.004;
    std::vector<double> outline;  // x, y pairs
    std::int32_t hinge[2];        // the edge points at (0, 0.08) and (0, -0.08)
};
FlapBox flap_box();

// A point of the flat box (z = 0) where the true geometry puts it for a flap angle: flap points turn about
// the hinge line, whose direction is -y (from the hinge's first point to its second).
Eigen::Vector3d posed_point(double x, double y, double flap_angle_rad);

amb_intrinsics kinect_colour_camera();
// The box seen from 0.6 m, its top (+z) towards the camera and tilted away from it, mostly about the
// hinge's direction so that the flap's turn shows.
Eigen::Isometry3d viewing_pose();

// One drawn frame and the images the tracker reads.
struct SyntheticFrame {
    std::int32_t width = 0, height = 0;
    std::vector<std::uint8_t> edges, hue_saturation;
    std::vector<std::int16_t> gradient_x, gradient_y;
    amb_box_frame view() const {
        return {edges.data(), gradient_x.data(), gradient_y.data(), hue_saturation.data(), width, height, width};
    }
};

// The box at T_cam_box with its flap at flap_angle_rad: the root face light, the flap a little darker, the
// background dark; hue 15 / saturation 160 on the box and 100 / 90 around it, with noise from seed.
SyntheticFrame draw_flap_box(const amb_intrinsics &camera, const Eigen::Isometry3d &T_cam_box, double flap_angle_rad,
                             std::uint32_t seed);

// The model's state for a pose and flap angle.
amb_box_state state_of(const Eigen::Isometry3d &T_cam_box, double flap_angle_rad);
Eigen::Isometry3d pose_of(const amb_box_state &state);

}  // namespace amb::test
