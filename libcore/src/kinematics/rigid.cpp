// rigid.cpp: checking that what comes in through the C ABI is a rigid transform or a unit direction.
#include "amb/kinematics/rigid.hpp"

#include <cmath>

namespace amb::kin {

int check_rigid(const Mat4 &t, const char *what, ErrorText &why) {
    if (!t.allFinite()) return why.fail(AMB_E_INVALID_ARGUMENT, "%s has a value that is not finite", what);
    if (t.row(3).head<3>().cwiseAbs().maxCoeff() > kUnitTolerance || std::fabs(t(3, 3) - 1.0) > kUnitTolerance)
        return why.fail(AMB_E_INVALID_ARGUMENT, "%s: last row is (%g, %g, %g, %g), not (0, 0, 0, 1)", what, t(3, 0),
                        t(3, 1), t(3, 2), t(3, 3));
    const Mat3 r = t.topLeftCorner<3, 3>();
    const double off_orthonormal = (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff();
    if (off_orthonormal > kUnitTolerance)
        return why.fail(AMB_E_INVALID_ARGUMENT, "%s: rotation block is not orthonormal (R^T R - I up to %.3g)", what,
                        off_orthonormal);
    if (r.determinant() < 0.0)
        return why.fail(AMB_E_INVALID_ARGUMENT, "%s: rotation block is a reflection (determinant -1)", what);
    return AMB_OK;
}

int check_unit(const Vec3 &direction, const char *what, ErrorText &why) {
    if (!direction.allFinite()) return why.fail(AMB_E_INVALID_ARGUMENT, "%s is not finite", what);
    if (std::fabs(direction.norm() - 1.0) > kUnitTolerance)
        return why.fail(AMB_E_INVALID_ARGUMENT, "%s has length %.9g, not 1", what, direction.norm());
    return AMB_OK;
}

}  // namespace amb::kin
