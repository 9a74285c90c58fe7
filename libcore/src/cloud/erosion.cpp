// erosion.cpp: square erosion as two passes of run lengths, O(1) per pixel whatever the radius.
#include "amb/cloud/erosion.hpp"

#include <cstddef>

namespace amb {

void erode_square(const std::uint8_t *mask, std::uint8_t *out, std::uint8_t *row_pass, std::int32_t *column_runs,
                  std::int32_t width, const amb_pixel_rect &roi, std::int32_t radius) {
    const std::int32_t span = 2 * radius + 1;
    // Rows: row_pass(u) = 1 when the run of set pixels ending at u + radius is at least span long (runs
    // start at the roi's edge, so pixels within radius of it come out 0; the far edge is cleared after).
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        const std::uint8_t *in = mask + static_cast<std::ptrdiff_t>(v) * width;
        std::uint8_t *row = row_pass + static_cast<std::ptrdiff_t>(v) * width;
        std::int32_t run = 0;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) {
            run = in[u] ? run + 1 : 0;
            if (u - radius >= roi.u_min) row[u - radius] = run >= span;
        }
        for (std::int32_t u = roi.u_max - radius + 1; u <= roi.u_max; ++u)
            if (u >= roi.u_min) row[u] = 0;
    }
    // Columns, one row at a time: a run counter per column.
    for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) column_runs[u] = 0;
    for (std::int32_t v = roi.v_min; v <= roi.v_max; ++v) {
        const std::uint8_t *row = row_pass + static_cast<std::ptrdiff_t>(v) * width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) column_runs[u] = row[u] ? column_runs[u] + 1 : 0;
        if (v - radius < roi.v_min) continue;
        std::uint8_t *result = out + static_cast<std::ptrdiff_t>(v - radius) * width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) result[u] = column_runs[u] >= span;
    }
    for (std::int32_t v = roi.v_max - radius + 1; v <= roi.v_max; ++v) {
        if (v < roi.v_min) continue;
        std::uint8_t *result = out + static_cast<std::ptrdiff_t>(v) * width;
        for (std::int32_t u = roi.u_min; u <= roi.u_max; ++u) result[u] = 0;
    }
}

}  // namespace amb
