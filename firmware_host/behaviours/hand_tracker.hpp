// hand_tracker.hpp: the hand's model and its tracking over one camera (Sec. 4.2.3): libcore's depth cloud
// (box filter, erosion, normals), projective ICP and surfel model, with their memory.
//
// start() places the 3D box from the 2D hand box (its near face at a low quantile of the depths inside
// the box, less a margin) and makes the first frame's cloud the model, or, beyond the thesis, the part of it
// in the blocks that moved with the hand's wave (HandBlocks: what else the box holds, a wrist housing
// behind the hand, would hold the tracked model still); the model's frame is the camera frame of that
// first frame. track() filters each frame with the box moved by the tracked pose and aligns
// the model with it; merge_if_turned() merges the aligned cloud once the model has turned by phi_model
// since the last merge (Sec. 4.2.3.2). After make(), nothing allocates.
// The hand frame the behaviours see (HandObservation::T_cam_hand) is fixed in the model: at the centroid
// of the first view, with that frame's camera axes. Placed on the hand, not at the camera, it keeps a
// pose's position error from growing with the rotation error times the camera's distance.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "amb/amb.h"
#include "amb/host/camera.hpp"
#include "hand_pose_source.hpp"
#include "amb/host/libcore_component.hpp"
#include "constant_velocity.hpp"
#include "point_cloud_ply.hpp"

namespace amb::host {

struct HandTrackerConfig {
    amb_cloud_config cloud{};
    amb_icp_config icp{};
    amb_surfel_model_config surfels{};
    double phi_model_rad = 5.0 * 3.14159265358979323846 / 180.0;
    int rect_padding_px = 10;     // the 2D hand box grows by this much before the 3D box is made
    double near_quantile = 0.02;  // the hand's nearest depth: this quantile of the readings in its box ...
    double near_margin_m = 0.01;  // ... less this margin
    // Beyond the thesis (0: off): a merge adds no point that a reference view (add_static_reference) shows
    // staying where it is while the hand turned (amb_cloud_drop_static, within this tolerance) ...
    double static_tolerance_m = 0.0;
    // ... and waits until the hand has turned this far from one of the views, so that the test can tell.
    double static_baseline_rad = 15.0 * 3.14159265358979323846 / 180.0;
    int static_references = 3;    // views kept, one depth image each
    // Beyond the thesis (false: off): each frame's alignment starts from where the last two tracked poses'
    // motion puts the hand (constant_velocity.hpp), not from the last pose.
    bool predict_motion = true;
};

// The hand's blocks in the image: blocks_x x blocks_y square blocks over the whole image, row by row,
// non-zero where the hand's wave moved them (HandLocation::block_mask).
struct HandBlocks {
    const std::uint8_t *mask = nullptr;
    int blocks_x = 0, blocks_y = 0;
};

// What a saved model needs besides its surfels for tracking to carry on (the models folder's
// hand_model.json): the model's pose in the camera, the 3D box and the hand frame in the model's frame.
struct HandTrackerPose {
    std::array<double, 16> T_cam_model{};  // row-major, as every pose here
    std::array<double, 16> T_model_box{};
    std::array<double, 16> T_model_hand{};
    std::array<double, 3> box_half_size_m{};
};

// The configuration measured best by amb eval hand-model and amb eval tracking, for a camera.
HandTrackerConfig hand_tracker_defaults(const amb_intrinsics &camera, double min_depth_m, double max_depth_m);

class HandTracker {
public:
    static Status make(const HandTrackerConfig &config, std::unique_ptr<HandTracker> &out);

    // blocks (may be null): the first model holds only the points in the hand's blocks.
    Status start(const Frame &frame, const amb_pixel_rect &hand_rect, const HandBlocks *blocks = nullptr);
    // A view the merges test new points against (static_tolerance_m > 0): the frame's depth and the
    // model's pose in it (the frame just tracked). Beyond static_references views: a capacity error.
    Status add_static_reference(const Frame &frame);
    // A model built before (its surfels, and pose() as it was then) instead of start().
    Status restore(const SurfelModelData &surfels, const HandTrackerPose &pose);
    HandTrackerPose pose() const;
    // The surfels, for writing the model.
    SurfelModelData surfels() const;
    // observation.visible is false when the hand is lost; the pose is then kept.
    Status track(const Frame &frame, HandObservation &observation);
    Status merge_if_turned(bool &merged);
    // Merges the last aligned cloud now.
    Status merge();
    // What stays behind while the hand moves: observe_left_behind() counts the frame just tracked as
    // evidence per surfel (stayed at its place, or followed the hand), and remove_left_behind() then removes
    // the surfels that stayed behind. A surfel's place is where it was seen when made, or where
    // mark_places() put it at the current pose (before a joint between the hand and part of its box turns).
    // libcore's amb_surfel_model_mark_places, amb_surfel_model_observe_left_behind and
    // amb_surfel_model_remove_left_behind.
    Status mark_places();
    Status observe_left_behind(const Frame &frame, double tolerance_m);
    Status remove_left_behind(int &removed);

    amb_surfel_model *model() { return model_.handle; }
    const amb_cloud *cloud() const { return cloud_.handle; }
    const amb_cloud_box &box() const { return box_; }
    const amb_icp_result &last_alignment() const { return last_alignment_; }
    const Eigen::Matrix4d &T_cam_model() const { return T_cam_model_; }
    const Eigen::Matrix4d &T_model_hand() const { return T_model_hand_; }
    // The pose the next track() starts from (a prediction, or a known pose).
    void set_pose(const Eigen::Matrix4d &T_cam_model) {
        T_cam_model_ = T_cam_model;
        motion_.reset();
    }
    int merges() const { return merges_; }
    // The most points one frame's cloud has held since make(): how near config.cloud.max_points came.
    int largest_cloud() const { return largest_cloud_; }
    // Its libcore components' memory.
    std::vector<ComponentMemory> memory() const { return {cloud_.footprint, icp_.footprint, model_.footprint}; }

private:
    explicit HandTracker(const HandTrackerConfig &config) : config_(config) {}
    Status cloud_of(const Frame &frame, const amb_cloud_box *box);
    Status drop_static_points();
    bool turned_from_a_reference() const;

    HandTrackerConfig config_;
    LibcoreComponent<amb_cloud> cloud_;
    LibcoreComponent<amb_icp> icp_;
    LibcoreComponent<amb_surfel_model> model_;
    amb_cloud_box box_{};
    Eigen::Matrix4d T_model_box_ = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d T_cam_model_ = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d T_model_hand_ = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d at_last_merge_ = Eigen::Matrix4d::Identity();
    amb_icp_result last_alignment_{};
    struct StaticReference {
        std::vector<std::uint16_t> depth_mm;  // one image, allocated by make()
        Eigen::Matrix4d T_cam_model = Eigen::Matrix4d::Identity();
    };
    std::vector<StaticReference> references_;
    int reference_count_ = 0;
    int merges_ = 0;
    int largest_cloud_ = 0;
    ConstantVelocity motion_;
    bool started_ = false;
};

}  // namespace amb::host
