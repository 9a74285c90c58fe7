// rigid.hpp: rotations and rigid transforms as the kinematics module uses them (Sec. 4.2.4.1).
//
// Transforms cross the C ABI as 16 doubles, row-major; inside they are Eigen::Matrix4d, converted and
// inverted with the helpers of amb/cloud/rigid_transform.hpp. Every helper here is a small inline function
// over fixed-size Eigen types (no allocation).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "amb/cloud/rigid_transform.hpp"
#include "amb/core/error_text.hpp"

namespace amb::kin {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;


// How far from unit a direction, and from orthonormal a rotation, the API accepts.
constexpr double kUnitTolerance = 1e-6;

// Eq. 4.12: [s]x, the matrix of the cross product s x (.).
inline Mat3 skew(const Vec3 &s) {
    Mat3 m;
    m << 0.0, -s.z(), s.y(), s.z(), 0.0, -s.x(), -s.y(), s.x(), 0.0;
    return m;
}

// Eq. 4.11: the rotation by theta about the unit direction s (amb::rotation_from_vector).
inline Mat3 rotation_about(const Vec3 &s, double theta) { return rotation_from_vector(s * theta); }

using amb::rigid_inverse;
using amb::transform_from_row_major;
using amb::transform_to_row_major;

inline Vec3 load_vec3(const double *xyz) { return Vec3(xyz[0], xyz[1], xyz[2]); }

inline void store_vec3(const Vec3 &v, double *xyz) {
    xyz[0] = v.x();
    xyz[1] = v.y();
    xyz[2] = v.z();
}

inline Mat4 make_transform(const Mat3 &r, const Vec3 &t) {
    Mat4 m = Mat4::Identity();
    m.topLeftCorner<3, 3>() = r;
    m.topRightCorner<3, 1>() = t;
    return m;
}

// The rotation vector (axis times angle, angle in [0, pi]) of a rotation matrix, through the unit
// quaternion so that it stays accurate near 0 and near pi.
inline Vec3 rotation_log(const Mat3 &r) {
    const Eigen::AngleAxisd axis_angle(Eigen::Quaterniond(r).normalized());
    return axis_angle.axis() * axis_angle.angle();
}

// AMB_OK when t is a rigid transform: a rotation block orthonormal within kUnitTolerance, determinant
// +1, and a last row (0, 0, 0, 1); otherwise why says which part is wrong and what names it.
int check_rigid(const Mat4 &t, const char *what, ErrorText &why);

// AMB_OK when direction is finite and unit within kUnitTolerance.
int check_unit(const Vec3 &direction, const char *what, ErrorText &why);

}  // namespace amb::kin
