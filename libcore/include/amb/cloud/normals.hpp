// normals.hpp: surface normals of a depth map treated as a polygonal height map (Sec. 4.2.3).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "amb/cloud/depth_grid.hpp"

namespace amb {

// The unit normal at pixel (u, v), which must hold a reading: the weighted average of the normals of the
// four polygons around it, the triangles (p, down, right), (p, left, down), (p, up, left) and
// (p, right, up), each counted when both its neighbours are joined to p. Each triangle's normal is weighted
// by its area. The polygons' corners are the grid's surface points. Oriented towards the camera; (0, 0, 0)
// when no polygon exists.
Eigen::Vector3f polygon_normal(const DepthGrid &grid, std::int32_t u, std::int32_t v);

}  // namespace amb
