// hand_pose_source.hpp: what a behaviour needs of the hand tracker (Sec. 4.2.3.3): the hand's pose in each
// camera frame, or that it is not seen.
#pragma once

#include <array>

#include "amb/host/status.hpp"

namespace amb::host {

struct HandObservation {
    double time_s = 0.0;                 // the frame's time on the robot's clock
    bool visible = false;                // false: the tracker has lost the hand in this frame
    bool converged = false;              // visible, and the tracker's alignment converged: a pose to measure with
    std::array<double, 16> T_cam_hand{}; // row-major, when visible
};

class HandPoseSource {
public:
    virtual ~HandPoseSource() = default;
    // Waits for the next camera frame and tracks the hand in it.
    virtual Status next(HandObservation &observation) = 0;
};

}  // namespace amb::host
