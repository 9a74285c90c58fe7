// screw.hpp: screw transforms and the screw decomposition of a rigid motion (Sec. 4.2.4.1-4.2.4.2).
//
// Chasles' theorem: every rigid motion is a rotation theta about an axis (direction s through point s0)
// and a displacement d_s along it. Tracking the hand while one joint moves gives such a motion; its axis
// is the joint's axis.
#pragma once

#include "amb/kinematics.h"
#include "amb/kinematics/rigid.hpp"

namespace amb::kin {

struct Screw {
    amb_screw_kind kind = AMB_SCREW_IDENTITY;
    Vec3 direction = Vec3::UnitZ();
    Vec3 point = Vec3::Zero();
    double angle_rad = 0.0;
    double displacement_m = 0.0;
};

// Eq. 4.10: T = Trans(d_s s) Trans(s0) Rot_s(theta) Trans(-s0) = (R, s0 - R s0 + d_s s), s unit.
inline Mat4 screw_transform(const Vec3 &s, const Vec3 &s0, double theta, double d_s) {
    const Mat3 r = rotation_about(s, theta);
    return make_transform(r, s0 - r * s0 + d_s * s);
}

// Eq. 4.13-4.19 for a rigid transform t (check it with check_rigid first). The point is the one on the
// axis nearest reference; a rotation of at most min_angle_rad counts as none. Fails (AMB_E_INVALID_ARGUMENT)
// only if no test point off the axis is found, which exact arithmetic rules out.
int decompose_screw(const Mat4 &t, const Vec3 &reference, double min_angle_rad, Screw &screw, ErrorText &why);

}  // namespace amb::kin
