// depth_smoothing.cpp: masked box mean of the depth map as two passes of sliding integer sums.
#include "amb/cloud/depth_smoothing.hpp"

#include <algorithm>
#include <cstddef>

namespace amb {

void smooth_depth(const amb_depth_image &depth, const std::uint8_t *mask, std::int32_t width, const amb_pixel_rect &roi,
                  std::int32_t radius, const SmoothingBuffers &b, float *out) {
    // Rows: sums over [u - radius, u + radius] clipped to the roi.
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        const std::uint16_t *z = depth.depth_mm + static_cast<std::ptrdiff_t>(v) * depth.stride;
        const std::uint8_t *m = mask + static_cast<std::ptrdiff_t>(v) * width;
        std::int32_t *sum = b.row_sum_mm + static_cast<std::ptrdiff_t>(v) * width;
        std::int32_t *count = b.row_count + static_cast<std::ptrdiff_t>(v) * width;
        std::int32_t s = 0, c = 0;
        for (std::int32_t u = roi.u_min; u <= std::min(roi.u_max, roi.u_min + radius - 1); ++u)
            if (m[u]) s += z[u], ++c;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
            const std::int32_t enter = u + radius, leave = u - radius - 1;
            if (enter <= roi.u_max && m[enter]) s += z[enter], ++c;
            if (leave >= roi.u_min && m[leave]) s -= z[leave], --c;
            sum[u] = s;
            count[u] = c;
        }
    }
    // Columns, one row at a time: running sums of the row sums per column.
    for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) b.column_sum_mm[u] = 0, b.column_count[u] = 0;
    for (std::int32_t v = roi.v_min; v <= std::min(roi.v_max, roi.v_min + radius - 1); ++v)
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
            b.column_sum_mm[u] += b.row_sum_mm[static_cast<std::ptrdiff_t>(v) * width + u];
            b.column_count[u] += b.row_count[static_cast<std::ptrdiff_t>(v) * width + u];
        }
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        const std::int32_t enter = v + radius, leave = v - radius - 1;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
            if (enter <= roi.v_max) {
                b.column_sum_mm[u] += b.row_sum_mm[static_cast<std::ptrdiff_t>(enter) * width + u];
                b.column_count[u] += b.row_count[static_cast<std::ptrdiff_t>(enter) * width + u];
            }
            if (leave >= roi.v_min) {
                b.column_sum_mm[u] -= b.row_sum_mm[static_cast<std::ptrdiff_t>(leave) * width + u];
                b.column_count[u] -= b.row_count[static_cast<std::ptrdiff_t>(leave) * width + u];
            }
        }
        const std::uint16_t *z = depth.depth_mm + static_cast<std::ptrdiff_t>(v) * depth.stride;
        float *smoothed = out + static_cast<std::ptrdiff_t>(v) * width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u)
            smoothed[u] = 1e-3f * (b.column_count[u] > 0 ? static_cast<float>(b.column_sum_mm[u]) / static_cast<float>(b.column_count[u])
                                                         : static_cast<float>(z[u]));
    }
}

}  // namespace amb
