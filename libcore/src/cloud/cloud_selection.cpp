// cloud_selection.cpp: removing points from a cloud: those outside the hand's blocks of the image, and those
// an earlier frame shows staying where they are while the hand moved.
#include <cmath>

#include "amb/cloud/depth_cloud.hpp"
#include "amb/cloud/depth_reading.hpp"
#include "amb/cloud/rigid_transform.hpp"
#include "amb/core/image_checks.hpp"

namespace amb {

template <class Keep>
std::int32_t DepthCloud::keep_where(Keep keep) {
    std::int32_t kept = 0;
    for (std::int32_t i = 0; i < size_; ++i) {
        const std::int32_t pixel = pixels_[i];
        if (!keep(i)) {
            point_at_pixel_[pixel] = -1;
            continue;
        }
        if (kept != i) {
            for (int c = 0; c < 3; ++c) {
                points_[3 * kept + c] = points_[3 * i + c];
                normals_[3 * kept + c] = normals_[3 * i + c];
                colours_[3 * kept + c] = colours_[3 * i + c];
            }
            pixels_[kept] = pixel;
        }
        point_at_pixel_[pixel] = kept++;
    }
    const std::int32_t removed = size_ - kept;
    size_ = kept;
    return removed;
}

int DepthCloud::keep_blocks(const std::uint8_t *block_mask, std::int32_t blocks_x, std::int32_t blocks_y) {
    const amb_intrinsics &k = config_.camera;
    if (blocks_x <= 0 || blocks_y <= 0 || k.width % blocks_x != 0 || k.height % blocks_y != 0 ||
        k.width / blocks_x != k.height / blocks_y)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "%dx%d blocks do not tile the %dx%d image in squares", blocks_x,
                           blocks_y, k.width, k.height);
    const std::int32_t block = k.width / blocks_x;
    keep_where([&](std::int32_t i) {
        const std::int32_t u = pixels_[i] % k.width, v = pixels_[i] / k.width;
        return block_mask[(v / block) * blocks_x + u / block] != 0;
    });
    error_.clear();
    return AMB_OK;
}

int DepthCloud::drop_static(const amb_depth_image &reference, const double T_ref_now[16], double tolerance_m,
                            std::int32_t &dropped) {
    const amb_intrinsics &k = config_.camera;
    if (const int status = check_image(reference.depth_mm, reference.width, reference.height, reference.stride,
                                       reference.width, k.width, k.height, "the reference depth image", error_);
        status != AMB_OK)
        return status;
    const Matrix4 T = transform_from_row_major(T_ref_now);
    if (!is_rigid_transform(T)) return error_.fail(AMB_E_INVALID_ARGUMENT, "T_ref_now is not a rigid transform");
    if (!(tolerance_m > 0) || !std::isfinite(tolerance_m))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "tolerance_m %g must be > 0", tolerance_m);
    const Eigen::Matrix3f r = T.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
    const float near = static_cast<float>(tolerance_m), far = 2.0f * near;
    dropped = keep_where([&](std::int32_t i) {
        const Eigen::Vector3f p = Eigen::Map<const Eigen::Vector3f>(points_ + 3 * i);
        const Eigen::Vector3f p_ref = r * p + t;
        // NaN (no reading) compares false: the point stays.
        const bool there_then = std::fabs(depth_reading_at(reference, k, p) - p.z()) < near;
        const bool not_where_the_hand_was = std::fabs(depth_reading_at(reference, k, p_ref) - p_ref.z()) > far;
        return !(there_then && not_where_the_hand_was);
    });
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
