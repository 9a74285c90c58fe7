// denavit_hartenberg.hpp: the link transform of a standard Denavit-Hartenberg row.
#pragma once

#include "amb/kinematics.h"
#include "amb/kinematics/rigid.hpp"

namespace amb::kin {

// A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), the frame of link i in the frame of link i-1.
inline Mat4 dh_transform(double theta, double d, double a, double alpha) {
    const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
    Mat4 m;
    m << ct, -st * ca, st * sa, a * ct,  //
        st, ct * ca, -ct * sa, a * st,   //
        0.0, sa, ca, d,                  //
        0.0, 0.0, 0.0, 1.0;
    return m;
}

// The row's transform with the joint's reading added to theta (revolute) or d (prismatic).
inline Mat4 dh_transform(const amb_dh_row &row, double reading) {
    const bool revolute = row.type == AMB_JOINT_REVOLUTE;
    return dh_transform(row.theta_rad + (revolute ? reading : 0.0), row.d_m + (revolute ? 0.0 : reading), row.a_m,
                        row.alpha_rad);
}

}  // namespace amb::kin
