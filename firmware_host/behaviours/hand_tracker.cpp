// hand_tracker.cpp: start, track and merge over libcore's cloud, icp and surfel components.
#include "hand_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "amb/cloud/rigid_transform.hpp"

namespace amb::host {
namespace {

Status libcore_failure(const char *what, int status, const char *why) {
    return Status::error(Status::Code::fault, std::string(what) + ": " + amb_status_name(status) + ": " + why);
}

// The mean of the cloud's points (the camera's origin for an empty cloud, which start() refuses anyway).
Eigen::Vector3d centroid(const amb_cloud *cloud) {
    const int32_t n = amb_cloud_size(cloud);
    const float *xyz = amb_cloud_points(cloud);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int32_t i = 0; i < n; ++i) sum += Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    return n > 0 ? Eigen::Vector3d(sum / n) : sum;
}

}  // namespace

HandTrackerConfig hand_tracker_defaults(const amb_intrinsics &camera, double min_depth_m, double max_depth_m) {
    HandTrackerConfig c;
    // The points of a frame are those in the hand's box, which a hand at the camera's working range
    // shows well inside half of the image (the chain's hand_model and kinematics layers report the
    // largest cloud as largest_cloud_points); a frame with more is a capacity error. Every point costs
    // 55 bytes over the cloud, ICP and surfel model: half of a 640 x 480 image is 8.4 MB.
    const int32_t pixels = camera.width * camera.height, points = pixels / 2;
    c.cloud.max_points = points;
    c.cloud.camera = camera;
    c.cloud.min_depth_m = min_depth_m;
    c.cloud.max_depth_m = max_depth_m;
    c.cloud.max_depth_step_m = 0.02;
    c.cloud.erosion_radius_px = 0;   // only the points at a discontinuity (measured best: amb eval hand-model)
    c.cloud.normal_smoothing_px = 1;
    c.icp.max_points = points;
    c.icp.camera = camera;
    c.icp.max_iterations = 30;
    c.icp.max_distance_m = 0.02;
    c.icp.max_normal_angle_rad = 45.0 * M_PI / 180.0;
    c.icp.converged_rotation_rad = 1e-4;
    c.icp.converged_translation_m = 2e-5;
    c.icp.min_inliers = 100;
    c.icp.min_inlier_fraction = 0.2;
    c.icp.subpixel_matching = 1;
    c.icp.model_normals = 1;
    c.icp.coarse_stride = 4;
    // Once aligned, the wrist beside the hand (which the hand's box also holds) stops pulling on the wrist's
    // flexion and deviation (tests/python/kinematics/test_tracked_wrist.py, amb eval kinematics).
    c.icp.fine_max_distance_m = 0.005;
    c.surfels.capacity = 65536;
    c.surfels.max_points = points;
    c.surfels.camera = camera;
    c.surfels.d_max_m = 0.01;  // Sec. 4.2.3.2
    return c;
}

Status HandTracker::make(const HandTrackerConfig &config, std::unique_ptr<HandTracker> &out) {
    std::unique_ptr<HandTracker> tracker(new HandTracker(config));
    if (Status s = tracker->cloud_.create(config.cloud, amb_cloud_check_config, amb_cloud_bytes_required, amb_cloud_init, "depth cloud"); !s)
        return s;
    if (Status s = tracker->icp_.create(config.icp, amb_icp_check_config, amb_icp_bytes_required, amb_icp_init, "ICP"); !s)
        return s;
    if (Status s = tracker->model_.create(config.surfels, amb_surfel_model_check_config, amb_surfel_model_bytes_required,
                                          amb_surfel_model_init, "surfel model");
        !s)
        return s;
    if (!(config.phi_model_rad > 0)) return Status::error(Status::Code::invalid_argument, "phi_model_rad must be > 0");
    if (!(config.static_tolerance_m >= 0) || !(config.static_baseline_rad >= 0) || config.static_references < 0)
        return Status::error(Status::Code::invalid_argument,
                             "static_tolerance_m, static_baseline_rad and static_references must be >= 0");
    if (config.static_tolerance_m > 0) {
        const std::size_t pixels = static_cast<std::size_t>(config.cloud.camera.width) * config.cloud.camera.height;
        tracker->references_.resize(static_cast<std::size_t>(config.static_references));
        for (StaticReference &reference : tracker->references_) reference.depth_mm.resize(pixels);
    }
    out = std::move(tracker);
    return Status::ok();
}

