// hinge_exploration.cpp: the haptic and visual tests of one potential hinge, and Eq. 6.15 when needed.
#include "hinge_exploration.hpp"

#include <algorithm>
#include <string>

#include "hinge_refinement.hpp"

namespace amb::host {

HingeExploration::HingeExploration(amb_box_model *model, amb_box_tracker *tracker, int width, int height,
                                   const ExplorationSettings &s)
    : model_(model), tracker_(tracker), settings_(s), recorded_(width, height, s.max_frames) {}

Status HingeExploration::make(amb_box_model *model, amb_box_tracker *tracker, int width, int height,
                              const std::vector<double> &baseline_n, const ExplorationSettings &settings,
                              std::unique_ptr<HingeExploration> &out) {
    if (!model || !tracker) return Status::error(Status::Code::invalid_argument, "hinge exploration: no model or tracker");
    if (width <= 0 || height <= 0 || settings.max_frames < 1 || settings.visual_window < 1 || settings.refine_max_step < 1 ||
        settings.record_every < 1)
        return Status::error(Status::Code::invalid_argument, "hinge exploration: the camera size, max_frames, visual_window, "
                                                             "refine_max_step and record_every must be > 0");
    std::unique_ptr<HingeExploration> made(new HingeExploration(model, tracker, width, height, settings));
    if (Status s = HapticTest::make(baseline_n, settings.haptic, made->haptic_); !s) return s;
    made->fits_.reserve(static_cast<std::size_t>(4 * settings.max_frames));
    made->states_.reserve(made->fits_.capacity());
    out = std::move(made);
    return Status::ok();
}

Status HingeExploration::begin(const std::vector<std::pair<int, int>> &known, std::pair<int, int> tested,
                               const amb_box_state &start) {
    std::vector<int32_t> pairs;
    for (const auto &[j, k] : known) {
        pairs.push_back(j);
        pairs.push_back(k);
    }
    pairs.push_back(tested.first);
    pairs.push_back(tested.second);
    if (amb_box_model_set_hinges(model_, pairs.data(), static_cast<int32_t>(pairs.size() / 2)) != AMB_OK)
        return Status::error(Status::Code::invalid_argument,
                             std::string("hinge exploration: ") + amb_box_model_last_error(model_));
    known_ = known;
    tested_ = tested;
    start_ = state_ = start;
    planar_ = settings_.planar;
    planar_.mode = AMB_BOX_TRACK_PLANAR;
    planar_.planar_hinge = static_cast<int32_t>(known.size());
    haptic_.begin();
    recorded_.clear();
    frames_seen_ = 0;
    fits_.clear();
    states_.clear();
    return Status::ok();
}

bool HingeExploration::on_force(const Eigen::Vector3d &force_n) { return haptic_.add(force_n); }

Status HingeExploration::on_frame(const amb_box_frame &frame) {
    // Sec. 6.4.4.4: the held box moves only in its plane; the tested hinge turns.
    amb_box_track_result result{};
    if (amb_box_tracker_track(tracker_, model_, &frame, &state_, &planar_, &result) != AMB_OK)
        return Status::error(Status::Code::invalid_argument,
                             std::string("hinge exploration: ") + amb_box_tracker_last_error(tracker_));
    if (fits_.size() < fits_.capacity()) {
        fits_.push_back(result.fitness.box);
        states_.push_back(state_);
    }
    const bool recorded_frame = frames_seen_++ % static_cast<std::size_t>(settings_.record_every) == 0;
    if (recorded_frame && recorded_.count() < recorded_.capacity()) return recorded_.record(frame);
    return Status::ok();
}

double HingeExploration::lowest_smoothed_fit() const {
    const std::vector<double> smoothed = moving_average(fits_, settings_.visual_window);
    const std::size_t skip = std::min<std::size_t>(static_cast<std::size_t>(settings_.visual_window) - 1, smoothed.size());
    double lowest = 1.0;
    for (std::size_t i = skip; i < smoothed.size(); ++i) lowest = std::min(lowest, smoothed[i]);
    return lowest;
}

Status HingeExploration::finish(HingeVerdict &out) {
    out = HingeVerdict{};
    out.first = tested_.first;
    out.second = tested_.second;
    out.worst_excess_n = haptic_.worst_excess_n();
    out.frames = static_cast<int>(fits_.size());
    out.fits = fits_;
    out.states = states_;
    for (std::size_t i = 0; i < states_.size(); ++i) out.state_frames.push_back(static_cast<int>(i));
    out.lowest_fit = lowest_smoothed_fit();
    if (haptic_.failed()) {
        out.kind = HingeVerdict::Kind::absent;
        return Status::ok();
    }
    if ((out.lowest_fit >= settings_.zeta_v && !settings_.always_refine) || recorded_.count() == 0) {
        out.kind = HingeVerdict::Kind::present;
        return Status::ok();
    }
    // Sec. 6.4.4.4: the hinge is there but misplaced (or to be refined anyway): Eq. 6.15 over the recorded frames.
    HingeScorer scorer(model_, tracker_, recorded_, known_, start_, planar_);
    RefinedHinge refined;
    if (Status s = refine_hinge(scorer, tested_.first, tested_.second, amb_box_model_edge_point_count(model_),
                                settings_.refine_max_step, refined);
        !s)
        return s;
    out.first = refined.first;
    out.second = refined.second;
    out.hinges_scored = refined.hinges_scored;
    out.states = scorer.states();
    // The scorer tracks the recorded frames: every record_every-th from the first.
    out.state_frames.clear();
    for (std::size_t i = 0; i < out.states.size(); ++i) out.state_frames.push_back(static_cast<int>(i) * settings_.record_every);
    out.kind = (refined.first == tested_.first && refined.second == tested_.second) ? HingeVerdict::Kind::present
                                                                                    : HingeVerdict::Kind::moved;
    return Status::ok();
}

}  // namespace amb::host
