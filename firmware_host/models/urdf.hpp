// urdf.hpp: the model as a URDF of the chain from the camera to the hand.
//
// The root link "camera" is the camera frame at the reference pose; a link follows each joint (named
// after it, "<joint>_link") and a fixed joint ends the chain in the link "hand". Joint positions are the
// robot's own readings: every link frame is placed, parallel to the camera's, on its joint's axis where
// the axis lies with every reading zero, so that the URDF's forward kinematics is the model's.
#pragma once

#include <string>

#include "kinematic_model.hpp"

namespace amb::host {

Status model_urdf(const KinematicModel &model, std::string &urdf);
Status write_urdf(const KinematicModel &model, const std::string &path);

}  // namespace amb::host