Status HandTracker::cloud_of(const Frame &frame, const amb_cloud_box *box) {
    if (!frame.depth_mm) return Status::error(Status::Code::invalid_argument, "the frame has no depth image");
    const amb_depth_image depth{frame.depth_mm, frame.width, frame.height, frame.width};
    const amb_rgb_image rgb{frame.rgb, frame.width, frame.height, 3 * frame.width};
    const int status = amb_cloud_from_frame(cloud_.handle, &depth, frame.rgb ? &rgb : nullptr, box);
    if (status != AMB_OK) return libcore_failure("depth cloud", status, amb_cloud_last_error(cloud_.handle));
    largest_cloud_ = std::max(largest_cloud_, static_cast<int>(amb_cloud_size(cloud_.handle)));
    return Status::ok();
}

Status HandTracker::start(const Frame &frame, const amb_pixel_rect &hand_rect, const HandBlocks *blocks) {
    if (!frame.depth_mm) return Status::error(Status::Code::invalid_argument, "the frame has no depth image");
    const amb_intrinsics &k = config_.cloud.camera;
    const int pad = config_.rect_padding_px;
    const amb_pixel_rect rect{std::max(hand_rect.u_min - pad, 0), std::max(hand_rect.v_min - pad, 0),
                              std::min(hand_rect.u_max + pad, k.width - 1), std::min(hand_rect.v_max + pad, k.height - 1)};
    const amb_depth_image depth{frame.depth_mm, frame.width, frame.height, frame.width};
    double near_m = 0;
    int status = amb_cloud_depth_quantile(cloud_.handle, &depth, &rect, config_.near_quantile, &near_m);
    if (status != AMB_OK) return libcore_failure("the hand's depth", status, amb_cloud_last_error(cloud_.handle));
    status = amb_cloud_box_from_rect(&k, &rect, near_m - config_.near_margin_m, &box_);
    if (status != AMB_OK)
        return Status::error(Status::Code::invalid_argument, "the hand box is empty or outside the image");
    T_model_box_ = amb::transform_from_row_major(box_.T_cam_box);  // the model frame is this frame's camera frame
    T_cam_model_ = at_last_merge_ = Eigen::Matrix4d::Identity();
    if (Status s = cloud_of(frame, &box_); !s) return s;
    if (blocks && blocks->mask) {
        status = amb_cloud_keep_blocks(cloud_.handle, blocks->mask, blocks->blocks_x, blocks->blocks_y);
        if (status != AMB_OK) return libcore_failure("the hand's blocks", status, amb_cloud_last_error(cloud_.handle));
        if (amb_cloud_size(cloud_.handle) == 0)
            return Status::error(Status::Code::not_found, "the hand's blocks hold no depth reading in its box");
    }
    T_model_hand_ = Eigen::Matrix4d::Identity();
    T_model_hand_.block<3, 1>(0, 3) = centroid(cloud_.handle);
    double identity[16];
    amb::transform_to_row_major(T_cam_model_, identity);
    status = amb_surfel_model_start(model_.handle, cloud_.handle, identity, nullptr);
    if (status != AMB_OK) return libcore_failure("surfel model", status, amb_surfel_model_last_error(model_.handle));
    merges_ = 0;
    reference_count_ = 0;
    motion_.reset();
    motion_.observe(T_cam_model_, frame.time_s);
    started_ = true;
    return Status::ok();
}

Status HandTracker::add_static_reference(const Frame &frame) {
    if (!started_) return Status::error(Status::Code::invalid_argument, "add_static_reference before start");
    if (!(config_.static_tolerance_m > 0)) return Status::ok();
    if (!frame.depth_mm) return Status::error(Status::Code::invalid_argument, "the frame has no depth image");
    if (reference_count_ == static_cast<int>(references_.size()))
        return Status::error(Status::Code::fault,
                             "the hand tracker keeps " + std::to_string(references_.size()) + " reference views");
    const amb_intrinsics &k = config_.cloud.camera;
    if (frame.width != k.width || frame.height != k.height)
        return Status::error(Status::Code::invalid_argument, "the frame is not the camera's size");
    StaticReference &reference = references_[static_cast<std::size_t>(reference_count_++)];
    std::copy(frame.depth_mm, frame.depth_mm + reference.depth_mm.size(), reference.depth_mm.begin());
    reference.T_cam_model = T_cam_model_;
    return Status::ok();
}

