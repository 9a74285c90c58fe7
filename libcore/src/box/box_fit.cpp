// box_fit.cpp: Eq. 6.5, boxfit = (1 - lambda) edgefit + lambda colourfit.
#include "amb/box/box_fit.hpp"

#include "amb/box/colour_fit.hpp"
#include "amb/box/edge_fit.hpp"

namespace amb {

void BoxFitness::lay_out(MemoryLayout &layout, const amb_box_tracker_config &c, BoxFitness *self) {
    const std::int32_t bins = c.hue_bins * c.saturation_bins;
    SampleHistogram::lay_out(layout, bins, self ? &self->interior_ : nullptr);
    SampleHistogram::lay_out(layout, bins, self ? &self->exterior_ : nullptr);
    ReferenceHistogram::lay_out(layout, bins, self ? &self->box_colour_ : nullptr);
    if (!self) return;
    self->bins_.set(c.hue_bins, c.saturation_bins);
    self->search_distance_m_ = c.search_distance_m;
    self->lambda_ = c.lambda;
    self->eta_ = c.eta;
    self->subpixel_edges_ = c.subpixel_edges != 0;
}

const Eigen::Matrix4d *BoxFitness::face_poses(const BoxModel &model, const Eigen::Matrix4d &T_cam_box,
                                              const double *hinge_angles_rad) {
    model.face_transforms(hinge_angles_rad, face_poses_);
    for (std::int32_t f = 0; f < model.face_count(); ++f) face_poses_[f] = T_cam_box * face_poses_[f];
    return face_poses_;
}

amb_box_fitness BoxFitness::evaluate(const BoxModel &model, const BoxImages &images, const Eigen::Matrix4d &T_cam_box,
                                     const double *hinge_angles_rad, std::int32_t stride, amb_box_edge_match *matches) {
    const Eigen::Matrix4d *poses = face_poses(model, T_cam_box, hinge_angles_rad);
    const EdgeFit edge = edge_fit(model, poses, images, search_distance_m_, subpixel_edges_, stride, matches);
    sample_colours(model, poses, images, bins_, stride, interior_, exterior_);
    const ColourFit colour = colour_fit(box_colour_, interior_, exterior_, eta_);
    amb_box_fitness f{};
    f.edge = edge.fit;
    f.colour = colour.fit;
    // Eq. 6.5
    f.box = (1.0 - lambda_) * edge.fit + lambda_ * colour.fit;
    f.edge_points_seen = edge.seen;
    f.interior_samples_seen = colour.interior_seen;
    f.exterior_samples_seen = colour.exterior_seen;
    return f;
}

void BoxFitness::learn_colour(const BoxModel &model, const BoxImages &images, const Eigen::Matrix4d &T_cam_box,
                              const double *hinge_angles_rad) {
    sample_colours(model, face_poses(model, T_cam_box, hinge_angles_rad), images, bins_, 1, interior_, exterior_);
    box_colour_.add(interior_);
}

}  // namespace amb
