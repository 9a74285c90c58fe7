// top_view.hpp: the calibrated camera that looks straight down on the table (the thesis: the camera in the
// holding arm's wrist, Sec. 6.4.4), and the plane frame it measures boxes in.
//
// The plane frame lies on the table under the camera's principal point: x along the image's u, y against
// its v, z up towards the camera, so that a box outline listed clockwise in the image from above is
// clockwise in the plane too. A pixel (u, v) of the table is ((u - cx) h / fx, -(v - cy) h / fy) there.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "amb/amb.h"

namespace amb::host {

struct TopView {
    amb_intrinsics camera{};
    double height_m = 0.0;  // from the camera centre down to the table along the optical axis
};

inline Eigen::Vector2d plane_point(const TopView &view, double u, double v) {
    return {(u - view.camera.cx) * view.height_m / view.camera.fx, -(v - view.camera.cy) * view.height_m / view.camera.fy};
}

// T_cam_plane: the plane frame in the top camera's frame.
inline Eigen::Isometry3d camera_from_plane(const TopView &view) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    T.translation() = Eigen::Vector3d(0.0, 0.0, view.height_m);
    return T;
}

}  // namespace amb::host
