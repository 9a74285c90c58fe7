// hinge_refinement.hpp: Eq. 6.15, the hinge that best explains a recorded hinge test,
//     h_opt = argmax over h = (e_j, e_k) of sum_t boxfit(b_t, I_t),
// every b_t tracked again (planar mode, Sec. 6.4.4.4) over the recorded frames with the hinge h.
//
// The thesis searched the two indices with BFGS; over a lattice of edge-point pairs this searches by steps
// instead: from the tested hinge, the best of the eight neighbours (j +- s, k +- s) is taken while one is
// better, and the step s halves when none is, from max_step down to one edge point.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "amb/amb.h"
#include "amb/host/status.hpp"
#include "recorded_frames.hpp"

namespace amb::host {

class HingeScorer {
public:
    // known: the model's other hinges (held flat); the hinge under test is added after them.
    HingeScorer(amb_box_model *model, amb_box_tracker *tracker, const RecordedFrames &frames,
                std::vector<std::pair<int, int>> known, const amb_box_state &start, const amb_box_track_options &planar);

    // The sum of boxfit over the recorded frames with the hinge (first, second); false (and no score) when
    // the model refuses that hinge. Leaves the model with that hinge.
    bool score(int first, int second, double &sum);
    // The tracked states of the last hinge scored.
    const std::vector<amb_box_state> &states() const { return states_; }

private:
    amb_box_model *model_;
    amb_box_tracker *tracker_;
    const RecordedFrames &frames_;
    std::vector<std::pair<int, int>> known_;
    amb_box_state start_;
    amb_box_track_options planar_;
    std::vector<amb_box_state> states_;
};

struct RefinedHinge {
    int first = 0, second = 0;
    double score = 0.0;     // sum of boxfit
    int hinges_scored = 0;  // distinct hinges tracked
};

Status refine_hinge(HingeScorer &scorer, int first, int second, int edge_points, int max_step, RefinedHinge &out);

}  // namespace amb::host
