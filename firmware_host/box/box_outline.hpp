// box_outline.hpp: a box's outline from one top-down colour image (Sec. 6.4.4).
//
// The box lies flat on a background of one solid colour: the background's colour is the median of the
// image's border, every pixel farther from it than background_distance is the box, and OpenCV's
// findContours (Suzuki and Abe 1985) traces the mask. A box must be one simply connected region: more than
// one outline, or a hole, is refused. The contour goes from pixels to metres on the table through the
// camera's focal length and height (top_view.hpp) and is resampled to an edge point every spacing_m,
// clockwise seen from above. Its corners are kept for the hinge proposals: a polygon within
// corner_tolerance_m of the contour finds them, a straight line fitted to the middle of each of its sides
// places them (where neighbouring lines meet), and the turn there tells concave from convex.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "amb/host/status.hpp"
#include "top_view.hpp"

namespace amb::host {

struct OutlineSettings {
    double background_distance = 60.0;  // RGB distance from the background colour that makes a box pixel
    double min_area_m2 = 0.002;         // regions (and holes) smaller than this are noise
    double spacing_m = 0.003;           // between neighbouring edge points
    double corner_tolerance_m = 0.004;  // of the polygon whose vertices are the corners
};

struct OutlineCorner {
    int point = 0;             // the nearest edge point: an index into BoxOutline::points
    Eigen::Vector2d at;        // where the sides' lines meet
    Eigen::Vector2d arriving;  // unit direction of the side that ends here (going clockwise)
    Eigen::Vector2d leaving;   // unit direction of the side that starts here
    bool concave = false;
};

struct BoxOutline {
    std::vector<Eigen::Vector2d> points;  // plane frame, metres, clockwise seen from above
    std::vector<OutlineCorner> corners;   // in the order of the points
    cv::Mat mask;                         // the box's pixels (CV_8U, 255 on the box)
};

// rgb: CV_8UC3, R G B.
Status outline_from_top_view(const cv::Mat &rgb, const TopView &view, const OutlineSettings &settings, BoxOutline &out);

}  // namespace amb::host
