// screw.cpp: the screw decomposition of a rigid transform (Sec. 4.2.4.2).
#include "amb/kinematics/screw.hpp"

#include <cmath>

namespace amb::kin {

namespace {

// A motion shorter than this (metres) is no motion.
constexpr double kNoTranslation = 1e-12;

// Test points for Eq. 4.18: the reference and two points a metre from it, not collinear with it, so that
// at least one is a third of a metre or more from any axis.
constexpr int kTestPoints = 3;

}  // namespace

int decompose_screw(const Mat4 &t, const Vec3 &reference, double min_angle_rad, Screw &screw, ErrorText &why) {
    const Mat3 r = t.topLeftCorner<3, 3>();
    const Vec3 translation = t.topRightCorner<3, 1>();

    // Eq. 4.14 and 4.16: the axis is R's eigenvector of eigenvalue 1 and trace(R) = 1 + 2 cos(theta). The
    // unit quaternion q = (cos(theta/2), sin(theta/2) s) carries both; theta = 2 atan2(|v|, w) keeps
    // full precision near 0 and near pi, where acos((trace - 1) / 2) loses it.
    const Eigen::Quaterniond q = Eigen::Quaterniond(r).normalized();
    const double half_sine = q.vec().norm();
    const double theta = 2.0 * std::atan2(half_sine, std::fabs(q.w()));

    if (theta <= min_angle_rad) {
        // No rotation: a prismatic joint or no motion. Any position is on the axis (Sec. 4.2.4.2); the
        // reference is used.
        const double length = translation.norm();
        screw.angle_rad = 0.0;
        screw.point = reference;
        if (length <= kNoTranslation) {
            screw.kind = AMB_SCREW_IDENTITY;
            screw.direction = Vec3::UnitZ();
            screw.displacement_m = 0.0;
        } else {
            screw.kind = AMB_SCREW_TRANSLATION;
            screw.direction = translation / length;
            screw.displacement_m = length;
        }
        return AMB_OK;
    }

    const Vec3 s = (q.w() < 0.0 ? -1.0 : 1.0) / half_sine * q.vec();
    const double d_s = s.dot(translation);  // Eq. 4.17

    // Eq. 4.18: x' = T x - d_s s turns a test point x about the axis without the displacement. Of up to
    // three non-collinear test points the one farthest from the axis (longest chord x x') is used.
    const Vec3 candidates[kTestPoints] = {reference, reference + Vec3::UnitX(), reference + Vec3::UnitY()};
    Vec3 x = candidates[0], chord = Vec3::Zero();
    for (const Vec3 &candidate : candidates) {
        const Vec3 turned = r * candidate + translation - d_s * s;
        if ((turned - candidate).norm() > chord.norm()) {
            x = candidate;
            chord = turned - candidate;
        }
    }
    if (!(chord.norm() > 1e-12))
        return why.fail(AMB_E_INVALID_ARGUMENT, "no test point off the axis (rotation %.3g rad)", theta);

    // Eq. 4.19 and Fig. 4.9: x, x' and x'' = T x' - d_s s lie on a circle about the axis, and the planes
    // bisecting x x' and x' x'' meet on it. Within the circle's plane the centre lies on the bisector of
    // the chord, cot(theta/2) |chord| / 2 from its midpoint towards s x chord; at theta = pi the cotangent
    // is 0 and the centre is the midpoint of x and x' (the thesis's special case).
    const Vec3 centre = 0.5 * (x + x + chord) + (0.5 / std::tan(0.5 * theta)) * s.cross(chord);

    screw.kind = AMB_SCREW_ROTATION;
    screw.direction = s;
    screw.point = centre + (reference - centre).dot(s) * s;
    screw.angle_rad = theta;
    screw.displacement_m = d_s;
    return AMB_OK;
}

}  // namespace amb::kin
