// edge_fit.hpp: the directional chamfer fitness of Eq. 6.6 (Liu et al. 2010, as Sec. 6.4.2.2 uses it).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "amb/box.h"
#include "amb/box/box_images.hpp"
#include "amb/box/box_model.hpp"

namespace amb {

struct EdgeFit {
    double fit = 0.0;         // Eq. 6.6
    std::int32_t seen = 0;    // V
};

// face_poses: U(b, f) of every face in the camera frame; subpixel: refine d_i across the edge pixel found
// (beyond the thesis). Every stride-th edge point takes part (the pyramid's coarse levels use fewer).
// matches (may be null) receives what each edge point found.
EdgeFit edge_fit(const BoxModel &model, const Eigen::Matrix4d *face_poses, const BoxImages &images,
                 double search_distance_m, bool subpixel, std::int32_t stride, amb_box_edge_match *matches);

}  // namespace amb
