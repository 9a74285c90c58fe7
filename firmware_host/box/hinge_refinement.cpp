// hinge_refinement.cpp: Eq. 6.15 by a shrinking-step search over pairs of edge points.
#include "hinge_refinement.hpp"

#include <cmath>
#include <string>

namespace amb::host {

HingeScorer::HingeScorer(amb_box_model *model, amb_box_tracker *tracker, const RecordedFrames &frames,
                         std::vector<std::pair<int, int>> known, const amb_box_state &start,
                         const amb_box_track_options &planar)
    : model_(model), tracker_(tracker), frames_(frames), known_(std::move(known)), start_(start), planar_(planar) {
    planar_.mode = AMB_BOX_TRACK_PLANAR;
    planar_.planar_hinge = static_cast<int32_t>(known_.size());
    states_.reserve(static_cast<std::size_t>(frames.capacity()));
}

bool HingeScorer::score(int first, int second, double &sum) {
    std::vector<int32_t> pairs;
    for (const auto &[j, k] : known_) {
        pairs.push_back(j);
        pairs.push_back(k);
    }
    pairs.push_back(first);
    pairs.push_back(second);
    if (amb_box_model_set_hinges(model_, pairs.data(), static_cast<int32_t>(pairs.size() / 2)) != AMB_OK) return false;
    amb_box_state state = start_;
    state.hinge_angles_rad[known_.size()] = 0.0;
    states_.clear();
    sum = 0.0;
    for (int t = 0; t < frames_.count(); ++t) {
        const amb_box_frame frame = frames_.frame(t);
        amb_box_track_result result{};
        if (amb_box_tracker_track(tracker_, model_, &frame, &state, &planar_, &result) != AMB_OK) return false;
        sum += result.fitness.box;  // Eq. 6.15
        states_.push_back(state);
    }
    return true;
}

Status refine_hinge(HingeScorer &scorer, int first, int second, int edge_points, int max_step, RefinedHinge &out) {
    std::map<std::pair<int, int>, double> scored;
    auto score_of = [&](int j, int k, double &value) {
        if (j < 0 || k >= edge_points || k - j < 2 || edge_points - (k - j) < 2) return false;
        const auto at = scored.find({j, k});
        if (at != scored.end()) {
            value = at->second;
            return std::isfinite(value);
        }
        const bool ok = scorer.score(j, k, value);
        if (!ok) value = -HUGE_VAL;
        scored[{j, k}] = value;
        return ok;
    };
    double best = 0.0;
    if (!score_of(first, second, best))
        return Status::error(Status::Code::invalid_argument, "hinge refinement: the tested hinge (" + std::to_string(first) +
                                                                 ", " + std::to_string(second) + ") cannot be tracked");
    for (int step = max_step; step >= 1;) {
        int best_j = first, best_k = second;
        double best_here = best;
        for (int dj = -1; dj <= 1; ++dj)
            for (int dk = -1; dk <= 1; ++dk) {
                double value;
                if ((dj || dk) && score_of(first + dj * step, second + dk * step, value) && value > best_here) {
                    best_here = value;
                    best_j = first + dj * step;
                    best_k = second + dk * step;
                }
            }
        if (best_j == first && best_k == second) {
            step /= 2;
            continue;
        }
        first = best_j;
        second = best_k;
        best = best_here;
    }
    out = {first, second, best, static_cast<int>(scored.size())};
    double ignored;
    scorer.score(first, second, ignored);  // the model and the tracked states of the winner
    return Status::ok();
}

}  // namespace amb::host
