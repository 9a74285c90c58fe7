// hinge_proposals.cpp: hinges from concave corners and from straight creases inside the outline.
#include "hinge_proposals.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace amb::host {
namespace {

double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() * b.y() - a.y() * b.x(); }

bool contains(const std::vector<Eigen::Vector2d> &p, const Eigen::Vector2d &q) {
    bool inside = false;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
        if ((p[i].y() > q.y()) != (p[j].y() > q.y()) &&
            q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x())
            inside = !inside;
    return inside;
}

void add_unique(std::vector<HingeProposal> &out, const std::vector<Eigen::Vector2d> &outline, int a, int b,
                HingeProposal::Cue cue, const ProposalSettings &s) {
    if (a < 0 || b < 0 || a == b) return;
    if (a > b) std::swap(a, b);
    if ((outline[a] - outline[b]).norm() < s.min_length_m || !inside_outline(outline, a, b)) return;
    for (const HingeProposal &p : out)
        if ((outline[p.first] - outline[a]).norm() < s.merge_distance_m &&
            (outline[p.second] - outline[b]).norm() < s.merge_distance_m)
            return;
    out.push_back({a, b, cue});
}

}  // namespace

int outline_hit(const std::vector<Eigen::Vector2d> &outline, const Eigen::Vector2d &from, const Eigen::Vector2d &direction,
                double min_distance_m) {
    const std::size_t n = outline.size();
    double best = HUGE_VAL;
    int hit = -1;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d &a = outline[i], &b = outline[(i + 1) % n];
        const Eigen::Vector2d edge = b - a;
        const double denominator = cross(direction, edge);
        if (std::fabs(denominator) < 1e-15) continue;
        const double t = cross(a - from, edge) / denominator;      // along the ray
        const double u = cross(a - from, direction) / denominator;  // along the edge
        if (t > min_distance_m && u >= 0.0 && u <= 1.0 && t < best) {
            best = t;
            hit = static_cast<int>(u < 0.5 ? i : (i + 1) % n);
        }
    }
    return hit;
}

bool inside_outline(const std::vector<Eigen::Vector2d> &outline, int first, int second) {
    const std::size_t n = outline.size();
    const Eigen::Vector2d &a = outline[static_cast<std::size_t>(first)], &b = outline[static_cast<std::size_t>(second)];
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        if (i == static_cast<std::size_t>(first) || j == static_cast<std::size_t>(first) || i == static_cast<std::size_t>(second) ||
            j == static_cast<std::size_t>(second))
            continue;
        const Eigen::Vector2d &c = outline[i], &d = outline[j];
        const double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a), o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
        if ((o1 > 0) != (o2 > 0) && (o3 > 0) != (o4 > 0)) return false;
    }
    return contains(outline, 0.5 * (a + b));
}

std::vector<HingeProposal> propose_hinges(const BoxOutline &outline, const cv::Mat &rgb, const TopView &view,
                                          const ProposalSettings &s) {
    std::vector<HingeProposal> out;
    const std::vector<Eigen::Vector2d> &p = outline.points;
    // Concave corners: carry each of the two sides that meet there on into the box, to the nearest other
    // concave corner straight ahead, or else to where the line meets the outline.
    for (const OutlineCorner &corner : outline.corners) {
        if (!corner.concave) continue;
        for (const Eigen::Vector2d &direction : {corner.arriving, Eigen::Vector2d(-corner.leaving)}) {
            int target = -1;
            double nearest = HUGE_VAL;
            for (const OutlineCorner &other : outline.corners) {
                const Eigen::Vector2d to = other.at - corner.at;
                const double length = to.norm();
                if (!other.concave || &other == &corner || length < s.min_length_m || length >= nearest) continue;
                if (std::acos(std::clamp(to.dot(direction) / length, -1.0, 1.0)) > s.max_alignment_rad) continue;
                if (!inside_outline(p, corner.point, other.point)) continue;
                nearest = length;
                target = other.point;
            }
            if (target < 0) target = outline_hit(p, corner.at, direction, 0.5 * s.min_length_m);
            add_unique(out, p, corner.point, target, HingeProposal::Cue::concave_corner, s);
        }
    }
    // Straight creases inside the outline.
    if (!rgb.empty()) {
        const double px_per_m = view.camera.fx / view.height_m;
        cv::Mat grey, edges, inner;
        cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
        cv::GaussianBlur(grey, grey, cv::Size(0, 0), 1.0);
        cv::Canny(grey, edges, s.canny_low, s.canny_high);
        const int inset = std::max(1, static_cast<int>(std::lround(s.inset_m * px_per_m)));
        cv::erode(outline.mask, inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * inset + 1, 2 * inset + 1)));
        edges &= inner;
        std::vector<cv::Vec4i> lines;
        cv::HoughLinesP(edges, lines, 1.0, CV_PI / 180.0, s.hough_votes, s.min_line_m * px_per_m, s.max_line_gap_m * px_per_m);
        for (const cv::Vec4i &l : lines) {
            const Eigen::Vector2d a = plane_point(view, l[0], l[1]), b = plane_point(view, l[2], l[3]);
            const Eigen::Vector2d middle = 0.5 * (a + b), along = (b - a).normalized();
            add_unique(out, p, outline_hit(p, middle, -along, 0.0), outline_hit(p, middle, along, 0.0),
                       HingeProposal::Cue::internal_edge, s);
        }
    }
    return out;
}

}  // namespace amb::host
