// box_tracker.hpp: frame-to-frame tracking of a box model (Eq. 6.10-6.14) with DIRECT-L, its planar mode
// (Sec. 6.4.4.4) and the pyramid search that starts it (Sec. 6.4.3); see amb/box.h.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "amb/box.h"
#include "amb/box/box_fit.hpp"
#include "amb/box/box_model.hpp"
#include "amb/box/image_pyramid.hpp"
#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/optim/direct_l.hpp"

namespace amb {

class BoxTracker {
public:
    using Config = amb_box_tracker_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, BoxTracker *self);
    explicit BoxTracker(const Config &config) : config_(config) {}

    void clear_colour() { fitness_.clear_colour(); }
    int learn_colour(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state);
    const double *colour_histogram() const { return fitness_.colour_histogram(); }
    int fitness(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state, amb_box_fitness &out);
    int track(const BoxModel &model, const amb_box_frame &frame, amb_box_state &state,
              const amb_box_track_options &options, amb_box_track_result &result);
    int motion_fitness(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state,
                       const amb_box_track_options &options, const double *x, std::int32_t dimensions,
                       amb_box_fitness &out);
    int initialise(const BoxModel &model, const amb_box_frame &frame, amb_box_state &state,
                   const amb_box_search_options &search, const amb_box_track_options &refine,
                   amb_box_track_result &result);
    int edge_matches(const BoxModel &model, const amb_box_frame &frame, const amb_box_state &state,
                     amb_box_edge_match *matches, std::int32_t capacity);
    int colour_samples(const BoxModel &model, const amb_box_state &state, double *interior_uv,
                       std::int32_t interior_capacity, std::int32_t &interior_count, double *exterior_uv,
                       std::int32_t exterior_capacity, std::int32_t &exterior_count);
    const char *last_error() const { return error_.c_str(); }

private:
    // A state of the initial search: offsets from the guess and the fitness there.
    struct Candidate {
        double offset[4];  // x, y, z (metres, camera frame) and the rotation about the camera axis (rad)
        double fitness;
    };

    int check_frame(const amb_box_frame &frame);
    int check_state(const BoxModel &model, const amb_box_state &state);
    int check_track_options(const BoxModel &model, const amb_box_track_options &options);
    int check_search(const BoxModel &model, const amb_box_state &guess, const amb_box_search_options &search);
    // Eq. 6.11-6.12: the state a step with search parameters x reaches from state.
    static void moved_state(const BoxModel &model, const amb_box_state &state, const amb_box_track_options &options,
                            const double *x, Eigen::Matrix4d &T_cam_box, double *hinge_angles_rad);
    // Eq. 6.10-6.14 on the full-resolution images.
    void track_on(const BoxModel &model, const BoxImages &images, amb_box_state &state,
                  const amb_box_track_options &options, amb_box_track_result &result);
    // The search steps of pyramid level l: a pixel of that level at the guess's depth and the box's radius.
    void search_steps(const BoxModel &model, double depth_m, std::int32_t level, double steps[4]) const;
    double candidate_fitness(const BoxModel &model, const amb_box_state &guess, const double offset[4],
                             std::int32_t level);
    static void keep_best(Candidate *kept, std::int32_t &count, std::int32_t capacity, const Candidate &c);

    Config config_;
    ErrorText error_;
    BoxFitness fitness_;
    DirectL *direct_ = nullptr;
    ImagePyramid pyramid_;
    Candidate *candidates_ = nullptr;       // max_candidates
    Candidate *next_candidates_ = nullptr;  // max_candidates
};

}  // namespace amb

struct amb_box_tracker : amb::BoxTracker {
    using BoxTracker::BoxTracker;
};
