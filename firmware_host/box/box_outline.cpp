// box_outline.cpp: threshold against the background, trace with findContours, resample to edge points.
#include "box_outline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

namespace amb::host {
namespace {

Status invalid(const std::string &what) { return Status::error(Status::Code::invalid_argument, "box outline: " + what); }

cv::Vec3b border_median(const cv::Mat &rgb) {
    std::vector<unsigned char> channels[3];
    auto add = [&](int r, int c) {
        const cv::Vec3b p = rgb.at<cv::Vec3b>(r, c);
        for (int k = 0; k < 3; ++k) channels[k].push_back(p[k]);
    };
    for (int c = 0; c < rgb.cols; ++c) {
        add(0, c);
        add(rgb.rows - 1, c);
    }
    for (int r = 1; r + 1 < rgb.rows; ++r) {
        add(r, 0);
        add(r, rgb.cols - 1);
    }
    cv::Vec3b median;
    for (int k = 0; k < 3; ++k) {
        auto middle = channels[k].begin() + static_cast<std::ptrdiff_t>(channels[k].size() / 2);
        std::nth_element(channels[k].begin(), middle, channels[k].end());
        median[k] = *middle;
    }
    return median;
}

cv::Mat box_mask(const cv::Mat &rgb, double background_distance) {
    const cv::Vec3b background = border_median(rgb);
    cv::Mat mask(rgb.size(), CV_8U);
    const double limit = background_distance * background_distance;
    for (int r = 0; r < rgb.rows; ++r) {
        const cv::Vec3b *row = rgb.ptr<cv::Vec3b>(r);
        unsigned char *m = mask.ptr<unsigned char>(r);
        for (int c = 0; c < rgb.cols; ++c) {
            double d = 0.0;
            for (int k = 0; k < 3; ++k) d += (row[c][k] - background[k]) * double(row[c][k] - background[k]);
            m[c] = d > limit ? 255 : 0;
        }
    }
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernel);
    return mask;
}

double twice_signed_area(const std::vector<Eigen::Vector2d> &p) {
    double sum = 0.0;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) sum += p[j].x() * p[i].y() - p[i].x() * p[j].y();
    return sum;
}

// Points every spacing along the closed polyline (as near as a whole number of them allows).
std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d> &p, double spacing) {
    double length = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) length += (p[(i + 1) % p.size()] - p[i]).norm();
    const std::size_t count = std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(length / spacing)));
    const double step = length / static_cast<double>(count);
    std::vector<Eigen::Vector2d> out;
    std::size_t segment = 0;
    double start = 0.0;  // arc length at the beginning of the current segment
    for (std::size_t n = 0; n < count; ++n) {
        const double s = n * step;
        double seg_length = (p[(segment + 1) % p.size()] - p[segment]).norm();
        while (start + seg_length < s && segment + 1 < p.size()) {
            start += seg_length;
            ++segment;
            seg_length = (p[(segment + 1) % p.size()] - p[segment]).norm();
        }
        const double t = seg_length > 0.0 ? (s - start) / seg_length : 0.0;
        out.push_back(p[segment] + t * (p[(segment + 1) % p.size()] - p[segment]));
    }
    return out;
}

// The contour traces the centres of the box's boundary pixels: half a pixel inside its true edge.
void move_outwards(std::vector<Eigen::Vector2d> &p, double distance) {
    std::vector<Eigen::Vector2d> moved(p.size());
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d along = (p[(i + 1) % n] - p[(i + n - 1) % n]).normalized();
        moved[i] = p[i] + distance * Eigen::Vector2d(-along.y(), along.x());  // clockwise: the outside is on the left
    }
    p = moved;
}

std::size_t nearest(const std::vector<Eigen::Vector2d> &points, const Eigen::Vector2d &q) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
        if ((points[i] - q).squaredNorm() < (points[best] - q).squaredNorm()) best = i;
    return best;
}

struct Line {
    Eigen::Vector2d point, direction;  // direction unit, from the side's start to its end
};

// The least-squares line through the middle 80% of the contour from index `from` to index `to` (cyclic).
Line fit_side(const std::vector<Eigen::Vector2d> &contour, std::size_t from, std::size_t to) {
    const std::size_t n = contour.size(), span = (to + n - from) % n;
    const std::size_t margin = span / 10;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    std::size_t count = 0;
    for (std::size_t k = margin; k + margin <= span; ++k, ++count) mean += contour[(from + k) % n];
    mean /= static_cast<double>(count);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (std::size_t k = margin; k + margin <= span; ++k) {
        const Eigen::Vector2d d = contour[(from + k) % n] - mean;
        scatter += d * d.transpose();
    }
    // The principal direction of the 2x2 scatter: angle atan2(2 sxy, sxx - syy) / 2.
    const double angle = 0.5 * std::atan2(2.0 * scatter(0, 1), scatter(0, 0) - scatter(1, 1));
    Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    if (direction.dot(contour[to % n] - contour[from]) < 0) direction = -direction;
    return {mean, direction};
}