bool HandTracker::turned_from_a_reference() const {
    for (int i = 0; i < reference_count_; ++i) {
        const Eigen::Matrix4d turn = amb::rigid_inverse(references_[static_cast<std::size_t>(i)].T_cam_model) * T_cam_model_;
        if (amb::rotation_angle(turn) >= config_.static_baseline_rad) return true;
    }
    return false;
}

Status HandTracker::drop_static_points() {
    const amb_intrinsics &k = config_.cloud.camera;
    const Eigen::Matrix4d now_inverse = amb::rigid_inverse(T_cam_model_);
    for (int i = 0; i < reference_count_; ++i) {
        const StaticReference &reference = references_[static_cast<std::size_t>(i)];
        const amb_depth_image depth{reference.depth_mm.data(), k.width, k.height, k.width};
        double T_ref_now[16];
        amb::transform_to_row_major(reference.T_cam_model * now_inverse, T_ref_now);
        const int status = amb_cloud_drop_static(cloud_.handle, &depth, T_ref_now, config_.static_tolerance_m, nullptr);
        if (status != AMB_OK) return libcore_failure("depth cloud", status, amb_cloud_last_error(cloud_.handle));
    }
    return Status::ok();
}

Status HandTracker::restore(const SurfelModelData &surfels, const HandTrackerPose &pose) {
    const std::size_t n = surfels.size();
    if (n == 0 || surfels.positions.size() != 3 * n || surfels.normals.size() != 3 * n ||
        surfels.colours.size() != 3 * n || surfels.confirmations.size() != n)
        return Status::error(Status::Code::invalid_argument, "the saved hand model has no surfels or arrays of different lengths");
    if (n > static_cast<std::size_t>(config_.surfels.capacity))
        return Status::error(Status::Code::invalid_argument, "the saved hand model has " + std::to_string(n) +
                                                                 " surfels, more than the capacity " +
                                                                 std::to_string(config_.surfels.capacity));
    const int status = amb_surfel_model_set(model_.handle, static_cast<int32_t>(n), surfels.positions.data(),
                                            surfels.normals.data(), surfels.radii.data(), surfels.colours.data(),
                                            surfels.confirmations.data());
    if (status != AMB_OK) return libcore_failure("surfel model", status, amb_surfel_model_last_error(model_.handle));
    T_cam_model_ = at_last_merge_ = amb::transform_from_row_major(pose.T_cam_model.data());
    T_model_box_ = amb::transform_from_row_major(pose.T_model_box.data());
    T_model_hand_ = amb::transform_from_row_major(pose.T_model_hand.data());
    for (int k = 0; k < 3; ++k) box_.half_size_m[k] = pose.box_half_size_m[k];
    merges_ = 0;
    reference_count_ = 0;  // the views of an earlier build are not this model's
    motion_.reset();       // nor its motion
    started_ = true;
    return Status::ok();
}

HandTrackerPose HandTracker::pose() const {
    HandTrackerPose pose;
    amb::transform_to_row_major(T_cam_model_, pose.T_cam_model.data());
    amb::transform_to_row_major(T_model_box_, pose.T_model_box.data());
    amb::transform_to_row_major(T_model_hand_, pose.T_model_hand.data());
    for (int k = 0; k < 3; ++k) pose.box_half_size_m[k] = box_.half_size_m[k];
    return pose;
}

SurfelModelData HandTracker::surfels() const {
    SurfelModelData out;
    const std::size_t n = static_cast<std::size_t>(amb_surfel_model_count(model_.handle));
    const float *p = amb_surfel_model_positions(model_.handle), *nm = amb_surfel_model_normals(model_.handle);
    const float *r = amb_surfel_model_radii(model_.handle);
    const std::uint8_t *c = amb_surfel_model_colours(model_.handle);
    const std::int32_t *k = amb_surfel_model_confirmations(model_.handle);
    out.positions.assign(p, p + 3 * n);
    out.normals.assign(nm, nm + 3 * n);
    out.radii.assign(r, r + n);
    out.colours.assign(c, c + 3 * n);
    out.confirmations.assign(k, k + n);
    return out;
}

