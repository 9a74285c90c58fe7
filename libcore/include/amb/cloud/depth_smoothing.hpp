// depth_smoothing.hpp: a masked mean filter of the depth map, for steadier normals (beyond Sec. 4.2.3).
//
// The four-polygon normals of Sec. 4.2.3 difference neighbouring depths one pixel apart, so the Kinect's
// millimetre-scale noise tilts them by tens of degrees. Averaging the depth over a small square first (only
// pixels of the mask, i.e. readings free of discontinuities) steadies them; the points keep their raw depth.
#pragma once

#include <cstdint>

#include "amb/cloud.h"

namespace amb {

// The rows of row sums smooth_depth keeps at once: the 2 radius + 1 rows of a square, and the one leaving it.
constexpr std::int32_t smoothing_ring_rows(std::int32_t radius) { return 2 * radius + 2; }

// Working memory of smooth_depth: a ring of smoothing_ring_rows(radius) rows of width row sums and counts,
// and two width-long rows of column sums.
struct SmoothingBuffers {
    std::int32_t *row_sum_mm;
    std::uint8_t *row_count;  // at most 2 radius + 1 <= 255
    std::int32_t *column_sum_mm;
    std::int32_t *column_count;
};

// out(p) = mean depth in metres of the pixels q with mask(q) != 0 in the (2 radius + 1)^2 square around p,
// for every pixel p of roi (p's own depth where the square holds no such pixel). Exact integer sums, O(1)
// per pixel; radius <= 127.
void smooth_depth(const amb_depth_image &depth, const std::uint8_t *mask, std::int32_t width, const amb_pixel_rect &roi,
                  std::int32_t radius, const SmoothingBuffers &buffers, float *out);

}  // namespace amb
