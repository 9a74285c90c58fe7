// hinge_proposals.hpp: potential hinges found automatically (beyond the thesis, which gave them by hand;
// Sec. 6.4.4.1 names the cues this uses).
//
// Two cues, each giving a pair of edge points:
//   - concave corners: hinges of flat-pack boxes often start at a concave corner of the outline and carry
//     on one of the two outline sides that meet there; each such side is extended into the box to the
//     nearest concave corner within max_alignment_rad of straight ahead, or else until it meets the outline;
//   - straight internal edges: creases show in the top-down image as straight lines inside the box
//     (Canny inside the outline, less a margin, then the probabilistic Hough transform); each line is
//     extended both ways to the outline.
// Proposals shorter than min_length_m or leaving the outline are dropped; proposals whose ends both lie
// within merge_distance_m of another's are the same proposal.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "box_outline.hpp"
#include "top_view.hpp"

namespace amb::host {

struct ProposalSettings {
    double min_length_m = 0.03;
    double max_alignment_rad = 0.1;
    double merge_distance_m = 0.008;
    double inset_m = 0.006;          // internal edges: this far inside the outline only
    double canny_low = 20.0, canny_high = 50.0;
    int hough_votes = 25;
    double min_line_m = 0.03, max_line_gap_m = 0.01;
};

struct HingeProposal {
    enum class Cue { concave_corner, internal_edge };
    int first = 0, second = 0;  // edge-point indices, first < second
    Cue cue = Cue::concave_corner;
};

// rgb: the same top-down image the outline came from (CV_8UC3, R G B).
std::vector<HingeProposal> propose_hinges(const BoxOutline &outline, const cv::Mat &rgb, const TopView &view,
                                          const ProposalSettings &settings);

// Where a ray from `from` along `direction` (plane frame) first meets the outline, beyond min_distance_m:
// the nearest edge point to the crossing, or -1 if it never does.
int outline_hit(const std::vector<Eigen::Vector2d> &outline, const Eigen::Vector2d &from, const Eigen::Vector2d &direction,
                double min_distance_m);

// Whether the segment between edge points first and second lies inside the outline.
bool inside_outline(const std::vector<Eigen::Vector2d> &outline, int first, int second);

}  // namespace amb::host
