// initial_search.cpp: Sec. 6.4.3, the exhaustive search over x, y, z and the rotation about the camera axis
// on an image pyramid, then one round of tracking.
#include <cmath>

#include "amb/box/box_tracker.hpp"
#include "amb/cloud/rigid_transform.hpp"

namespace amb {
namespace {

constexpr std::int32_t kNeighbours = 81;  // 3^4: -1, 0, +1 step on each of the four searched values

Eigen::Matrix4d candidate_pose(const amb_box_state &guess, const double offset[4]) {
    Eigen::Matrix4d T = transform_from_row_major(guess.T_cam_box);
    const double c = std::cos(offset[3]), s = std::sin(offset[3]);
    Eigen::Matrix3d about_camera_axis;
    about_camera_axis << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
    T.topLeftCorner<3, 3>() = about_camera_axis * T.topLeftCorner<3, 3>();
    for (int i = 0; i < 3; ++i) T(i, 3) += offset[i];
    return T;
}

std::int32_t steps_within(double half_range, double step) {
    return half_range > 0.0 ? static_cast<std::int32_t>(std::ceil(half_range / step)) : 0;
}

}  // namespace

void BoxTracker::search_steps(const BoxModel &model, double depth_m, std::int32_t level, double steps[4]) const {
    // One pixel of the level: sideways at the box's depth; in depth and in rotation, at the box's rim.
    const double pixel = std::ldexp(1.0, level) / config_.camera.fx, radius = model.radius_m();
    steps[0] = steps[1] = pixel * depth_m;
    steps[2] = pixel * depth_m * depth_m / radius;
    steps[3] = pixel * depth_m / radius;
}

double BoxTracker::candidate_fitness(const BoxModel &model, const amb_box_state &guess, const double offset[4],
                                     std::int32_t level) {
    return fitness_
        .evaluate(model, pyramid_.level(level), candidate_pose(guess, offset), guess.hinge_angles_rad,
                  static_cast<std::int32_t>(1) << level)
        .box;
}

void BoxTracker::keep_best(Candidate *kept, std::int32_t &count, std::int32_t capacity, const Candidate &c) {
    if (count < capacity) {
        kept[count++] = c;
        return;
    }
    std::int32_t worst = 0;
    for (std::int32_t i = 1; i < count; ++i)
        if (kept[i].fitness < kept[worst].fitness) worst = i;
    if (c.fitness > kept[worst].fitness) kept[worst] = c;
}

int BoxTracker::check_search(const BoxModel &model, const amb_box_state &guess, const amb_box_search_options &s) {
    if (!(s.half_range_xy_m >= 0) || !(s.half_range_z_m >= 0) || !(s.half_range_rotation_rad >= 0) ||
        !std::isfinite(s.half_range_xy_m + s.half_range_z_m + s.half_range_rotation_rad) || !std::isfinite(s.min_fitness))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "search ranges and min_fitness must be finite, the ranges >= 0");
    if (!(guess.T_cam_box[11] > 0)) return error_.fail(AMB_E_INVALID_ARGUMENT, "the guess is not in front of the camera");
    if (model.radius_m() <= 0) return error_.fail(AMB_E_STATE, "the model has no outline");
    double steps[4];
    search_steps(model, guess.T_cam_box[11], pyramid_.levels() - 1, steps);
    const double grid = (2.0 * steps_within(s.half_range_xy_m, steps[0]) + 1) * (2.0 * steps_within(s.half_range_xy_m, steps[1]) + 1) *
                        (2.0 * steps_within(s.half_range_z_m, steps[2]) + 1) *
                        (2.0 * steps_within(s.half_range_rotation_rad, steps[3]) + 1);
    const double needed = grid + static_cast<double>(pyramid_.levels() - 1) * kNeighbours * config_.max_candidates;
    if (needed > s.max_evaluations)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "the search needs %.0f evaluations, more than max_evaluations %d", needed,
                           s.max_evaluations);
    return AMB_OK;
}

int BoxTracker::initialise(const BoxModel &model, const amb_box_frame &frame, amb_box_state &state,
                           const amb_box_search_options &search, const amb_box_track_options &refine,
                           amb_box_track_result &result) {
    if (int status = check_frame(frame); status != AMB_OK) return status;
    if (int status = check_state(model, state); status != AMB_OK) return status;
    if (int status = check_track_options(model, refine); status != AMB_OK) return status;
    if (int status = check_search(model, state, search); status != AMB_OK) return status;
    pyramid_.build(BoxImages::of(frame, config_.camera));
    const double depth = state.T_cam_box[11];
    const std::int32_t top = pyramid_.levels() - 1;
    std::int32_t evaluations = 0, kept = 0;

    // The top of the pyramid: every state of the grid; those with c >= c_min go on.
    double steps[4];
    search_steps(model, depth, top, steps);
    const std::int32_t nx = steps_within(search.half_range_xy_m, steps[0]), nz = steps_within(search.half_range_z_m, steps[2]);
    const std::int32_t nr = steps_within(search.half_range_rotation_rad, steps[3]);
    for (std::int32_t ix = -nx; ix <= nx; ++ix)
        for (std::int32_t iy = -nx; iy <= nx; ++iy)
            for (std::int32_t iz = -nz; iz <= nz; ++iz)
                for (std::int32_t ir = -nr; ir <= nr; ++ir) {
                    Candidate c{{ix * steps[0], iy * steps[1], iz * steps[2], ir * steps[3]}, 0.0};
                    c.fitness = candidate_fitness(model, state, c.offset, top);
                    ++evaluations;
                    if (c.fitness >= search.min_fitness) keep_best(candidates_, kept, config_.max_candidates, c);
                }
    if (kept == 0)
        return error_.fail(AMB_E_LOST, "no state of the search reaches min_fitness %g at the top of the pyramid",
                           search.min_fitness);
    // Each finer level searches around what the coarser one kept, at its own (half) steps.
    for (std::int32_t level = top - 1; level >= 0; --level) {
        search_steps(model, depth, level, steps);
        std::int32_t next = 0;
        for (std::int32_t k = 0; k < kept; ++k)
            for (std::int32_t n = 0; n < kNeighbours; ++n) {
                Candidate c = candidates_[k];
                for (std::int32_t d = 0, code = n; d < 4; ++d, code /= 3) c.offset[d] += (code % 3 - 1) * steps[d];
                c.fitness = candidate_fitness(model, state, c.offset, level);
                ++evaluations;
                keep_best(next_candidates_, next, config_.max_candidates, c);
            }
        Candidate *swap = candidates_;
        candidates_ = next_candidates_;
        next_candidates_ = swap;
        kept = next;
    }
    std::int32_t best = 0;
    for (std::int32_t k = 1; k < kept; ++k)
        if (candidates_[k].fitness > candidates_[best].fitness) best = k;
    transform_to_row_major(candidate_pose(state, candidates_[best].offset), state.T_cam_box);
    // Sec. 6.4.3: the pose found is refined by a round of tracking.
    track_on(model, pyramid_.level(0), state, refine, result);
    result.evaluations += evaluations;
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
