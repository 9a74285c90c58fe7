// box_fit.hpp: boxfit (Eq. 6.5), the fitness of a box state in one level of a frame, with the colour
// histograms it needs: the box's own (learned) and those of one evaluation's samples.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "amb/box.h"
#include "amb/box/box_images.hpp"
#include "amb/box/box_model.hpp"
#include "amb/box/colour_histogram.hpp"
#include "amb/core/memory_layout.hpp"

namespace amb {

class BoxFitness {
public:
    // Room for the histograms of hue_bins * saturation_bins bins.
    static void lay_out(MemoryLayout &layout, const amb_box_tracker_config &config, BoxFitness *self);

    // Eq. 6.5 for the state (T_cam_box, hinge_angles_rad), every stride-th point and sample taking part;
    // matches (may be null) receives Eq. 6.6's matches.
    amb_box_fitness evaluate(const BoxModel &model, const BoxImages &images, const Eigen::Matrix4d &T_cam_box,
                             const double *hinge_angles_rad, std::int32_t stride, amb_box_edge_match *matches = nullptr);
    // Adds the colours of the interior samples of a known state to the box's histogram B.
    void learn_colour(const BoxModel &model, const BoxImages &images, const Eigen::Matrix4d &T_cam_box,
                      const double *hinge_angles_rad);
    void clear_colour() { box_colour_.clear(); }
    const double *colour_histogram() const { return box_colour_.counts(); }
    // U(b, f) of every face: T_cam_box times the face's transform for the hinge angles.
    const Eigen::Matrix4d *face_poses(const BoxModel &model, const Eigen::Matrix4d &T_cam_box,
                                      const double *hinge_angles_rad);

private:
    ColourBins bins_;
    SampleHistogram interior_, exterior_;
    ReferenceHistogram box_colour_;
    double search_distance_m_ = 0.0, lambda_ = 0.0, eta_ = 0.0;
    bool subpixel_edges_ = false;
    Eigen::Matrix4d face_poses_[BoxModel::kMaxFaces];
};

}  // namespace amb
