// cloud_box.cpp: the hand's 3D box from its 2D box, and testing points against it (Sec. 4.2.3).
#include "amb/cloud/cloud_box.hpp"

#include <algorithm>
#include <cmath>

#include "amb/cloud/rigid_transform.hpp"
#include "amb/core/error_text.hpp"

namespace amb {

int box_from_rect(const amb_intrinsics &k, const amb_pixel_rect &rect, double near_depth_m, amb_cloud_box &box) {
    if (rect.u_min > rect.u_max || rect.v_min > rect.v_max || rect.u_min < 0 || rect.v_min < 0 ||
        rect.u_max >= k.width || rect.v_max >= k.height || !(near_depth_m > 0) || !std::isfinite(near_depth_m))
        return AMB_E_INVALID_ARGUMENT;
    // Sec. 4.2.3: the hand is assumed no deeper than the diagonal of its 2D box, measured at its depth.
    // The rect's pixels span [u_min - 1/2, u_max + 1/2] on the image plane.
    const double u0 = rect.u_min - 0.5 - k.cx, u1 = rect.u_max + 0.5 - k.cx;
    const double v0 = rect.v_min - 0.5 - k.cy, v1 = rect.v_max + 0.5 - k.cy;
    const double diagonal_m = near_depth_m * std::hypot((u1 - u0) / k.fx, (v1 - v0) / k.fy);
    const double z0 = near_depth_m, z1 = near_depth_m + diagonal_m;
    // The frustum between z0 and z1 is widest at one of its two depths for each side.
    const double x_min = std::min(u0 * z0, u0 * z1) / k.fx, x_max = std::max(u1 * z0, u1 * z1) / k.fx;
    const double y_min = std::min(v0 * z0, v0 * z1) / k.fy, y_max = std::max(v1 * z0, v1 * z1) / k.fy;
    Matrix4 t = Matrix4::Identity();
    t.topRightCorner<3, 1>() << (x_min + x_max) / 2, (y_min + y_max) / 2, (z0 + z1) / 2;
    transform_to_row_major(t, box.T_cam_box);
    box.half_size_m[0] = (x_max - x_min) / 2;
    box.half_size_m[1] = (y_max - y_min) / 2;
    box.half_size_m[2] = (z1 - z0) / 2;
    return AMB_OK;
}

int check_box(const amb_cloud_box &box, ErrorText &why) {
    if (!is_rigid_transform(transform_from_row_major(box.T_cam_box)))
        return why.fail(AMB_E_INVALID_ARGUMENT, "box transform T_cam_box is not a rigid transform");
    for (int k = 0; k < 3; ++k)
        if (!(box.half_size_m[k] > 0) || !std::isfinite(box.half_size_m[k]))
            return why.fail(AMB_E_INVALID_ARGUMENT, "box half size %d is %g, must be > 0", k, box.half_size_m[k]);
    return AMB_OK;
}

BoxFilter::BoxFilter(const amb_cloud_box &box) : T_cam_box_(transform_from_row_major(box.T_cam_box)) {
    const Matrix4 T_box_cam = rigid_inverse(T_cam_box_);
    R_box_cam_ = T_box_cam.topLeftCorner<3, 3>().cast<float>();
    t_box_cam_ = T_box_cam.topRightCorner<3, 1>().cast<float>();
    half_size_ = Eigen::Vector3d(box.half_size_m[0], box.half_size_m[1], box.half_size_m[2]).cast<float>();
}

amb_pixel_rect BoxFilter::image_rect(const amb_intrinsics &k, double min_depth_m) const {
    const amb_pixel_rect whole{0, 0, k.width - 1, k.height - 1};
    double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d signs(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
        const Eigen::Vector3d p = T_cam_box_.topLeftCorner<3, 3>() * signs.cwiseProduct(half_size_.cast<double>()) +
                                  T_cam_box_.topRightCorner<3, 1>();
        if (p.z() < min_depth_m) return whole;
        const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
        u_min = std::min(u_min, u), u_max = std::max(u_max, u);
        v_min = std::min(v_min, v), v_max = std::max(v_max, v);
    }
    // Pixel centres at integer coordinates: pixel i covers [i - 1/2, i + 1/2].
    amb_pixel_rect rect{static_cast<std::int32_t>(std::max(std::floor(u_min), -1.0)),
                        static_cast<std::int32_t>(std::max(std::floor(v_min), -1.0)),
                        static_cast<std::int32_t>(std::min(std::ceil(u_max), double(k.width))),
                        static_cast<std::int32_t>(std::min(std::ceil(v_max), double(k.height)))};
    rect.u_min = std::max(rect.u_min, whole.u_min), rect.v_min = std::max(rect.v_min, whole.v_min);
    rect.u_max = std::min(rect.u_max, whole.u_max), rect.v_max = std::min(rect.v_max, whole.v_max);
    return rect;
}

}  // namespace amb
