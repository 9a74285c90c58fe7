// chain.hpp: the arm as a zero-reference model (Mooring et al. 1991; Sec. 4.2.4.3).
//
// Each joint is a line in camera space at the reference pose (the pose at which the axes were measured)
// and the hand's pose M there. Forward kinematics is the product of exponentials
//     T_cam_hand(q) = exp(xi_1 dq_1) exp(xi_2 dq_2) ... exp(xi_n dq_n) M,   dq_i = q_i - q_i_ref,
// with exp(xi dq) the screw transform of Eq. 4.10: a rotation dq about the joint's line, or a displacement
// dq along it. Joints are in chain order from the camera; a neck joint, which moves the camera, enters the
// chain before the torso with the axis the camera sees it turn about. Each joint names the reading that
// drives it, so every call takes the robot's own vector of readings.
#pragma once

#include <cstdint>

#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/kinematics.h"
#include "amb/kinematics/rigid.hpp"

namespace amb::kin {

class Chain {
public:
    using Config = amb_chain_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, Chain *self);
    explicit Chain(const Config &config) : config_(config) {}

    // Replaces the chain after checking every joint; unchanged on error.
    int set(const amb_joint *joints, std::int32_t count, const Mat4 &T_cam_hand_reference);
    std::int32_t joint_count() const { return count_; }
    const amb_joint &joint(std::int32_t i) const { return joints_[i]; }

    // Product of exponentials at the readings (finite, joint_count of them, robot order).
    int forward(const double *readings, Mat4 &T_cam_hand);
    // Joint i's line moved by the joints before it, at the readings.
    int axes(const double *readings, amb_joint *moved);
    // Damped least squares within [lower, upper]; see amb_chain_inverse.
    int inverse(const Mat4 &T_cam_target, const double *lower, const double *upper, const amb_ik_options &options,
                double *readings, amb_ik_result *result);
    // Mooring's zero-reference to Denavit-Hartenberg conversion and back (denavit_hartenberg.cpp).
    int to_dh(amb_dh_row *rows, Mat4 &base, Mat4 &tool);
    int set_dh(const amb_dh_row *rows, std::int32_t count, const Mat4 &base, const Mat4 &tool);

    const char *last_error() const { return error_.c_str(); }

private:
    int check_readings(const double *readings, const char *what);
    // The prefix transform of every joint (transforms_[i] = product of the motions before joint i) and the
    // hand's pose; readings already checked.
    Mat4 propagate(const double *readings);
    // One damped-least-squares step from the readings at pose (just propagated), in place.
    void take_step(const Mat4 &pose, const Vector6 &error, const double *lower, const double *upper,
                   const amb_ik_options &options, double *readings);
    int check_ik_request(const Mat4 &target, const double *lower, const double *upper, const amb_ik_options &o,
                         const double *readings);

    Config config_;
    ErrorText error_;
    amb_joint *joints_ = nullptr;  // max_joints
    amb_joint *staged_ = nullptr;  // max_joints: joints of a DH table before set() checks them
    double *prefix_ = nullptr;     // 16 * max_joints: column-major Mat4 before each joint (scratch)
    double *columns_ = nullptr;    // 6 * max_joints: Jacobian columns (scratch for inverse)
    double *best_ = nullptr;       // max_joints: best readings of an inverse (scratch)
    double *steps_ = nullptr;      // max_joints: one inverse step, chain order (scratch)
    unsigned char *held_ = nullptr;  // max_joints: joints held at a limit during one inverse step
    Mat4 hand_at_reference_ = Mat4::Identity();
    std::int32_t count_ = 0;
};

// The motion of one joint moved by delta from its reference reading (Eq. 4.10 with theta = delta, d_s = 0
// for a revolute joint, theta = 0, d_s = delta for a prismatic one).
Mat4 joint_motion(const amb_joint &joint, double delta);

// AMB_OK when a joint's type, direction, point and reference reading are usable.
int check_joint(const amb_joint &joint, std::int32_t index, ErrorText &why);

}  // namespace amb::kin

struct amb_chain : amb::kin::Chain {
    using Chain::Chain;
};
