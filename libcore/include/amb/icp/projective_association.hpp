// projective_association.hpp: matching model points to a depth frame's points by projection (Sec. 4.2.3.1).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "amb/cloud.h"
#include "amb/cloud/depth_cloud.hpp"

namespace amb {

// The model in the camera frame: R_cam_model and t_cam_model applied to model points and normals.
struct ModelPose {
    Eigen::Matrix3f rotation;
    Eigen::Vector3f translation;
    Eigen::Vector3f position(const amb_oriented_points &model, std::int32_t i) const {
        return rotation * Eigen::Map<const Eigen::Vector3f>(model.positions + 3 * i) + translation;
    }
    Eigen::Vector3f normal(const amb_oriented_points &model, std::int32_t i) const {
        return rotation * Eigen::Map<const Eigen::Vector3f>(model.normals + 3 * i);
    }
};

// Where the model point matched to each frame point projects: the pixel coordinates u, v (pixel centres
// at integers).
struct Projections {
    float *u;
    float *v;
};

// For each point j of the frame, model_of_point[j] is the model point matched to it or -1, nearest_depth[j]
// that model point's depth and projections (when not null) where it projects: every model point whose normal
// faces the camera is projected to its pixel, and of those landing on one point's pixel the nearest wins (a
// z-buffer), O(M). Only every stride-th model point takes part (1: all). The arrays hold frame.size()
// entries. Returns the number of model points taking part that faced the camera and projected into the
// image.
std::int32_t associate_projectively(const amb_oriented_points &model, const ModelPose &pose, const DepthCloud &frame,
                                    float *nearest_depth, std::int32_t *model_of_point, const Projections *projections,
                                    std::int32_t stride = 1);

// The projections of the matches in model_of_point (as associate_projectively left them) for a new pose, the
// matches kept: for the motions of a fraction of a pixel near convergence, which leave them as they are.
void reproject_matches(const amb_oriented_points &model, const ModelPose &pose, const DepthCloud &frame,
                       const std::int32_t *model_of_point, const Projections &projections);

// The frame's surface at image position (u, v): the bilinear interpolation of the points and normals of the
// four pixels around it. False, leaving point and normal alone, unless all four pixels hold points.
bool interpolate_frame(const DepthCloud &frame, float u, float v, Eigen::Vector3f &point, Eigen::Vector3f &normal);

}  // namespace amb
