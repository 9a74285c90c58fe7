// kinematics_support.hpp: what the kinematics tests share: seeded random geometry and components in
// caller memory.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>

#include "amb/amb.h"

namespace amb::test {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

inline Vec3 random_unit(std::mt19937 &rng) {
    std::normal_distribution<double> normal;
    Vec3 v;
    do v = Vec3(normal(rng), normal(rng), normal(rng));
    while (v.norm() < 1e-3);
    return v.normalized();
}

inline Mat3 random_rotation(std::mt19937 &rng) {
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    return Eigen::AngleAxisd(angle(rng), random_unit(rng)).toRotationMatrix();
}

inline Mat4 make_pose(const Mat3 &r, const Vec3 &t) {
    Mat4 m = Mat4::Identity();
    m.topLeftCorner<3, 3>() = r;
    m.topRightCorner<3, 1>() = t;
    return m;
}

// Row-major copies for the C ABI.
inline std::vector<double> row_major(const Mat4 &m) {
    std::vector<double> out(16);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[4 * r + c] = m(r, c);
    return out;
}

inline Mat4 from_row_major(const double *m) {
    Mat4 out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out(r, c) = m[4 * r + c];
    return out;
}

// Rotation (rad) and translation (m) between two poses.
inline double rotation_between(const Mat4 &a, const Mat4 &b) {
    return Eigen::AngleAxisd(Mat3(a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>())).angle();
}
inline double translation_between(const Mat4 &a, const Mat4 &b) {
    return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

// Distance from point p to the line (point c, unit direction u).
inline double distance_to_line(const Vec3 &p, const Vec3 &c, const Vec3 &u) {
    const Vec3 d = p - c;
    return (d - d.dot(u) * u).norm();
}

// A component of libcore in memory of its own.
template <class Handle, class Config, std::size_t (*Bytes)(const Config *),
          int (*Init)(void *, std::size_t, const Config *, Handle **)>
struct InMemory {
    explicit InMemory(const Config &config) {
        bytes = Bytes(&config);
        memory = std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT);
        status = Init(memory, bytes, &config, &handle);
    }
    ~InMemory() { std::free(memory); }
    InMemory(const InMemory &) = delete;
    InMemory &operator=(const InMemory &) = delete;
    std::size_t bytes = 0;
    void *memory = nullptr;
    Handle *handle = nullptr;
    int status = AMB_E_STATE;
};

using ChainInMemory = InMemory<amb_chain, amb_chain_config, amb_chain_bytes_required, amb_chain_init>;
using AxisFitInMemory = InMemory<amb_axis_fit, amb_axis_fit_config, amb_axis_fit_bytes_required, amb_axis_fit_init>;

// A random arm of n joints: lines through a box of about a metre in front of the camera, every fourth
// joint prismatic when with_prismatic, robot_joint a shuffled order, a random hand pose.
struct RandomArm {
    std::vector<amb_joint> joints;
    Mat4 hand = Mat4::Identity();
};

inline RandomArm random_arm(std::mt19937 &rng, int n, bool with_prismatic) {
    std::uniform_real_distribution<double> coordinate(-0.4, 0.4), reference(-0.5, 0.5);
    RandomArm arm;
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (int i = 0; i < n; ++i) {
        amb_joint j{};
        j.type = with_prismatic && i % 4 == 3 ? AMB_JOINT_PRISMATIC : AMB_JOINT_REVOLUTE;
        j.robot_joint = order[i];
        const Vec3 u = random_unit(rng), c(coordinate(rng), coordinate(rng), 0.8 + coordinate(rng));
        for (int k = 0; k < 3; ++k) {
            j.direction[k] = u[k];
            j.point[k] = c[k];
        }
        j.reference_position = reference(rng);
        arm.joints.push_back(j);
    }
    arm.hand = make_pose(random_rotation(rng), Vec3(coordinate(rng), coordinate(rng), 0.8 + coordinate(rng)));
    return arm;
}

}  // namespace amb::test
