// dh_table.hpp: the model's standard Denavit-Hartenberg table (Mooring's conversion, libcore), as CSV:
// two comment lines hold base (T_cam_frame0) and tool (T_frameN_hand) row-major, then one row per joint in
// chain order: name,type,robot_joint,theta_rad,d_m,a_m,alpha_rad. A joint's reading adds to theta
// (revolute) or d (prismatic): T_cam_hand(q) = base A_1(q) ... A_n(q) tool.
#pragma once

#include <string>

#include "kinematic_model.hpp"

namespace amb::host {

Status dh_table_csv(const KinematicModel &model, std::string &csv);
Status write_dh_table(const KinematicModel &model, const std::string &path);

}  // namespace amb::host
