// box_tracker.cpp: the tracker's memory and checks, colour learning, fitness, and frame-to-frame tracking
// (Eq. 6.10-6.14) with DIRECT-L, in full or planar mode (Sec. 6.4.4.4).
#include "amb/box/box_tracker.hpp"

#include <cmath>
#include <new>

#include "amb/box/projection.hpp"
#include "amb/box/se3.hpp"
#include "amb/cloud/rigid_transform.hpp"
#include "amb/core/image_checks.hpp"

namespace amb {
namespace {

constexpr std::int32_t kMaxTrackDimensions = 6 + AMB_BOX_MAX_HINGES;
constexpr std::int32_t kMinTopLevelSidePx = 8;
// A planar step (Sec. 6.4.4.4) ends once the rectangle of its best state has every side at most 3^-4 of the
// search box: with the hinge tests' ranges 0.1 mm, 0.04 degrees and 0.17 degrees of hinge, finer than a
// pixel. Over a recorded bend this ends a step after about 90 of its 300 evaluations with the same error
// against the truth. Full steps (the search's refinement) spend their whole budget.
constexpr double kPlanarMinSide = 1.0 / 81.0;

amb_direct_config direct_config(const amb_box_tracker_config &c) { return {kMaxTrackDimensions, c.max_evaluations}; }

// A track step's parameters: alpha (Eq. 6.14) and the hinge angle changes (Eq. 6.12).
struct Motion {
    Vector6 alpha = Vector6::Zero();
    double hinge_change[AMB_BOX_MAX_HINGES] = {};
};

std::int32_t track_dimensions(const amb_box_track_options &o, std::int32_t hinges) {
    if (o.mode == AMB_BOX_TRACK_FULL) return 6 + hinges;
    return 3 + (o.planar_hinge >= 0 ? 1 : 0);
}

Motion motion_of(const double *x, const amb_box_track_options &o, std::int32_t hinges) {
    Motion m;
    if (o.mode == AMB_BOX_TRACK_FULL) {
        for (int i = 0; i < 6; ++i) m.alpha[i] = x[i];
        for (std::int32_t h = 0; h < hinges; ++h) m.hinge_change[h] = x[6 + h];
        return m;
    }
    // Sec. 6.4.4.4: motion in the plane of the box (along its x and y, about its z) and one hinge.
    m.alpha[0] = x[0];
    m.alpha[1] = x[1];
    m.alpha[5] = x[2];
    if (o.planar_hinge >= 0) m.hinge_change[o.planar_hinge] = x[3];
    return m;
}

}  // namespace

int BoxTracker::check_config(const Config &c, ErrorText &why) {
    const amb_intrinsics &k = c.camera;
    if (k.width <= 0 || k.height <= 0)
        return why.fail(AMB_E_INVALID_ARGUMENT, "camera size %dx%d must be positive", k.width, k.height);
    if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.fx) || !std::isfinite(k.fy))
        return why.fail(AMB_E_INVALID_ARGUMENT, "focal lengths fx=%g fy=%g must be > 0", k.fx, k.fy);
    if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) return why.fail(AMB_E_INVALID_ARGUMENT, "principal point must be finite");
    if (c.hue_bins < 1 || c.hue_bins > 180 || c.saturation_bins < 1 || c.saturation_bins > 256)
        return why.fail(AMB_E_INVALID_ARGUMENT, "hue_bins %d must be in [1, 180] and saturation_bins %d in [1, 256]",
                        c.hue_bins, c.saturation_bins);
    if (!(c.search_distance_m > 0) || !std::isfinite(c.search_distance_m))
        return why.fail(AMB_E_INVALID_ARGUMENT, "search_distance_m %g must be > 0", c.search_distance_m);
    if (c.subpixel_edges != 0 && c.subpixel_edges != 1)
        return why.fail(AMB_E_INVALID_ARGUMENT, "subpixel_edges %d must be 0 or 1", c.subpixel_edges);
    if (!(c.lambda >= 0 && c.lambda <= 1)) return why.fail(AMB_E_INVALID_ARGUMENT, "lambda %g must be in [0, 1]", c.lambda);
    if (!(c.eta >= 0) || !std::isfinite(c.eta)) return why.fail(AMB_E_INVALID_ARGUMENT, "eta %g must be >= 0", c.eta);
    if (c.max_evaluations < 1) return why.fail(AMB_E_INVALID_ARGUMENT, "max_evaluations %d must be >= 1", c.max_evaluations);
    if (c.pyramid_levels < 1 || c.pyramid_levels > ImagePyramid::kMaxLevels)
        return why.fail(AMB_E_INVALID_ARGUMENT, "pyramid_levels %d must be in [1, %d]", c.pyramid_levels,
                        ImagePyramid::kMaxLevels);
    if ((k.width >> (c.pyramid_levels - 1)) < kMinTopLevelSidePx || (k.height >> (c.pyramid_levels - 1)) < kMinTopLevelSidePx)
        return why.fail(AMB_E_INVALID_ARGUMENT, "%d pyramid levels leave a top level smaller than %d pixels", c.pyramid_levels,
                        kMinTopLevelSidePx);
    if (c.max_candidates < 1) return why.fail(AMB_E_INVALID_ARGUMENT, "max_candidates %d must be >= 1", c.max_candidates);
    return AMB_OK;
}

