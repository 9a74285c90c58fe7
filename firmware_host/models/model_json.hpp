// model_json.hpp: the kinematic model as JSON (schema 1), written by IdentifyKinematics and read back by
// the onboard program. Layout (lengths in metres, angles in radians, camera frame x right, y down,
// z forward):
//
//   {"schema": 1, "kind": "amb.kinematic_model", "robot": "bert",
//    "T_cam_hand_reference": [[4 numbers] x 4],
//    "joints": [{"name": ..., "type": "revolute" | "prismatic", "robot_joint": 0..n-1,
//                "direction": [3], "point": [3], "reference_position": ..., "lower": ..., "upper": ...,
//                "max_speed": ..., "measurement": {"poses": ..., "direction_sigma_rad": ...,
//                "point_sigma_m": ..., "motion_per_reading": ...}}, ...]}   (chain order)
#pragma once

#include <string>

#include "kinematic_model.hpp"

namespace amb::host {

std::string model_to_json(const KinematicModel &model);
// file names the text in messages: "model.json: joints[2].direction: must be 3 numbers".
Status model_from_json(const std::string &text, const std::string &file, KinematicModel &model);

Status write_model_json(const KinematicModel &model, const std::string &path);
Status read_model_json(const std::string &path, KinematicModel &model);

}  // namespace amb::host
