// cloud_box.hpp: the 3D box that keeps only the hand's points (Sec. 4.2.3).
#pragma once

#include <Eigen/Core>

#include "amb/cloud.h"
#include "amb/core/error_text.hpp"

namespace amb {

// The box of amb_cloud_box_from_rect; AMB_E_INVALID_ARGUMENT for an empty or inverted rect, a rect
// outside the image or a depth that is not positive.
int box_from_rect(const amb_intrinsics &camera, const amb_pixel_rect &rect, double near_depth_m, amb_cloud_box &box);

// AMB_OK when the box's transform is rigid and its half sizes positive; otherwise why names the fault.
int check_box(const amb_cloud_box &box, ErrorText &why);

// A box ready for testing points of the camera frame.
class BoxFilter {
public:
    explicit BoxFilter(const amb_cloud_box &box);
    bool contains(const Eigen::Vector3f &p_cam) const {
        const Eigen::Vector3f p = R_box_cam_ * p_cam + t_box_cam_;
        return (p.cwiseAbs().array() <= half_size_.array()).all();
    }
    // The pixels the box can cover: the bounding rectangle of its projected corners, clipped to the image
    // (the whole image when a corner lies nearer than min_depth_m; u_min > u_max when it covers none).
    amb_pixel_rect image_rect(const amb_intrinsics &camera, double min_depth_m) const;

private:
    Eigen::Matrix3f R_box_cam_;
    Eigen::Vector3f t_box_cam_;
    Eigen::Vector3f half_size_;
    Eigen::Matrix4d T_cam_box_;
};

}  // namespace amb
