// surfel_removal.cpp: removing surfels: those not confirmed within their window, and those that frame after
// frame stayed behind while the hand moved.
#include <cmath>

#include "amb/cloud/depth_reading.hpp"
#include "amb/surfel/surfel_model.hpp"
#include "amb/core/image_checks.hpp"

namespace amb {

template <class Drop>
std::int32_t SurfelModel::remove_where(Drop drop) {
    std::int32_t kept = 0;
    for (std::int32_t i = 0; i < count_; ++i) {
        if (drop(i)) continue;
        if (kept != i) {
            for (int c = 0; c < 3; ++c) {
                positions_[3 * kept + c] = positions_[3 * i + c];
                normals_[3 * kept + c] = normals_[3 * i + c];
                colours_[3 * kept + c] = colours_[3 * i + c];
                place_positions_[3 * kept + c] = place_positions_[3 * i + c];
                place_normals_[3 * kept + c] = place_normals_[3 * i + c];
            }
            radii_[kept] = radii_[i];
            confirmations_[kept] = confirmations_[i];
            created_at_[kept] = created_at_[i];
            colour_view_[kept] = colour_view_[i];
            stayed_votes_[kept] = stayed_votes_[i];
            followed_votes_[kept] = followed_votes_[i];
        }
        ++kept;
    }
    const std::int32_t removed = count_ - kept;
    count_ = kept;
    return removed;
}

std::int32_t SurfelModel::remove_unconfirmed() {
    if (config_.confirm_count == 0) return 0;
    return remove_where([&](std::int32_t i) {
        // Merges made since surfel i was created (merges_ already counts the current one).
        const std::int32_t age = merges_ - 1 - created_at_[i];
        return age >= config_.confirm_merges && confirmations_[i] < config_.confirm_count;
    });
}

namespace {

// How far behind a surfel at p with normal n (camera frame) the depth image's surface is, in metres; NaN when
// the surfel faces away, projects outside the image or its pixel has no reading.
float depth_behind(const amb_depth_image &depth, const amb_intrinsics &k, const Eigen::Vector3f &p, const Eigen::Vector3f &n) {
    if (n.dot(p) >= 0.0f) return NAN;
    return depth_reading_at(depth, k, p) - p.z();
}

}  // namespace

int SurfelModel::mark_places(const Matrix4 &T_cam_model) {
    if (!is_rigid_transform(T_cam_model)) return error_.fail(AMB_E_INVALID_ARGUMENT, "T_cam_model is not a rigid transform");
    const Eigen::Matrix3f r = T_cam_model.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = T_cam_model.topRightCorner<3, 1>().cast<float>();
    for (std::int32_t i = 0; i < count_; ++i) {
        Eigen::Map<Eigen::Vector3f>(place_positions_ + 3 * i) = r * Eigen::Map<const Eigen::Vector3f>(positions_ + 3 * i) + t;
        Eigen::Map<Eigen::Vector3f>(place_normals_ + 3 * i) = r * Eigen::Map<const Eigen::Vector3f>(normals_ + 3 * i);
        stayed_votes_[i] = followed_votes_[i] = 0;
    }
    error_.clear();
    return AMB_OK;
}

int SurfelModel::observe_left_behind(const amb_depth_image &depth, const Matrix4 &T_cam_now, double tolerance_m) {
    const amb_intrinsics &k = config_.camera;
    if (const int status = check_image(depth.depth_mm, depth.width, depth.height, depth.stride, depth.width, k.width,
                                       k.height, "depth image", error_);
        status != AMB_OK)
        return status;
    if (!is_rigid_transform(T_cam_now)) return error_.fail(AMB_E_INVALID_ARGUMENT, "T_cam_now is not a rigid transform");
    if (!(tolerance_m > 0) || !std::isfinite(tolerance_m))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "tolerance_m %g must be > 0", tolerance_m);
    const Eigen::Matrix3f r = T_cam_now.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = T_cam_now.topRightCorner<3, 1>().cast<float>();
    const float near = static_cast<float>(tolerance_m), far = 2.0f * near;
    for (std::int32_t i = 0; i < count_; ++i) {
        const Eigen::Vector3f p_now = r * Eigen::Map<const Eigen::Vector3f>(positions_ + 3 * i) + t;
        const Eigen::Vector3f n_now = r * Eigen::Map<const Eigen::Vector3f>(normals_ + 3 * i);
        const float where_it_was = std::fabs(depth_behind(depth, k, Eigen::Map<const Eigen::Vector3f>(place_positions_ + 3 * i),
                                                          Eigen::Map<const Eigen::Vector3f>(place_normals_ + 3 * i)));
        const float where_it_is = std::fabs(depth_behind(depth, k, p_now, n_now));
        // NaN (not seen in one of the poses) compares false: no vote.
        stayed_votes_[i] += where_it_was < near && where_it_is > far;
        followed_votes_[i] += where_it_is < near && where_it_was > far;
    }
    error_.clear();
    return AMB_OK;
}

std::int32_t SurfelModel::remove_left_behind() {
    // A surfel goes on repeated evidence that outweighs the frames showing it followed the hand: a single
    // noisy frame, or a hand surfel that the moving hand happened to cover again, is not enough.
    constexpr std::int32_t kMinStayedVotes = 2, kStayedOverFollowed = 2;
    const std::int32_t removed = remove_where([&](std::int32_t i) {
        return stayed_votes_[i] >= kMinStayedVotes && stayed_votes_[i] > kStayedOverFollowed * followed_votes_[i];
    });
    for (std::int32_t i = 0; i < count_; ++i) stayed_votes_[i] = followed_votes_[i] = 0;
    return removed;
}

}  // namespace amb
