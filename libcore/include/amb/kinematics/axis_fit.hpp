// axis_fit.hpp: one joint's axis from every tracked hand pose of a sweep (Sec. 4.2.4, 5.1.5).
//
// The thesis decomposes the one motion from the first tracked pose to the last. Here every pose of the
// sweep counts. With T_k = (R_k, t_k) the hand's poses while only this joint moves, the joint's axis in
// the hand's own frame stays fixed, so
//   direction u maximises |sum_k R_k^T u|^2: the leading eigenvector of S S^T, S = sum_k R_k, and
//   a point c on it minimises sum_k |R_k^T (c - t_k) - mean|^2: a 3x3 linear system in the plane
//   perpendicular to u, whose matrix N (I - S S^T / N^2) shares the eigenvectors of S S^T;
// both are the sums over all pairs of poses of the pairwise screw conditions, computed in O(N). The same
// matrix, with the residuals' variance, gives the standard deviations of u and c. A sweep in which the hand
// barely turns is a prismatic joint: its direction is the principal direction of the hand's positions.
//
// A tracker's rotations can be short (or long) in scale over a sweep (a partial view of the hand turns
// a little less than the hand did), and the fit above then moves the point by about that scale error
// times the lever from the axis to the hand: 1.6% of 0.67 m is 11 mm. The joint's readings are the angles
// it turned (calibrated encoders). With angles_from_readings the sweep is then fitted again as one screw
// motion driven by the readings, phi_k = reading_k - reading_0:
//   R_k ~ Rot(u, phi_k) R_0',  t_k ~ Rot(u, phi_k) (t_0' - c) + c          (Eq. 4.10-4.11)
// over u, c (in the plane through the reference) and the hand's pose at the first reading (R_0', t_0'),
// minimising sum_k w_k (|t_k - t_k'|^2 + L^2 |log(R_k R_k'^T)|^2), L = kRotationLever_m, by Gauss-Newton
// from the fit above. Far from the axis the positions decide; near it the rotations. Huber weights w_k
// (scale: twice the median residual) keep a run of poorly tracked frames from pulling the axis.
#pragma once

#include <cstdint>

#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/kinematics.h"
#include "amb/kinematics/rigid.hpp"

namespace amb::kin {

class AxisFit {
public:
    using Config = amb_axis_fit_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, AxisFit *self);
    explicit AxisFit(const Config &config) : config_(config) {}

    void reset() { count_ = 0; }
    // AMB_E_CAPACITY past max_poses; a pose that is not rigid is refused.
    int add(const Mat4 &T_cam_hand, double reading);
    // reference: the point on the axis is the one nearest it (nullptr: the mean hand position).
    int solve(const Vec3 *reference, amb_axis_estimate &estimate);

    std::int32_t count() const { return count_; }
    const char *last_error() const { return error_.c_str(); }

private:
    struct Sample {
        double rotation[9];  // row-major
        double translation[3];
        double reading;
    };
    Mat3 rotation(std::int32_t k) const;
    Vec3 translation(std::int32_t k) const;
    // The hand's largest rotation away from its first pose.
    double largest_rotation() const;
    void solve_revolute(const Vec3 &reference, amb_axis_estimate &estimate) const;
    // The refinement by the readings' angles (see above); keeps the estimate when it cannot improve it.
    void refine_by_readings(const Vec3 &reference, amb_axis_estimate &estimate) const;
    void solve_prismatic(const Vec3 &reference, amb_axis_estimate &estimate) const;
    // Fits motion_k = slope * reading_k + offset; flips the direction (and motion) when the slope is negative
    // (Sec. 5.1.5: a rotation about -s is the negative rotation about s). motion is in sample order.
    void orient_by_readings(double *motion, amb_axis_estimate &estimate) const;

    Config config_;
    ErrorText error_;
    Sample *samples_ = nullptr;  // max_poses
    double *motion_ = nullptr;   // max_poses: angle or displacement of each pose, scratch for solve
    double *residual_ = nullptr; // max_poses: residual sizes, scratch for refine_by_readings
    std::int32_t count_ = 0;
};

}  // namespace amb::kin

struct amb_axis_fit : amb::kin::AxisFit {
    using AxisFit::AxisFit;
};
