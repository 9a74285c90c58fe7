// image_jacobian.hpp: BuildJacobian of Algorithm 1 (Sec. 4.2.2). With no kinematic model, the image
// Jacobian J(theta) of Eq. 4.6 is measured: each joint in turn makes one small exploratory move, the
// hand's template is found again, and the hand's displacement per radian is that joint's column.
//
// The template is the hand's bounding box from the wave, masked to the blocks that moved with it, so that
// the still background in the box cannot hold the match where it was. The moves follow one another (the
// joints are not moved back); the hand's position after the last is where the centring step starts from.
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
    int frames_after_move = 2;             // frames grabbed after settling; the last one is searched
};

struct ImageJacobian {
    std::vector<double> columns;           // 2 x joints row-major (u row, then v row), pixels per radian
    std::vector<bool> measured;            // per joint: false where the hand was lost (column 0)
    double u = 0.0, v = 0.0;               // the hand's centre after the moves, pixels
};

class BuildJacobian {
public:
    static Status create(const ImageJacobianConfig &config, std::unique_ptr<BuildJacobian> &out);
    // Measures J from the robot's current pose, where `hand` (from LocateHandWithWave) was seen.
    Status build(Robot &robot, Camera &camera, const HandLocation &hand, ImageJacobian &jacobian);
    // Its libcore components' memory.
    std::vector<ComponentMemory> memory() const { return {tracker_.footprint}; }

private:
    explicit BuildJacobian(const ImageJacobianConfig &config) : config_(config) {}
    Status grab_grey(Camera &camera, int frames);
    Status move(Robot &robot, const std::vector<double> &targets);
    int find(amb_template_match &match, double guess_x, double guess_y);

    ImageJacobianConfig config_;
    LibcoreComponent<amb_template_tracker> tracker_;
    std::vector<std::uint8_t> grey_, mask_;
};

}  // namespace amb::host
