// polygon.hpp: the plane geometry the box model checks its outline and hinges with. Polygons are arrays
// of x, y pairs, closed from the last point back to the first.
#pragma once

#include <cstdint>

namespace amb {

// The signed area (shoelace), positive for a counter-clockwise polygon (x right, y up).
double signed_area(const double *xy, std::int32_t count);

// Whether point (x, y) is inside the polygon (crossing number; a point on the boundary may go either way).
bool polygon_contains(const double *xy, std::int32_t count, double x, double y);

// Whether the closed segments a-b and c-d share a point (touching counts).
bool segments_meet(const double *a, const double *b, const double *c, const double *d);

}  // namespace amb
