// chain.cpp: the zero-reference model's joints and its forward kinematics (product of exponentials).
#include "amb/kinematics/chain.hpp"

#include <cmath>
#include <cstdio>

#include "amb/kinematics/screw.hpp"

namespace amb::kin {

int Chain::check_config(const Config &c, ErrorText &why) {
    if (c.max_joints < 1) return why.fail(AMB_E_INVALID_ARGUMENT, "max_joints %d must be >= 1", c.max_joints);
    return AMB_OK;
}

void Chain::lay_out(MemoryLayout &layout, const Config &c, Chain *self) {
    const std::size_t n = static_cast<std::size_t>(c.max_joints);
    amb_joint *joints = layout.take<amb_joint>(n);
    amb_joint *staged = layout.take<amb_joint>(n);
    double *prefix = layout.take<double>(16 * n);
    double *columns = layout.take<double>(6 * n);
    double *best = layout.take<double>(n);
    double *steps = layout.take<double>(n);
    unsigned char *held = layout.take<unsigned char>(n);
    if (self) {
        self->joints_ = joints;
        self->staged_ = staged;
        self->prefix_ = prefix;
        self->columns_ = columns;
        self->best_ = best;
        self->steps_ = steps;
        self->held_ = held;
    }
}

Mat4 joint_motion(const amb_joint &joint, double delta) {
    const Vec3 s = load_vec3(joint.direction);
    if (joint.type == AMB_JOINT_PRISMATIC) return screw_transform(s, Vec3::Zero(), 0.0, delta);
    return screw_transform(s, load_vec3(joint.point), delta, 0.0);
}

int check_joint(const amb_joint &joint, std::int32_t index, ErrorText &why) {
    if (joint.type != AMB_JOINT_REVOLUTE && joint.type != AMB_JOINT_PRISMATIC)
        return why.fail(AMB_E_INVALID_ARGUMENT, "joint %d: type %d is neither revolute (0) nor prismatic (1)", index,
                        joint.type);
    char what[40];
    std::snprintf(what, sizeof what, "joint %d direction", index);
    if (check_unit(load_vec3(joint.direction), what, why) != AMB_OK) return AMB_E_INVALID_ARGUMENT;
    if (!load_vec3(joint.point).allFinite())
        return why.fail(AMB_E_INVALID_ARGUMENT, "joint %d: point is not finite", index);
    if (!std::isfinite(joint.reference_position))
        return why.fail(AMB_E_INVALID_ARGUMENT, "joint %d: reference_position is not finite", index);
    return AMB_OK;
}

int Chain::set(const amb_joint *joints, std::int32_t count, const Mat4 &T_cam_hand_reference) {
    if (!joints && count > 0) return error_.fail(AMB_E_INVALID_ARGUMENT, "joints is NULL");
    if (count < 1) return error_.fail(AMB_E_INVALID_ARGUMENT, "joint count %d must be >= 1", count);
    if (count > config_.max_joints)
        return error_.fail(AMB_E_CAPACITY, "%d joints exceed max_joints %d", count, config_.max_joints);
    for (std::int32_t i = 0; i < count; ++i) {
        if (check_joint(joints[i], i, error_) != AMB_OK) return AMB_E_INVALID_ARGUMENT;
        if (joints[i].robot_joint < 0 || joints[i].robot_joint >= count)
            return error_.fail(AMB_E_INVALID_ARGUMENT, "joint %d: robot_joint %d is outside 0..%d", i,
                               joints[i].robot_joint, count - 1);
        for (std::int32_t j = 0; j < i; ++j)
            if (joints[j].robot_joint == joints[i].robot_joint)
                return error_.fail(AMB_E_INVALID_ARGUMENT, "joints %d and %d are both driven by robot_joint %d", j, i,
                                   joints[i].robot_joint);
    }
    if (check_rigid(T_cam_hand_reference, "T_cam_hand_reference", error_) != AMB_OK) return AMB_E_INVALID_ARGUMENT;
    for (std::int32_t i = 0; i < count; ++i) joints_[i] = joints[i];
    count_ = count;
    hand_at_reference_ = T_cam_hand_reference;
    error_.clear();
    return AMB_OK;
}

int Chain::check_readings(const double *readings, const char *what) {
    if (count_ == 0) return error_.fail(AMB_E_STATE, "the chain has no joints yet");
    if (!readings) return error_.fail(AMB_E_INVALID_ARGUMENT, "%s is NULL", what);
    for (std::int32_t i = 0; i < count_; ++i)
        if (!std::isfinite(readings[i])) return error_.fail(AMB_E_INVALID_ARGUMENT, "%s[%d] is not finite", what, i);
    return AMB_OK;
}

Mat4 Chain::propagate(const double *readings) {
    Mat4 t = Mat4::Identity();
    for (std::int32_t i = 0; i < count_; ++i) {
        Eigen::Map<Mat4>(prefix_ + 16 * i) = t;
        const amb_joint &joint = joints_[i];
        t = t * joint_motion(joint, readings[joint.robot_joint] - joint.reference_position);
    }
    return t * hand_at_reference_;
}

int Chain::forward(const double *readings, Mat4 &T_cam_hand) {
    if (const int status = check_readings(readings, "readings"); status != AMB_OK) return status;
    T_cam_hand = propagate(readings);
    return AMB_OK;
}

int Chain::axes(const double *readings, amb_joint *moved) {
    if (const int status = check_readings(readings, "readings"); status != AMB_OK) return status;
    if (!moved) return error_.fail(AMB_E_INVALID_ARGUMENT, "joints is NULL");
    propagate(readings);
    for (std::int32_t i = 0; i < count_; ++i) {
        const Eigen::Map<const Mat4> before(prefix_ + 16 * i);
        moved[i] = joints_[i];
        store_vec3(before.topLeftCorner<3, 3>() * load_vec3(joints_[i].direction), moved[i].direction);
        store_vec3(before.topLeftCorner<3, 3>() * load_vec3(joints_[i].point) + before.topRightCorner<3, 1>(),
                   moved[i].point);
    }
    return AMB_OK;
}

}  // namespace amb::kin