void BoxTracker::lay_out(MemoryLayout &layout, const Config &c, BoxTracker *self) {
    BoxFitness::lay_out(layout, c, self ? &self->fitness_ : nullptr);
    const amb_direct_config dc = direct_config(c);
    DirectL *direct = layout.take<DirectL>(1);
    if (self) direct = new (direct) DirectL(dc);
    DirectL::lay_out(layout, dc, self ? direct : nullptr);
    ImagePyramid::lay_out(layout, c.camera, c.pyramid_levels, self ? &self->pyramid_ : nullptr);
    Candidate *candidates = layout.take<Candidate>(static_cast<std::size_t>(c.max_candidates));
    Candidate *next = layout.take<Candidate>(static_cast<std::size_t>(c.max_candidates));
    if (!self) return;
    self->direct_ = direct;
    self->candidates_ = candidates;
    self->next_candidates_ = next;
}

int BoxTracker::check_frame(const amb_box_frame &f) {
    if (!f.edges || !f.gradient_x || !f.gradient_y || !f.hue_saturation)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "a frame image (edges, gradients or hue_saturation) is NULL");
    return check_image(f.edges, f.width, f.height, f.stride, f.width, config_.camera.width, config_.camera.height,
                       "frame", error_);
}

int BoxTracker::check_state(const BoxModel &model, const amb_box_state &s) {
    if (model.edge_point_count() == 0) return error_.fail(AMB_E_STATE, "the model has no outline");
    if (!is_rigid_transform(transform_from_row_major(s.T_cam_box)))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "state T_cam_box is not a rigid transform");
    for (std::int32_t h = 0; h < model.hinge_count(); ++h)
        if (!std::isfinite(s.hinge_angles_rad[h]))
            return error_.fail(AMB_E_INVALID_ARGUMENT, "state hinge angle %d is not finite", h);
    return AMB_OK;
}

int BoxTracker::check_track_options(const BoxModel &model, const amb_box_track_options &o) {
    if (o.mode != AMB_BOX_TRACK_FULL && o.mode != AMB_BOX_TRACK_PLANAR)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "track mode %d is neither FULL (0) nor PLANAR (1)", o.mode);
    if (o.mode == AMB_BOX_TRACK_PLANAR && (o.planar_hinge < -1 || o.planar_hinge >= model.hinge_count()))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "planar_hinge %d must be -1 or one of the model's %d hinges", o.planar_hinge,
                           model.hinge_count());
    if (!(o.max_translation_m > 0) || !(o.max_rotation_rad > 0) || !(o.max_hinge_change_rad > 0) ||
        !std::isfinite(o.max_translation_m + o.max_rotation_rad + o.max_hinge_change_rad))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "the track ranges (%g m, %g rad, %g rad) must be finite and > 0",
                           o.max_translation_m, o.max_rotation_rad, o.max_hinge_change_rad);
    if (o.max_evaluations < 1 || o.max_evaluations > config_.max_evaluations)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "max_evaluations %d must be in [1, the config's %d]", o.max_evaluations,
                           config_.max_evaluations);
    return AMB_OK;
}

