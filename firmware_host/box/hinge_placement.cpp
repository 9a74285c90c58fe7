// hinge_placement.cpp: the ideal box pose for a hinge test and the renumbering that roots the held part.
#include "hinge_placement.hpp"

#include <algorithm>
#include <cmath>

namespace amb::host {
namespace {

double polygon_area(const std::vector<Eigen::Vector2d> &p) {
    double twice = 0.0;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) twice += p[j].x() * p[i].y() - p[i].x() * p[j].y();
    return std::fabs(0.5 * twice);
}

}  // namespace

Eigen::Vector2d PlanarPose::apply(const Eigen::Vector2d &p) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {c * p.x() - s * p.y() + x, s * p.x() + c * p.y() + y};
}

PlanarPose PlanarPose::inverse() const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {-(c * x + s * y), s * x - c * y, -yaw_rad};
}

PlanarPose PlanarPose::then(const PlanarPose &after) const {
    const Eigen::Vector2d origin = after.apply({x, y});
    return {origin.x(), origin.y(), yaw_rad + after.yaw_rad};
}

PlanarPose pose_for_hinge(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &ideal_a,
                          const Eigen::Vector2d &ideal_b) {
    const Eigen::Vector2d hinge = b - a, ideal = ideal_b - ideal_a;
    PlanarPose pose;
    pose.yaw_rad = std::atan2(ideal.y(), ideal.x()) - std::atan2(hinge.y(), hinge.x());
    const Eigen::Vector2d turned_middle = PlanarPose{0.0, 0.0, pose.yaw_rad}.apply(0.5 * (a + b));
    const Eigen::Vector2d target = 0.5 * (ideal_a + ideal_b);
    pose.x = target.x() - turned_middle.x();
    pose.y = target.y() - turned_middle.y();
    return pose;
}

std::pair<double, double> side_areas(const std::vector<Eigen::Vector2d> &outline, int first, int second) {
    const std::vector<Eigen::Vector2d> cut(outline.begin() + first, outline.begin() + second + 1);
    std::vector<Eigen::Vector2d> rest(outline.begin() + second, outline.end());
    rest.insert(rest.end(), outline.begin(), outline.begin() + first + 1);
    return {polygon_area(cut), polygon_area(rest)};
}

std::vector<Eigen::Vector2d> renumbered(const std::vector<Eigen::Vector2d> &outline, int start) {
    std::vector<Eigen::Vector2d> out(outline);
    std::rotate(out.begin(), out.begin() + start, out.end());
    return out;
}

std::pair<int, int> renumbered_hinge(int first, int second, int start, int count) {
    const int a = (first - start + count) % count, b = (second - start + count) % count;
    return {std::min(a, b), std::max(a, b)};
}

int start_for_held_larger_side(const std::vector<Eigen::Vector2d> &outline, int first, int second) {
    const auto [cut, rest] = side_areas(outline, first, second);
    return cut <= rest ? 0 : (first + second) / 2;
}

}  // namespace amb::host
