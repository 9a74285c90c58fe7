// normals.cpp: the normal of a depth-map pixel from its four neighbouring polygons (Sec. 4.2.3).
#include "amb/cloud/normals.hpp"

namespace amb {

Eigen::Vector3f polygon_normal(const DepthGrid &grid, std::int32_t u, std::int32_t v) {
    // Neighbours in turn around p: right, down, left, up. Consecutive pairs span the four polygons, and
    // (next - p) x (previous - p) faces the camera for image-plane winding (x right, y down, z forward).
    static constexpr std::int32_t du[4] = {1, 0, -1, 0};
    static constexpr std::int32_t dv[4] = {0, 1, 0, -1};
    bool joined[4];
    for (int k = 0; k < 4; ++k) joined[k] = grid.joined(u, v, u + du[k], v + dv[k]);
    // Sec. 4.2.3: the sum of the unnormalised triangle normals (twice each area times its unit normal) is
    // the area-weighted average direction.
    Eigen::Vector3f sum;
    if (joined[0] && joined[1] && joined[2] && joined[3]) {
        // All four: D x R + L x D + U x L + R x U with edges from p, which is (down - up) x (right - left).
        sum = (grid.surface_point(u, v + 1) - grid.surface_point(u, v - 1)).cross(grid.surface_point(u + 1, v) - grid.surface_point(u - 1, v));
    } else {
        const Eigen::Vector3f p = grid.surface_point(u, v);
        Eigen::Vector3f edge[4];
        for (int k = 0; k < 4; ++k)
            if (joined[k]) edge[k] = grid.surface_point(u + du[k], v + dv[k]) - p;
        sum.setZero();
        for (int k = 0; k < 4; ++k) {
            const int next = (k + 1) % 4;
            if (joined[k] && joined[next]) sum += edge[next].cross(edge[k]);
        }
    }
    const float length = sum.norm();
    if (!(length > 0.0f)) return Eigen::Vector3f::Zero();
    sum /= length;
    return sum.dot(grid.surface_point(u, v)) > 0.0f ? Eigen::Vector3f(-sum) : sum;
}

}  // namespace amb
