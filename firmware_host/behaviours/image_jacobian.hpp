// image_jacobian.hpp: BuildJacobian of Algorithm 1 (Sec. 4.2.2). With no kinematic model, the image
// Jacobian J(theta) of Eq. 4.6 is measured: each joint in turn makes one small exploratory move, the
// hand's template is found again, and the hand's displacement per radian is that joint's column.
//
// The template is the hand's bounding box from the wave, masked to the blocks that moved with it, so that
// the still background in the box cannot hold the match where it was. The moves follow one another (the
// joints are not moved back); the hand's position after the last is where the centring step starts from.
//
// A geared joint has play (unidirectional_move.hpp): a move that starts with the motor away from the link
// crosses the play before it turns the link, so the column would come out small and the centring step
// overshoot. Each joint first moves take_up_rad in its move's direction, which brings the motor against
// the link; the hand is found there, and only then the move is measured. The centring step arrives from
// the same sides.
//
// The motors settle before the links do: a compliant arm rings after a move. After each move the hand's
// template is found frame after frame until still_frames successive matches lie within still_px; their
// mean is where the hand is.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "amb/amb.h"
#include "amb/host/camera.hpp"
#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"
#include "amb/host/libcore_component.hpp"
#include "locate_hand_with_wave.hpp"

namespace amb::host {

struct ImageJacobianConfig {
    amb_intrinsics camera{};
    std::vector<std::size_t> joints;       // the joints whose columns are measured
    std::vector<JointRange> limits;        // every joint's limits: no move leaves them
    std::vector<double> max_speeds_rad_s;  // every joint's speed for the moves
    double step_rad = 0.05;                // the exploratory move of each joint
    int search_radius_px = 40;             // how far the hand may move in one exploratory step
    double min_score = 0.6;                // zero-mean NCC below this: the hand is lost
    int still_frames = 6;                  // the hand is at rest when this many successive matches ...
    double still_px = 0.5;                 // ... lie within this of each other
    int max_settle_frames = 90;            // frames watched at most after a move: then the last match counts
    double take_up_rad = 0.0;              // each joint's move before the measured one (above); 0: none
};

struct ImageJacobian {
    std::vector<double> columns;           // 2 x joints row-major (u row, then v row), pixels per radian
    std::vector<bool> measured;            // per joint: false where the hand was lost (column 0)
    std::vector<int> directions;           // per joint: the direction its move went (+1, -1; 0 not moved)
    double u = 0.0, v = 0.0;               // the hand's centre after the moves, pixels
};

class BuildJacobian {
public:
    static Status create(const ImageJacobianConfig &config, std::unique_ptr<BuildJacobian> &out);
    // Measures J from the robot's current pose, where `hand` (from LocateHandWithWave) was seen.
    Status build(Robot &robot, Camera &camera, const HandLocation &hand, ImageJacobian &jacobian);
    // Waits, after a move that should bring the hand's centre to (u, v), until the hand is at rest in the
    // image (its template from the last build), or max_settle_frames where it is not found.
    Status wait_until_still(Camera &camera, double u, double v);
    // Its libcore components' memory.
    std::vector<ComponentMemory> memory() const { return {tracker_.footprint}; }

private:
    explicit BuildJacobian(const ImageJacobianConfig &config) : config_(config) {}
    Status grab_grey(Camera &camera);
    Status move(Robot &robot, const std::vector<double> &targets);
    int find(amb_template_match &match, double guess_x, double guess_y);
    // The hand's template once the hand is at rest (above); found false where the last frame lost it.
    Status find_at_rest(Camera &camera, double guess_x, double guess_y, amb_template_match &match, bool &found);

    ImageJacobianConfig config_;
    LibcoreComponent<amb_template_tracker> tracker_;
    std::vector<std::uint8_t> grey_, mask_;
    std::vector<amb_template_match> window_;  // the last still_frames matches (find_at_rest)
    amb_pixel_box box_{};                      // the template's box, as the last build set it
};

}  // namespace amb::host
