// unidirectional_move.hpp: a move whose joints arrive from a chosen side, so that the play of their gears
// ends where it was when they were measured.
//
// A geared joint has play: a move that turns back from the joint's last motion first crosses the play and
// turns the link by that much less. Positioning that always arrives from one side (as ISO 9283 measures
// pose repeatability, unidirectionally) leaves the link at the same end of its play every time. Each listed
// joint first goes take_up_rad short of its target, on the side it is to arrive from, then to the target.
#pragma once

#include <cstddef>
#include <vector>

#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"

namespace amb::host {

struct UnidirectionalMove {
    std::vector<double> targets;           // every joint's target, radians (metres for a prismatic joint)
    std::vector<std::size_t> joints;       // the joints that arrive from a side ...
    std::vector<int> directions;           // ... each moving +1 (upwards) or -1 as it arrives
    double take_up_rad = 0.0;              // how far short of its target each first goes; 0: straight there
};

// Moves and waits until settled (settle_timeout_s each time). A target outside `limits` is an
// out_of_limits error before anything moves; a joint whose short target would leave its limits goes
// straight to its target.
Status move_unidirectionally(Robot &robot, const UnidirectionalMove &move, const std::vector<JointRange> &limits,
                             const std::vector<double> &max_speeds_rad_s, double settle_timeout_s);

}  // namespace amb::host
