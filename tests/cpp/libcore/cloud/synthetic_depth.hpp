// synthetic_depth.hpp: analytic ground truth for the cloud, ICP and surfel tests.
//
// A scene is a few primitives (spheres, boxes, planes) in an object frame. Rendering casts the ray of every
// pixel centre and keeps the nearest hit: the Kinect's uint16 millimetre depth (rounded, optionally with
// Gaussian axial noise), the true point and the true normal, and the primitive's colour.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "amb/amb.h"

namespace amb::test {

struct Sphere {
    Eigen::Vector3d centre;
    double radius;
};

// A box with its own pose in the object frame.
struct OrientedBox {
    Eigen::Isometry3d T_object_box;
    Eigen::Vector3d half_size;
};

// A cylinder of the given radius around the segment a-b, closed by hemispheres: a finger.
struct Capsule {
    Eigen::Vector3d a, b;
    double radius;
};

// The points x with normal . x = offset.
struct Plane {
    Eigen::Vector3d normal;
    double offset;
};

struct Rendering {
    std::vector<std::uint16_t> depth_mm;  // 0 where no primitive is hit
    std::vector<std::uint8_t> rgb;        // 3 per pixel
    std::vector<Eigen::Vector3d> points;  // true hit points, camera frame (valid where depth_mm > 0)
    std::vector<Eigen::Vector3d> normals; // true unit normals facing the camera
    std::vector<int> primitive;           // which primitive was hit, -1 for none
    amb_depth_image depth_view() const { return {depth_mm.data(), width, height, width}; }
    amb_rgb_image rgb_view() const { return {rgb.data(), width, height, 3 * width}; }
    int width = 0, height = 0;
};

class Scene {
public:
    void add(const Sphere &s, const Eigen::Vector3i &colour = {200, 50, 50});
    void add(const OrientedBox &b, const Eigen::Vector3i &colour = {50, 200, 50});
    void add(const Plane &p, const Eigen::Vector3i &colour = {50, 50, 200});
    void add(const Capsule &c, const Eigen::Vector3i &colour = {200, 150, 120});
    // Renders the scene seen from a camera with T_cam_object; noise_sigma_m > 0 adds Gaussian axial noise
    // (seeded, so a rendering is repeatable) before the millimetre rounding.
    Rendering render(const amb_intrinsics &camera, const Eigen::Isometry3d &T_cam_object, double noise_sigma_m = 0.0,
                     unsigned seed = 1) const;
    // Distance from a point of the object frame to the nearest surface of the scene's spheres, boxes and
    // capsules (planes are left out: they are the background).
    double distance_to_surface(const Eigen::Vector3d &p_object) const;

private:
    struct Primitive {
        int kind;  // 0 sphere, 1 box, 2 plane, 3 capsule
        Sphere sphere;
        OrientedBox box;
        Plane plane;
        Capsule capsule;
        Eigen::Vector3i colour;
    };
    std::vector<Primitive> primitives_;
};

// The Kinect of the thesis: 640x480, f = 525 px.
amb_intrinsics kinect_camera();

// A rotation of angle_rad about a unit axis, and a translation.
Eigen::Isometry3d pose(const Eigen::Vector3d &axis, double angle_rad, const Eigen::Vector3d &translation);

// A hand about 20 cm long: a flat palm, four fingers of different lengths and a thumb as capsules, and no
// symmetry, so that it constrains all six degrees of freedom. Its frame is at the palm's centre.
Scene hand_like_object();

}  // namespace amb::test
