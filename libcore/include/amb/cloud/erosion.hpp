// erosion.hpp: morphological erosion of a binary mask with a square (Sec. 4.2.3).
#pragma once

#include <cstdint>

#include "amb/cloud.h"

namespace amb {

// out(p) = 1 exactly when mask(q) != 0 for every pixel q of the (2 radius + 1)^2 square centred on p;
// pixels outside roi count as 0. Only pixels inside roi are written. mask and out are width-wide images
// and may be the same buffer; row_pass is an image of the same size and column_runs holds width counters.
void erode_square(const std::uint8_t *mask, std::uint8_t *out, std::uint8_t *row_pass, std::int32_t *column_runs,
                  std::int32_t width, const amb_pixel_rect &roi, std::int32_t radius);

}  // namespace amb