int BoxTracker::learn_colour(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state) {
    if (int status = check_frame(frame); status != AMB_OK) return status;
    if (int status = check_state(model, state); status != AMB_OK) return status;
    fitness_.learn_colour(model, BoxImages::of(frame, config_.camera), transform_from_row_major(state.T_cam_box),
                          state.hinge_angles_rad);
    error_.clear();
    return AMB_OK;
}

int BoxTracker::fitness(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state, amb_box_fitness &out) {
    if (int status = check_frame(frame); status != AMB_OK) return status;
    if (int status = check_state(model, state); status != AMB_OK) return status;
    out = fitness_.evaluate(model, BoxImages::of(frame, config_.camera), transform_from_row_major(state.T_cam_box),
                            state.hinge_angles_rad, 1);
    error_.clear();
    return AMB_OK;
}

void BoxTracker::moved_state(const BoxModel &model, const amb_box_state &state, const amb_box_track_options &options,
                             const double *x, Eigen::Matrix4d &T_cam_box, double *hinge_angles_rad) {
    const Motion m = motion_of(x, options, model.hinge_count());
    // Eq. 6.11: E_t+1 = E_t M, M = exp(sum alpha_i G_i); Eq. 6.12: theta_t+1 = theta_t + dtheta.
    T_cam_box = transform_from_row_major(state.T_cam_box) * se3_exp(m.alpha);
    for (std::int32_t h = 0; h < model.hinge_count(); ++h) hinge_angles_rad[h] = state.hinge_angles_rad[h] + m.hinge_change[h];
}

void BoxTracker::track_on(const BoxModel &model, const BoxImages &images, amb_box_state &state,
                          const amb_box_track_options &options, amb_box_track_result &result) {
    const std::int32_t dimensions = track_dimensions(options, model.hinge_count());
    // The search box around no motion, which DIRECT-L evaluates first.
    double lower[kMaxTrackDimensions], upper[kMaxTrackDimensions], x[kMaxTrackDimensions];
    for (std::int32_t i = 0; i < dimensions; ++i) {
        const bool hinge = options.mode == AMB_BOX_TRACK_FULL ? i >= 6 : i == 3;
        const bool translation = options.mode == AMB_BOX_TRACK_FULL ? i < 3 : i < 2;
        upper[i] = hinge ? options.max_hinge_change_rad : translation ? options.max_translation_m : options.max_rotation_rad;
        lower[i] = -upper[i];
    }
    struct TrackObjective {
        BoxFitness &fitness;
        const BoxModel &model;
        const BoxImages &images;
        const amb_box_state &from;
        const amb_box_track_options &options;
        amb_box_fitness best{};
        bool evaluated = false;
        double operator()(const double *x, std::int32_t) {
            Eigen::Matrix4d T;
            double theta[AMB_BOX_MAX_HINGES];
            moved_state(model, from, options, x, T, theta);
            const amb_box_fitness f = fitness.evaluate(model, images, T, theta, 1);
            if (!evaluated || f.box > best.box) best = f;
            evaluated = true;
            return -f.box;  // Eq. 6.10 maximises boxfit
        }
    } objective{fitness_, model, images, state, options};
    // boxfit cannot exceed 1: a perfect fit ends the search.
    const double min_side = options.mode == AMB_BOX_TRACK_PLANAR ? kPlanarMinSide : 0.0;
    const amb_direct_options search{options.max_evaluations, -1.0, min_side, 0.0};
    amb_direct_result found{};
    direct_->minimise(amb::Objective::of(objective), dimensions, lower, upper, search, x, found);
    Eigen::Matrix4d T;
    moved_state(model, state, options, x, T, state.hinge_angles_rad);
    transform_to_row_major(T, state.T_cam_box);
    result.fitness = objective.best;
    result.evaluations = found.evaluations;
}

