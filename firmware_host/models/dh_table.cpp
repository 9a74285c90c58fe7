// dh_table.cpp: the DH table of a kinematic model as CSV.
#include "dh_table.hpp"

#include <cstdio>

#include "atomic_file.hpp"

namespace amb::host {

namespace {

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

std::string row_major(const double *m) {
    std::string out;
    for (int i = 0; i < 16; ++i) out += (i ? " " : "") + number(m[i]);
    return out;
}

}  // namespace

Status dh_table_csv(const KinematicModel &model, std::string &csv) {
    std::unique_ptr<ModelChain> chain;
    if (Status s = ModelChain::make(model, chain); !s) return s;
    std::vector<amb_dh_row> rows(model.joints.size());
    double base[16], tool[16];
    if (amb_chain_to_dh(chain->chain(), rows.data(), base, tool) != AMB_OK)
        return Status::error(Status::Code::fault, amb_chain_last_error(chain->chain()));
    csv = "# base T_cam_frame0 (row-major): " + row_major(base) + "\n";
    csv += "# tool T_frameN_hand (row-major): " + row_major(tool) + "\n";
    csv += "name,type,robot_joint,theta_rad,d_m,a_m,alpha_rad\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const amb_dh_row &r = rows[i];
        csv += model.joints[i].name + "," + (r.type == AMB_JOINT_PRISMATIC ? "prismatic" : "revolute") + "," +
               std::to_string(r.robot_joint) + "," + number(r.theta_rad) + "," + number(r.d_m) + "," +
               number(r.a_m) + "," + number(r.alpha_rad) + "\n";
    }
    return Status::ok();
}

Status write_dh_table(const KinematicModel &model, const std::string &path) {
    std::string csv;
    if (Status s = dh_table_csv(model, csv); !s) return s;
    return write_file_atomically(path, csv);
}

}  // namespace amb::host
