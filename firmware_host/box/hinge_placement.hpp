// hinge_placement.hpp: where the box must go for a potential hinge to be tested (Sec. 6.4.4.2, Fig. 6.6),
// and which part of it the holding arm keeps still.
//
// The test motion was recorded about one line of the workspace, the ideal hinge line, with the part to be
// bent on its left (seen from above, walking from its first point to its second). A hinge (e_j, e_k) has
// the face it cuts off on its left too (amb/box.h), so the box goes where e_j -> e_k lies along the
// ideal line, their middles together. The holder keeps the rest of the box, which the model must see as
// its root face: the outline is renumbered so that it starts there.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace amb::host {

// A rigid motion of the table plane: p -> R(yaw) p + (x, y).
struct PlanarPose {
    double x = 0.0, y = 0.0, yaw_rad = 0.0;
    Eigen::Vector2d apply(const Eigen::Vector2d &p) const;
    PlanarPose inverse() const;
    PlanarPose then(const PlanarPose &after) const;  // after * this
};

// T_table_box that puts the hinge from a to b (box frame) on the ideal line from ideal_a to ideal_b
// (table frame): middles together, directions the same.
PlanarPose pose_for_hinge(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &ideal_a,
                          const Eigen::Vector2d &ideal_b);

// The area of each side of hinge (first, second): the part cut off (first .. second, on its left) and the rest.
std::pair<double, double> side_areas(const std::vector<Eigen::Vector2d> &outline, int first, int second);

// The outline renumbered to start at `start` (edge point start becomes 0), and a hinge's indices in it,
// ordered.
std::vector<Eigen::Vector2d> renumbered(const std::vector<Eigen::Vector2d> &outline, int start);
std::pair<int, int> renumbered_hinge(int first, int second, int start, int count);

// The start that makes the larger side of the hinge the root (held) face and the smaller the flap: the
// outline unchanged (0) when the flap is already first .. second, otherwise the middle of that side.
int start_for_held_larger_side(const std::vector<Eigen::Vector2d> &outline, int first, int second);

}  // namespace amb::host
