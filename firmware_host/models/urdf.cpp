// urdf.cpp: writing the kinematic model as URDF.
#include "urdf.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "atomic_file.hpp"

namespace amb::host {

namespace {

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

std::string triple(double a, double b, double c) { return number(a) + " " + number(b) + " " + number(c); }

// URDF's roll-pitch-yaw of a row-major rotation: R = Rz(yaw) Ry(pitch) Rx(roll).
std::string rpy(const double *t) {
    const double r00 = t[0], r01 = t[1], r10 = t[4], r11 = t[5], r20 = t[8], r21 = t[9], r22 = t[10];
    const double cos_pitch = std::hypot(r00, r10);
    const double pitch = std::atan2(-r20, cos_pitch);
    if (cos_pitch < 1e-9) return triple(0.0, pitch, std::atan2(-r01, r11));  // gimbal lock: roll folded into yaw
    return triple(std::atan2(r21, r22), pitch, std::atan2(r10, r00));
}

// XML-safe names: the description's joint names are identifiers already; anything else is replaced.
std::string xml_name(const std::string &name) {
    std::string out;
    for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
    return out;
}

}  // namespace

Status model_urdf(const KinematicModel &model, std::string &urdf) {
    std::unique_ptr<ModelChain> chain;
    if (Status s = ModelChain::make(model, chain); !s) return s;
    const std::vector<double> zero(model.joints.size(), 0.0);
    std::vector<amb_joint> axes(model.joints.size());
    double hand[16];
    if (amb_chain_axes(chain->chain(), zero.data(), axes.data()) != AMB_OK ||
        amb_chain_forward(chain->chain(), zero.data(), hand) != AMB_OK)
        return Status::error(Status::Code::fault, amb_chain_last_error(chain->chain()));

    urdf = "<?xml version=\"1.0\"?>\n";
    urdf += "<!-- The kinematics of " + xml_name(model.robot) +
            " identified in camera space (x right, y down, z forward); joint positions are the robot's "
            "readings. effort is not part of a kinematic model and is written as 0. -->\n";
    urdf += "<robot name=\"" + xml_name(model.robot) + "\">\n";
    urdf += "  <link name=\"camera\"/>\n";
    std::string parent = "camera";
    double parent_origin[3] = {0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < model.joints.size(); ++i) {
        const ModelJoint &j = model.joints[i];
        const amb_joint &axis = axes[i];
        const std::string name = xml_name(j.name), link = name + "_link";
        urdf += "  <link name=\"" + link + "\"/>\n";
        urdf += "  <joint name=\"" + name + "\" type=\"" +
                (j.joint.type == AMB_JOINT_PRISMATIC ? "prismatic" : "revolute") + "\">\n";
        urdf += "    <parent link=\"" + parent + "\"/>\n    <child link=\"" + link + "\"/>\n";
        urdf += "    <origin xyz=\"" +
                triple(axis.point[0] - parent_origin[0], axis.point[1] - parent_origin[1],
                       axis.point[2] - parent_origin[2]) +
                "\" rpy=\"0 0 0\"/>\n";
        urdf += "    <axis xyz=\"" + triple(axis.direction[0], axis.direction[1], axis.direction[2]) + "\"/>\n";
        urdf += "    <limit lower=\"" + number(j.limits.lower_rad) + "\" upper=\"" + number(j.limits.upper_rad) +
                "\" effort=\"0\" velocity=\"" + number(j.max_speed) + "\"/>\n";
        urdf += "  </joint>\n";
        parent = link;
        for (int k = 0; k < 3; ++k) parent_origin[k] = axis.point[k];
    }
    urdf += "  <link name=\"hand\"/>\n";
    urdf += "  <joint name=\"hand_fixed\" type=\"fixed\">\n";
    urdf += "    <parent link=\"" + parent + "\"/>\n    <child link=\"hand\"/>\n";
    urdf += "    <origin xyz=\"" +
            triple(hand[3] - parent_origin[0], hand[7] - parent_origin[1], hand[11] - parent_origin[2]) +
            "\" rpy=\"" + rpy(hand) + "\"/>\n";
    urdf += "  </joint>\n</robot>\n";
    return Status::ok();
}

Status write_urdf(const KinematicModel &model, const std::string &path) {
    std::string urdf;
    if (Status s = model_urdf(model, urdf); !s) return s;
    return write_file_atomically(path, urdf);
}

}  // namespace amb::host
