// depth_smoothing.cpp: masked box mean of the depth map as two passes of sliding integer sums.
#include "amb/cloud/depth_smoothing.hpp"

#include <algorithm>
#include <cstddef>

namespace amb {
namespace {

// Row v's sums over [u - radius, u + radius] clipped to the roi, into its slot of the ring.
void sum_row(const amb_depth_image &depth, const std::uint8_t *mask, std::int32_t width, const amb_pixel_rect &roi,
             std::int32_t radius, std::int32_t v, const SmoothingBuffers &b) {
    const std::uint16_t *z = depth.depth_mm + static_cast<std::ptrdiff_t>(v) * depth.stride;
    const std::uint8_t *m = mask + static_cast<std::ptrdiff_t>(v) * width;
    const std::ptrdiff_t slot = static_cast<std::ptrdiff_t>(v % smoothing_ring_rows(radius)) * width;
    std::int32_t *sum = b.row_sum_mm + slot;
    std::uint8_t *count = b.row_count + slot;
    std::int32_t s = 0, c = 0;
    for (std::int32_t u = roi.u_min; u <= std::min(roi.u_max, roi.u_min + radius - 1); ++u)
        if (m[u]) s += z[u], ++c;
    for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
        const std::int32_t enter = u + radius, leave = u - radius - 1;
        if (enter <= roi.u_max && m[enter]) s += z[enter], ++c;
        if (leave >= roi.u_min && m[leave]) s -= z[leave], --c;
        sum[u] = s;
        count[u] = static_cast<std::uint8_t>(c);
    }
}

// The column sums gain (sign +1) or lose (sign -1) row v's sums.
void add_row(std::int32_t v, std::int32_t sign, std::int32_t width, const amb_pixel_rect &roi, std::int32_t radius,
             const SmoothingBuffers &b) {
    const std::ptrdiff_t slot = static_cast<std::ptrdiff_t>(v % smoothing_ring_rows(radius)) * width;
    for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
        b.column_sum_mm[u] += sign * b.row_sum_mm[slot + u];
        b.column_count[u] += sign * b.row_count[slot + u];
    }
}

}  // namespace

void smooth_depth(const amb_depth_image &depth, const std::uint8_t *mask, std::int32_t width, const amb_pixel_rect &roi,
                  std::int32_t radius, const SmoothingBuffers &b, float *out) {
    // Columns, one row at a time: running sums of the row sums per column. A row's sums are made as it
    // enters the square and kept in the ring until it leaves, 2 radius + 1 rows later.
    for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) b.column_sum_mm[u] = 0, b.column_count[u] = 0;
    for (std::int32_t v = roi.v_min; v <= std::min(roi.v_max, roi.v_min + radius - 1); ++v) {
        sum_row(depth, mask, width, roi, radius, v, b);
        add_row(v, +1, width, roi, radius, b);
    }
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        const std::int32_t enter = v + radius, leave = v - radius - 1;
        if (enter <= roi.v_max) {
            sum_row(depth, mask, width, roi, radius, enter, b);
            add_row(enter, +1, width, roi, radius, b);
        }
        if (leave >= roi.v_min) add_row(leave, -1, width, roi, radius, b);
        const std::uint16_t *z = depth.depth_mm + static_cast<std::ptrdiff_t>(v) * depth.stride;
        float *smoothed = out + static_cast<std::ptrdiff_t>(v) * width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u)
            smoothed[u] = 1e-3f * (b.column_count[u] > 0 ? static_cast<float>(b.column_sum_mm[u]) / static_cast<float>(b.column_count[u])
                                                         : static_cast<float>(z[u]));
    }
}

}  // namespace amb