Status HandTracker::track(const Frame &frame, HandObservation &observation) {
    if (!started_) return Status::error(Status::Code::invalid_argument, "track before start");
    const Eigen::Matrix4d start = config_.predict_motion ? motion_.predict(T_cam_model_, frame.time_s) : T_cam_model_;
    // Sec. 4.2.3: the box moves with the tracked hand.
    amb::transform_to_row_major(start * T_model_box_, box_.T_cam_box);
    if (Status s = cloud_of(frame, &box_); !s) return s;
    double guess[16];
    amb::transform_to_row_major(start, guess);
    const amb_oriented_points surfels = amb_surfel_model_points(model_.handle);
    amb_icp_result result;
    const int status = amb_icp_align(icp_.handle, &surfels, cloud_.handle, guess, &result);
    if (status != AMB_OK && status != AMB_E_LOST && status != AMB_E_NOT_CONVERGED)
        return libcore_failure("ICP", status, amb_icp_last_error(icp_.handle));
    last_alignment_ = result;
    observation.time_s = frame.time_s;
    observation.visible = status != AMB_E_LOST;
    observation.converged = status == AMB_OK;
    if (observation.visible) {
        T_cam_model_ = amb::transform_from_row_major(result.T_cam_model);
        motion_.observe(T_cam_model_, frame.time_s);
    } else {
        motion_.reset();   // the pose is kept, its motion unknown
    }
    amb::transform_to_row_major(T_cam_model_ * T_model_hand_, observation.T_cam_hand.data());
    return Status::ok();
}

Status HandTracker::merge_if_turned(bool &merged) {
    merged = false;
    if (!started_) return Status::error(Status::Code::invalid_argument, "merge before start");
    // Sec. 4.2.3.2: a merge every phi_model of rotation since the last.
    const Eigen::Matrix4d turn = amb::rigid_inverse(at_last_merge_) * T_cam_model_;
    if (amb::rotation_angle(turn) < config_.phi_model_rad) return Status::ok();
    if (reference_count_ > 0 && !turned_from_a_reference()) return Status::ok();
    if (Status s = merge(); !s) return s;
    merged = true;
    return Status::ok();
}

Status HandTracker::merge() {
    if (!started_) return Status::error(Status::Code::invalid_argument, "merge before start");
    if (Status s = drop_static_points(); !s) return s;
    double pose[16];
    amb::transform_to_row_major(T_cam_model_, pose);
    const int status = amb_surfel_model_merge(model_.handle, cloud_.handle, pose, nullptr);
    if (status != AMB_OK) return libcore_failure("surfel model", status, amb_surfel_model_last_error(model_.handle));
    at_last_merge_ = T_cam_model_;
    ++merges_;
    return Status::ok();
}

Status HandTracker::mark_places() {
    if (!started_) return Status::error(Status::Code::invalid_argument, "mark_places before start");
    double now[16];
    amb::transform_to_row_major(T_cam_model_, now);
    const int status = amb_surfel_model_mark_places(model_.handle, now);
    if (status != AMB_OK) return libcore_failure("surfel model", status, amb_surfel_model_last_error(model_.handle));
    return Status::ok();
}

Status HandTracker::observe_left_behind(const Frame &frame, double tolerance_m) {
    if (!started_) return Status::error(Status::Code::invalid_argument, "observe_left_behind before start");
    if (!frame.depth_mm) return Status::error(Status::Code::invalid_argument, "the frame has no depth image");
    const amb_depth_image depth{frame.depth_mm, frame.width, frame.height, frame.width};
    double now[16];
    amb::transform_to_row_major(T_cam_model_, now);
    const int status = amb_surfel_model_observe_left_behind(model_.handle, &depth, now, tolerance_m);
    if (status != AMB_OK) return libcore_failure("surfel model", status, amb_surfel_model_last_error(model_.handle));
    return Status::ok();
}

Status HandTracker::remove_left_behind(int &removed) {
    removed = 0;
    if (!started_) return Status::error(Status::Code::invalid_argument, "remove_left_behind before start");
    int32_t count = 0;
    const int status = amb_surfel_model_remove_left_behind(model_.handle, &count);
    if (status != AMB_OK) return libcore_failure("surfel model", status, amb_surfel_model_last_error(model_.handle));
    removed = count;
    return Status::ok();
}

}  // namespace amb::host
