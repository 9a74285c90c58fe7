// polygon.cpp: signed area, containment and segment intersection in the plane.
#include "amb/box/polygon.hpp"

#include <algorithm>

namespace amb {
namespace {

// Twice the signed area of the triangle a, b, c: > 0 when it turns counter-clockwise.
double orientation(const double *a, const double *b, const double *c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Whether c, collinear with a-b, lies within the segment's bounding box.
bool within(const double *a, const double *b, const double *c) {
    return std::min(a[0], b[0]) <= c[0] && c[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= c[1] &&
           c[1] <= std::max(a[1], b[1]);
}

int sign(double v) { return (v > 0) - (v < 0); }

}  // namespace

double signed_area(const double *xy, std::int32_t count) {
    double twice = 0.0;
    for (std::int32_t i = 0, j = count - 1; i < count; j = i++)
        twice += xy[2 * j] * xy[2 * i + 1] - xy[2 * i] * xy[2 * j + 1];
    return 0.5 * twice;
}

bool polygon_contains(const double *xy, std::int32_t count, double x, double y) {
    bool inside = false;
    for (std::int32_t i = 0, j = count - 1; i < count; j = i++) {
        const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
    }
    return inside;
}

bool segments_meet(const double *a, const double *b, const double *c, const double *d) {
    const int o1 = sign(orientation(a, b, c)), o2 = sign(orientation(a, b, d));
    const int o3 = sign(orientation(c, d, a)), o4 = sign(orientation(c, d, b));
    if (o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
           (o4 == 0 && within(c, d, b));
}

}  // namespace amb
