// hinge_exploration.hpp: one test of a potential hinge (Sec. 6.4.4.2-6.4.4.4), fed as it happens.
//
// The caller has put the box where the hinge lies on the ideal hinge line (hinge_placement.hpp), holds it
// with one arm, found it in the front camera (the pyramid search and a round of tracking) and plays the
// recorded test motion with the other arm. Every force sample goes to on_force(), which says when to stop
// the motion (the haptic test); every camera frame goes to on_frame(), which tracks the box in planar mode
// with the tested hinge free and records the frame. finish() decides:
//   - absent: the haptic test failed, there is no hinge;
//   - present: the effort stayed near the baseline and boxfit stayed above zeta_v (after a moving average
//     of visual_window frames): the hinge is where it was tested;
//   - moved: boxfit fell below zeta_v, so the hinge exists but elsewhere; Eq. 6.15 finds where.
// With always_refine, Eq. 6.15 searches every hinge found present, whatever its fit (as the thesis's second
// experiment refined hinges placed wrongly on purpose).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "amb/amb.h"
#include "amb/host/status.hpp"
#include "haptic_test.hpp"
#include "recorded_frames.hpp"

namespace amb::host {

struct ExplorationSettings {
    HapticSettings haptic;
    double zeta_v = 0.45;
    int visual_window = 3;
    bool always_refine = false;
    // The planar tracking of each frame (planar_hinge is the tested hinge's, set by begin()).
    amb_box_track_options planar{AMB_BOX_TRACK_PLANAR, -1, 0.004, 0.03, 0.1, 300};
    int max_frames = 60;       // recorded for Eq. 6.15; later frames are tracked but not recorded
    int record_every = 1;      // Eq. 6.15 sums over every record_every-th frame (its cost is one tracking each)
    int refine_max_step = 16;  // edge points
};

struct HingeVerdict {
    enum class Kind { absent, present, moved };
    Kind kind = Kind::absent;
    int first = 0, second = 0;     // the hinge tested, or where Eq. 6.15 moved it
    double lowest_fit = 0.0;       // the lowest smoothed boxfit of the motion
    double worst_excess_n = 0.0;   // of the smoothed effort over the baseline
    int frames = 0;
    int hinges_scored = 0;         // by Eq. 6.15's search
    std::vector<double> fits;      // boxfit of every frame
    std::vector<amb_box_state> states;  // tracked (for a moved hinge: tracked again with it)
    std::vector<int> state_frames;      // the frame of the motion each state is of (0: the first on_frame)
};

class HingeExploration {
public:
    // model and tracker stay the caller's; width x height is the front camera's; baseline_n as HapticTest.
    static Status make(amb_box_model *model, amb_box_tracker *tracker, int width, int height,
                       const std::vector<double> &baseline_n, const ExplorationSettings &settings,
                       std::unique_ptr<HingeExploration> &out);

    // known: hinges already in the model (held flat); tested goes after them. start: the found state.
    Status begin(const std::vector<std::pair<int, int>> &known, std::pair<int, int> tested, const amb_box_state &start);
    // True when the motion must stop: the effort says no hinge.
    bool on_force(const Eigen::Vector3d &force_n);
    Status on_frame(const amb_box_frame &frame);
    const amb_box_state &state() const { return state_; }
    double last_fit() const { return fits_.empty() ? 0.0 : fits_.back(); }
    const HapticTest &haptic() const { return haptic_; }
    Status finish(HingeVerdict &out);

private:
    HingeExploration(amb_box_model *model, amb_box_tracker *tracker, int width, int height, const ExplorationSettings &s);
    double lowest_smoothed_fit() const;

    amb_box_model *model_;
    amb_box_tracker *tracker_;
    ExplorationSettings settings_;
    HapticTest haptic_;
    RecordedFrames recorded_;
    std::vector<std::pair<int, int>> known_;
    std::pair<int, int> tested_{0, 0};
    amb_box_state start_{}, state_{};
    amb_box_track_options planar_{};
    std::size_t frames_seen_ = 0;
    std::vector<double> fits_;
    std::vector<amb_box_state> states_;
};

}  // namespace amb::host