int BoxTracker::motion_fitness(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state,
                               const amb_box_track_options &options, const double *x, std::int32_t dimensions,
                               amb_box_fitness &out) {
    if (int status = check_frame(frame); status != AMB_OK) return status;
    if (int status = check_state(model, state); status != AMB_OK) return status;
    if (int status = check_track_options(model, options); status != AMB_OK) return status;
    if (!x || dimensions != track_dimensions(options, model.hinge_count()))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "x must hold the %d values this mode searches, not %d",
                           track_dimensions(options, model.hinge_count()), dimensions);
    Eigen::Matrix4d T;
    double theta[AMB_BOX_MAX_HINGES];
    moved_state(model, state, options, x, T, theta);
    out = fitness_.evaluate(model, BoxImages::of(frame, config_.camera), T, theta, 1);
    error_.clear();
    return AMB_OK;
}

int BoxTracker::track(const BoxModel &model, const amb_box_frame &frame, amb_box_state &state,
                      const amb_box_track_options &options, amb_box_track_result &result) {
    if (int status = check_frame(frame); status != AMB_OK) return status;
    if (int status = check_state(model, state); status != AMB_OK) return status;
    if (int status = check_track_options(model, options); status != AMB_OK) return status;
    track_on(model, BoxImages::of(frame, config_.camera), state, options, result);
    error_.clear();
    return AMB_OK;
}

int BoxTracker::edge_matches(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state,
                             amb_box_edge_match *matches, std::int32_t capacity) {
    if (int status = check_frame(frame); status != AMB_OK) return status;
    if (int status = check_state(model, state); status != AMB_OK) return status;
    if (!matches || capacity < model.edge_point_count())
        return error_.fail(AMB_E_CAPACITY, "room for %d matches, the model has %d edge points", matches ? capacity : 0,
                           model.edge_point_count());
    fitness_.evaluate(model, BoxImages::of(frame, config_.camera), transform_from_row_major(state.T_cam_box),
                      state.hinge_angles_rad, 1, matches);
    error_.clear();
    return AMB_OK;
}

int BoxTracker::colour_samples(const BoxModel &model, const amb_box_state &state, double *interior_uv,
                               std::int32_t interior_capacity, std::int32_t &interior_count, double *exterior_uv,
                               std::int32_t exterior_capacity, std::int32_t &exterior_count) {
    if (int status = check_state(model, state); status != AMB_OK) return status;
    if (!interior_uv || !exterior_uv || interior_capacity < model.interior_sample_count() ||
        exterior_capacity < model.edge_point_count())
        return error_.fail(AMB_E_CAPACITY, "room for %d interior and %d exterior samples; the model has %d and %d",
                           interior_uv ? interior_capacity : 0, exterior_uv ? exterior_capacity : 0,
                           model.interior_sample_count(), model.edge_point_count());
    const Eigen::Matrix4d *poses =
        fitness_.face_poses(model, transform_from_row_major(state.T_cam_box), state.hinge_angles_rad);
    const amb_intrinsics &k = config_.camera;
    auto inside = [&](double u, double v) { return u >= -0.5 && v >= -0.5 && u < k.width - 0.5 && v < k.height - 0.5; };
    interior_count = exterior_count = 0;
    ProjectedPoint p;
    for (std::int32_t s = 0; s < model.interior_sample_count(); ++s) {
        const double *at = model.local_interior_samples() + 2 * s;
        if (!FacePlane::of(poses[model.interior_sample_faces()[s]]).project(k, at[0], at[1], p) || !inside(p.u, p.v)) continue;
        interior_uv[2 * interior_count] = p.u;
        interior_uv[2 * interior_count++ + 1] = p.v;
    }
    for (std::int32_t i = 0; i < model.edge_point_count(); ++i) {
        const double *at = model.local_exterior_samples() + 2 * i;
        if (!FacePlane::of(poses[model.edge_point_faces()[i]]).project(k, at[0], at[1], p) || !inside(p.u, p.v)) continue;
        exterior_uv[2 * exterior_count] = p.u;
        exterior_uv[2 * exterior_count++ + 1] = p.v;
    }
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