// Where two sides' lines meet; the fallback when they are (nearly) parallel.
Eigen::Vector2d meeting_point(const Line &a, const Line &b, const Eigen::Vector2d &fallback) {
    const double denominator = a.direction.x() * b.direction.y() - a.direction.y() * b.direction.x();
    if (std::fabs(denominator) < 0.05) return fallback;
    const Eigen::Vector2d d = b.point - a.point;
    const double t = (d.x() * b.direction.y() - d.y() * b.direction.x()) / denominator;
    return a.point + t * a.direction;
}

}  // namespace

Status outline_from_top_view(const cv::Mat &rgb, const TopView &view, const OutlineSettings &s, BoxOutline &out) {
    if (rgb.empty() || rgb.type() != CV_8UC3) return invalid("the image must be 8-bit RGB");
    if (rgb.cols != view.camera.width || rgb.rows != view.camera.height)
        return invalid("the image is " + std::to_string(rgb.cols) + "x" + std::to_string(rgb.rows) + ", the camera " +
                       std::to_string(view.camera.width) + "x" + std::to_string(view.camera.height));
    if (!(view.height_m > 0) || !(view.camera.fx > 0) || !(view.camera.fy > 0))
        return invalid("the camera's height and focal lengths must be > 0");
    if (!(s.background_distance > 0) || !(s.spacing_m > 0) || !(s.corner_tolerance_m > 0) || !(s.min_area_m2 >= 0))
        return invalid("settings must be positive");

    out.mask = box_mask(rgb, s.background_distance);
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(out.mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    const double pixels_per_m2 = view.camera.fx * view.camera.fy / (view.height_m * view.height_m);
    std::vector<std::size_t> outer;
    int holes = 0;
    for (std::size_t i = 0; i < contours.size(); ++i) {
        if (cv::contourArea(contours[i]) < s.min_area_m2 * pixels_per_m2) continue;
        if (hierarchy[i][3] < 0) outer.push_back(i);
        else ++holes;
    }
    if (outer.empty()) return Status::error(Status::Code::not_found, "box outline: no box stands out from the background");
    if (outer.size() > 1)
        return invalid("found " + std::to_string(outer.size()) + " separate regions; a box must be one piece");
    if (holes > 0) return invalid("the box has " + std::to_string(holes) + " hole(s); only simply connected boxes are modelled");

    const std::vector<cv::Point> &contour = contours[outer.front()];
    std::vector<Eigen::Vector2d> traced;
    for (const cv::Point &p : contour) traced.push_back(plane_point(view, p.x, p.y));
    const bool reversed = twice_signed_area(traced) > 0;  // counter-clockwise: turn it round
    if (reversed) std::reverse(traced.begin(), traced.end());
    out.points = resample(traced, s.spacing_m);
    move_outwards(out.points, 0.5 * view.height_m / view.camera.fx);

    // The corners: a polygon within corner_tolerance_m of the contour finds them (on the traced contour,
    // clockwise like the points); lines fitted to its sides place them.
    std::vector<cv::Point> polygon;
    cv::approxPolyDP(contour, polygon, s.corner_tolerance_m * view.camera.fx / view.height_m, true);
    std::vector<std::size_t> vertices;
    for (const cv::Point &p : polygon) vertices.push_back(nearest(traced, plane_point(view, p.x, p.y)));
    std::sort(vertices.begin(), vertices.end());
    const std::size_t n = vertices.size();
    std::vector<Line> sides;
    for (std::size_t i = 0; i < n; ++i) sides.push_back(fit_side(traced, vertices[i], vertices[(i + 1) % n]));
    out.corners.clear();
    for (std::size_t i = 0; i < n; ++i) {
        const Line &arriving = sides[(i + n - 1) % n], &leaving = sides[i];
        OutlineCorner corner;
        corner.at = meeting_point(arriving, leaving, traced[vertices[i]]);
        corner.arriving = arriving.direction;
        corner.leaving = leaving.direction;
        // Going clockwise a convex corner turns right; a left turn is a concave one.
        corner.concave = arriving.direction.x() * leaving.direction.y() - arriving.direction.y() * leaving.direction.x() > 0;
        corner.point = static_cast<int>(nearest(out.points, corner.at));
        out.corners.push_back(corner);
    }
    std::sort(out.corners.begin(), out.corners.end(), [](const OutlineCorner &a, const OutlineCorner &b) { return a.point < b.point; });
    return Status::ok();
}

}  // namespace amb::host
