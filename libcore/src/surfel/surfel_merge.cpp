// surfel_merge.cpp: starting the model from a cloud and merging aligned clouds into it (Sec. 4.2.3.2).
#include <cmath>

#include "amb/icp/projective_association.hpp"
#include "amb/surfel/surfel_model.hpp"

namespace amb {

void SurfelModel::make_surfel(std::int32_t i, const DepthCloud &cloud, std::int32_t j, const Matrix4 &T_model_cam) {
    const Eigen::Map<const Eigen::Vector3f> p(cloud.points() + 3 * j), n(cloud.normals() + 3 * j);
    const Eigen::Matrix3f r = T_model_cam.topLeftCorner<3, 3>().cast<float>();
    Eigen::Map<Eigen::Vector3f>(positions_ + 3 * i) = r * p + T_model_cam.topRightCorner<3, 1>().cast<float>();
    Eigen::Map<Eigen::Vector3f>(normals_ + 3 * i) = r * n;
    // n_image, the image plane's normal, points from the scene to the camera: (0, 0, -1).
    const float facing = -n.z();
    radii_[i] = surfel_radius(p.z(), facing, static_cast<float>(0.5 * (config_.camera.fx + config_.camera.fy)));
    for (int c = 0; c < 3; ++c) colours_[3 * i + c] = cloud.colours()[3 * j + c];
    confirmations_[i] = 1;
    created_at_[i] = merges_;
    colour_view_[i] = facing;
    Eigen::Map<Eigen::Vector3f>(place_positions_ + 3 * i) = p;
    Eigen::Map<Eigen::Vector3f>(place_normals_ + 3 * i) = n;
    stayed_votes_[i] = followed_votes_[i] = 0;
}

void SurfelModel::observe_again(std::int32_t i, const DepthCloud &cloud, std::int32_t j, const Matrix4 &T_model_cam) {
    const Eigen::Map<const Eigen::Vector3f> p(cloud.points() + 3 * j), n(cloud.normals() + 3 * j);
    const Eigen::Matrix3f r = T_model_cam.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f p_model = r * p + T_model_cam.topRightCorner<3, 1>().cast<float>();
    const Eigen::Vector3f n_model = r * n;
    // Running averages of position and normal over every observation so far.
    const float w = static_cast<float>(confirmations_[i]);
    Eigen::Map<Eigen::Vector3f> position(positions_ + 3 * i), normal(normals_ + 3 * i);
    position = (w * position + p_model) / (w + 1.0f);
    const Eigen::Vector3f summed = w * normal + n_model;
    if (summed.norm() > 1e-6f) normal = summed.normalized();
    // The smaller radius: the nearer or more direct view.
    const float facing = -n.z();
    radii_[i] = std::min(radii_[i], surfel_radius(p.z(), facing, static_cast<float>(0.5 * (config_.camera.fx + config_.camera.fy))));
    // The colour of the most direct view.
    if (facing > colour_view_[i]) {
        for (int c = 0; c < 3; ++c) colours_[3 * i + c] = cloud.colours()[3 * j + c];
        colour_view_[i] = facing;
    }
    ++confirmations_[i];
}

int SurfelModel::start(const DepthCloud &cloud, const Matrix4 &T_cam_model, amb_surfel_merge_stats &stats) {
    const std::int32_t count = count_, merges = merges_;
    count_ = 0;
    merges_ = 0;
    const int status = merge(cloud, T_cam_model, stats);
    if (status != AMB_OK) count_ = count, merges_ = merges;
    return status;
}

int SurfelModel::merge(const DepthCloud &cloud, const Matrix4 &T_cam_model, amb_surfel_merge_stats &stats) {
    stats = amb_surfel_merge_stats{};
    const amb_intrinsics &k = config_.camera, &ck = cloud.camera();
    if (ck.width != k.width || ck.height != k.height || ck.fx != k.fx || ck.fy != k.fy || ck.cx != k.cx || ck.cy != k.cy)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "the cloud's camera differs from the configured one");
    if (cloud.size() > config_.max_points)
        return error_.fail(AMB_E_CAPACITY, "cloud of %d points exceeds max_points %d", cloud.size(), config_.max_points);
    if (!is_rigid_transform(T_cam_model)) return error_.fail(AMB_E_INVALID_ARGUMENT, "T_cam_model is not a rigid transform");

    const ModelPose pose{T_cam_model.topLeftCorner<3, 3>().cast<float>(), T_cam_model.topRightCorner<3, 1>().cast<float>()};
    associate_projectively(points(), pose, cloud, nearest_depth_, surfel_of_point_, nullptr);
    const float *normals = cloud.normals();
    auto has_normal = [&](std::int32_t j) { return normals[3 * j] != 0.0f || normals[3 * j + 1] != 0.0f || normals[3 * j + 2] != 0.0f; };
    // A point within d_max of its surfel but turned from it beyond max_normal_angle is another surface: it is
    // left unmatched, to become a surfel of its own.
    const float d_max = static_cast<float>(config_.d_max_m);
    const bool check_normals = config_.max_normal_angle_rad > 0;
    const float min_cos = static_cast<float>(std::cos(config_.max_normal_angle_rad));
    auto another_surface = [&](std::int32_t j, std::int32_t i) {
        if (!check_normals || std::abs(nearest_depth_[j] - cloud.points()[3 * j + 2]) > d_max) return false;
        const Eigen::Vector3f surfel_normal = pose.normal(points(), i);
        return surfel_normal.dot(Eigen::Map<const Eigen::Vector3f>(normals + 3 * j)) < min_cos;
    };
    std::int32_t unmatched = 0;
    for (std::int32_t j = 0; j < cloud.size(); ++j) {
        if (surfel_of_point_[j] >= 0 && another_surface(j, surfel_of_point_[j])) surfel_of_point_[j] = -1;
        unmatched += has_normal(j) && surfel_of_point_[j] < 0;
    }
    // Counted first, so that a merge over capacity leaves the model untouched.
    if (count_ + unmatched > config_.capacity)
        return error_.fail(AMB_E_CAPACITY, "%d surfels and %d new ones exceed capacity %d", count_, unmatched,
                           config_.capacity);

    const Matrix4 T_model_cam = rigid_inverse(T_cam_model);
    for (std::int32_t j = 0; j < cloud.size(); ++j) {
        if (!has_normal(j)) continue;
        const std::int32_t i = surfel_of_point_[j];
        if (i < 0) {
            make_surfel(count_++, cloud, j, T_model_cam);
            ++stats.added;
            continue;
        }
        // Sec. 4.2.3.2: v_z(surfel) - v_z(point) against d_max.
        const float d = nearest_depth_[j] - cloud.points()[3 * j + 2];
        if (d < -d_max) {
            make_surfel(i, cloud, j, T_model_cam);
            ++stats.replaced;
        } else if (d > d_max) {
            ++stats.ignored;
        } else {
            observe_again(i, cloud, j, T_model_cam);
            ++stats.averaged;
        }
    }
    ++merges_;
    stats.removed = remove_unconfirmed();
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
