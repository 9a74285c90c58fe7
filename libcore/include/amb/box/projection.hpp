// projection.hpp: the pinhole camera of Sec. 6.4.2.1 applied to points and directions of a face.
//
// A face's points lie in its plane z = 0, so of its pose U(b, f) in the camera frame only the first two
// columns and the translation matter: FacePlane keeps them as plain numbers, made once per face and
// evaluation, for the inner loops of the fitness.
#pragma once

#include <Eigen/Core>

#include "amb/core.h"

namespace amb {

// Points nearer the camera than this are not projected.
constexpr double kMinProjectedDepthM = 1e-3;

struct ProjectedPoint {
    double u, v;                           // Eq. 6.3: the image position
    double x_over_z, y_over_z, inverse_z;  // what the derivative of the projection needs
};

struct FacePlane {
    double ax, ay, az;  // U's first column: the face's x axis in the camera frame
    double bx, by, bz;  // its second column: the face's y axis
    double tx, ty, tz;  // its translation

    static FacePlane of(const Eigen::Matrix4d &U) {
        return {U(0, 0), U(1, 0), U(2, 0), U(0, 1), U(1, 1), U(2, 1), U(0, 3), U(1, 3), U(2, 3)};
    }

    // Eq. 6.2: v^C = U(b, f) v(e) for the face point (x, y, 0), and Eq. 6.3: its image. False when the point
    // is behind (or at) the camera.
    bool project(const amb_intrinsics &k, double x, double y, ProjectedPoint &out) const {
        const double z = az * x + bz * y + tz;
        if (!(z > kMinProjectedDepthM)) return false;
        out.inverse_z = 1.0 / z;
        out.x_over_z = (ax * x + bx * y + tx) * out.inverse_z;
        out.y_over_z = (ay * x + by * y + ty) * out.inverse_z;
        out.u = k.fx * out.x_over_z + k.cx;
        out.v = k.fy * out.y_over_z + k.cy;
        return true;
    }

    // The image of the face direction (dx, dy, 0) at a projected point: the projection's derivative applied
    // to it, in pixels per metre.
    Eigen::Vector2d image_direction(const amb_intrinsics &k, const ProjectedPoint &p, double dx, double dy) const {
        const double x = ax * dx + bx * dy, y = ay * dx + by * dy, z = az * dx + bz * dy;
        return {k.fx * (x - p.x_over_z * z) * p.inverse_z, k.fy * (y - p.y_over_z * z) * p.inverse_z};
    }
};

}  // namespace amb
