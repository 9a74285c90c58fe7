// denavit_hartenberg.cpp: Mooring's conversion between the zero-reference model and a standard
// Denavit-Hartenberg table (Mooring, Roth and Driels 1991; Sec. 4.2.4.3).
//
// Frame i-1's z axis is joint i's line. Frame i sits where the common normal of lines i and i+1 meets
// line i+1, with x along that normal (from line i to line i+1; along s_i x s_i+1 when they meet). For
// parallel lines the normal is not unique and the one through frame i-1's origin is taken (d_i = 0); for
// coincident lines frame i repeats frame i-1's x and origin. Frame 0 is on line 1 with frame 1's x, so
// that theta_1 starts at 0; frame n is on line n, x towards the hand's origin. Then each row follows
// from consecutive frames: theta and d carry frame i-1's x to frame i's about and along z_i-1, a and
// alpha carry z_i-1 to z_i along and about x_i. The reading at the reference pose is subtracted so that
// a row adds the robot's own reading.
#include <cmath>

#include "amb/kinematics/chain.hpp"
#include "amb/kinematics/denavit_hartenberg.hpp"

namespace amb::kin {

namespace {

// Lines whose directions' cross product is shorter than this are parallel, nearer than this (m) meet.
constexpr double kParallel = 1e-9;
constexpr double kMeeting = 1e-12;

struct Frame {
    Vec3 origin, x, z;
};

// Any unit vector perpendicular to z.
Vec3 any_perpendicular(const Vec3 &z) {
    const Vec3 other = std::fabs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return z.cross(other).normalized();
}

// Frame i from frame i-1 (on line i) and line i+1 (point, direction).
Frame next_frame(const Frame &previous, const Vec3 &point, const Vec3 &direction) {
    const Vec3 &u = previous.z;
    const Vec3 n = u.cross(direction);
    Frame f;
    f.z = direction;
    if (n.norm() <= kParallel) {
        Vec3 across = point - previous.origin;
        across -= across.dot(u) * u;
        f.origin = previous.origin + across;
        f.x = across.norm() > kMeeting ? Vec3(across.normalized()) : previous.x;
        return f;
    }
    // Closest points of the two lines: previous.origin + a u and point + b direction.
    const Vec3 w = point - previous.origin;
    const double b = w.cross(u).dot(n) / n.squaredNorm();
    f.origin = point + b * direction;
    Vec3 normal = f.origin - previous.origin;
    normal -= normal.dot(u) * u;
    f.x = normal.norm() > kMeeting ? Vec3(normal.normalized()) : Vec3(n.normalized());
    return f;
}

Mat4 frame_transform(const Frame &f) {
    Mat3 r;
    r.col(0) = f.x;
    r.col(1) = f.z.cross(f.x);
    r.col(2) = f.z;
    return make_transform(r, f.origin);
}

double signed_angle(const Vec3 &from, const Vec3 &to, const Vec3 &about) {
    return std::atan2(from.cross(to).dot(about), from.dot(to));
}

}  // namespace

int Chain::to_dh(amb_dh_row *rows, Mat4 &base, Mat4 &tool) {
    if (count_ == 0) return error_.fail(AMB_E_STATE, "the chain has no joints yet");
    if (!rows) return error_.fail(AMB_E_INVALID_ARGUMENT, "rows is NULL");

    // Frame 0 on line 1; its x is set once frame 1 is known.
    Frame previous{load_vec3(joints_[0].point), Vec3::Zero(), load_vec3(joints_[0].direction)};
    previous.x = any_perpendicular(previous.z);
    const Vec3 hand = hand_at_reference_.topRightCorner<3, 1>();
    Frame first{};
    for (std::int32_t i = 0; i < count_; ++i) {
        Frame f;
        if (i + 1 < count_) {
            f = next_frame(previous, load_vec3(joints_[i + 1].point), load_vec3(joints_[i + 1].direction));
        } else {
            // Frame n: on line n nearest the hand, x towards it.
            f.z = previous.z;
            f.origin = previous.origin + (hand - previous.origin).dot(f.z) * f.z;
            const Vec3 out = hand - f.origin;
            f.x = out.norm() > kMeeting ? Vec3(out.normalized()) : previous.x;
        }
        if (i == 0) {
            // Frame 0 takes frame 1's x (perpendicular to line 1) and the foot of the normal on line 1.
            previous.x = f.x;
            previous.origin = f.origin - (f.origin - previous.origin).dot(f.x) * f.x;
            first = previous;
        }
        const Vec3 step = f.origin - previous.origin;
        amb_dh_row &row = rows[i];
        row.type = joints_[i].type;
        row.robot_joint = joints_[i].robot_joint;
        row.theta_rad = signed_angle(previous.x, f.x, previous.z);
        row.d_m = step.dot(previous.z);
        row.a_m = step.dot(f.x);
        row.alpha_rad = signed_angle(previous.z, f.z, f.x);
        if (row.type == AMB_JOINT_REVOLUTE)
            row.theta_rad -= joints_[i].reference_position;
        else
            row.d_m -= joints_[i].reference_position;
        previous = f;
    }
    base = frame_transform(first);
    tool = rigid_inverse(frame_transform(previous)) * hand_at_reference_;
    error_.clear();
    return AMB_OK;
}

int Chain::set_dh(const amb_dh_row *rows, std::int32_t count, const Mat4 &base, const Mat4 &tool) {
    if (!rows) return error_.fail(AMB_E_INVALID_ARGUMENT, "rows is NULL");
    if (count < 1) return error_.fail(AMB_E_INVALID_ARGUMENT, "row count %d must be >= 1", count);
    if (count > config_.max_joints)
        return error_.fail(AMB_E_CAPACITY, "%d rows exceed max_joints %d", count, config_.max_joints);
    if (check_rigid(base, "base", error_) != AMB_OK || check_rigid(tool, "tool", error_) != AMB_OK)
        return AMB_E_INVALID_ARGUMENT;
    for (std::int32_t i = 0; i < count; ++i) {
        const amb_dh_row &row = rows[i];
        if (!std::isfinite(row.theta_rad) || !std::isfinite(row.d_m) || !std::isfinite(row.a_m) ||
            !std::isfinite(row.alpha_rad))
            return error_.fail(AMB_E_INVALID_ARGUMENT, "row %d has a value that is not finite", i);
    }
    // Joint i's line is frame i-1's z axis, at readings all zero.
    Mat4 frame = base;
    for (std::int32_t i = 0; i < count; ++i) {
        amb_joint &joint = staged_[i];
        joint.type = rows[i].type;
        joint.robot_joint = rows[i].robot_joint;
        store_vec3(frame.block<3, 1>(0, 2), joint.direction);
        store_vec3(frame.topRightCorner<3, 1>(), joint.point);
        joint.reference_position = 0.0;
        frame = frame * dh_transform(rows[i], 0.0);
    }
    return set(staged_, count, frame * tool);
}

}  // namespace amb::kin
