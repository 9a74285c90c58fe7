// surfel_model.hpp: the fixed-capacity surfel model and its merge rules (Sec. 4.2.3.2).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "amb/cloud/depth_cloud.hpp"
#include "amb/cloud/rigid_transform.hpp"
#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/surfel.h"

namespace amb {

// Eq. 4.8: the radius of a disc at depth z with normal n that covers one pixel of a camera of focal length f:
// r = z / (sqrt(2) f n . n_image). Grazing views are clamped at n . n_image = 1/4.
float surfel_radius(float depth_m, float normal_dot_axis, float focal_px);

class SurfelModel {
public:
    using Config = amb_surfel_model_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, SurfelModel *self);
    explicit SurfelModel(const Config &config) : config_(config) {}

    int start(const DepthCloud &cloud, const Matrix4 &T_cam_model, amb_surfel_merge_stats &stats);
    int merge(const DepthCloud &cloud, const Matrix4 &T_cam_model, amb_surfel_merge_stats &stats);
    int mark_places(const Matrix4 &T_cam_model);
    int observe_left_behind(const amb_depth_image &depth, const Matrix4 &T_cam_now, double tolerance_m);
    std::int32_t remove_left_behind();
    int set(std::int32_t count, const float *positions, const float *normals, const float *radii,
            const std::uint8_t *colours, const std::int32_t *confirmations);

    std::int32_t count() const { return count_; }
    const float *positions() const { return positions_; }
    const float *normals() const { return normals_; }
    const float *radii() const { return radii_; }
    const std::uint8_t *colours() const { return colours_; }
    const std::int32_t *confirmations() const { return confirmations_; }
    amb_oriented_points points() const { return {positions_, normals_, count_}; }
    const char *last_error() const { return error_.c_str(); }

private:
    // Writes point j of the cloud (camera frame) into surfel i (model frame) as a new observation.
    void make_surfel(std::int32_t i, const DepthCloud &cloud, std::int32_t j, const Matrix4 &T_model_cam);
    void observe_again(std::int32_t i, const DepthCloud &cloud, std::int32_t j, const Matrix4 &T_model_cam);
    std::int32_t remove_unconfirmed();
    // Removes the surfels i for which drop(i) holds, keeping the others in order; returns how many went.
    template <class Drop>
    std::int32_t remove_where(Drop drop);

    Config config_;
    ErrorText error_;
    std::int32_t count_ = 0;
    std::int32_t merges_ = 0;  // merges since start: the clock of the confirmation window
    // Per surfel, capacity long.
    float *positions_ = nullptr;
    float *normals_ = nullptr;
    float *radii_ = nullptr;
    std::uint8_t *colours_ = nullptr;
    std::int32_t *confirmations_ = nullptr;
    std::int32_t *created_at_ = nullptr;  // merges_ when made
    float *colour_view_ = nullptr;        // normal . camera axis of the view the colour came from
    float *place_positions_ = nullptr;  // camera frame: where surfel i was seen when made, or mark_places put it
    float *place_normals_ = nullptr;
    std::int32_t *stayed_votes_ = nullptr;    // frames that showed surfel i at its place (observe_left_behind)
    std::int32_t *followed_votes_ = nullptr;  // frames that showed it where the model now puts it
    // Per point of a cloud, max_points long: projective matching.
    float *nearest_depth_ = nullptr;
    std::int32_t *surfel_of_point_ = nullptr;
};

}  // namespace amb

struct amb_surfel_model : amb::SurfelModel {
    using SurfelModel::SurfelModel;
};
