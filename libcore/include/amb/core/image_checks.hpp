// image_checks.hpp: the one check of an image a component is handed: it has pixels, it is the size the
// component was configured for, and its stride holds at least one row.
#pragma once

#include <cstdint>

#include "amb/core/error_text.hpp"

namespace amb {

// AMB_OK, or AMB_E_INVALID_ARGUMENT with `why` naming the image (`what`: "depth image", "frame") and what is
// wrong. stride and row_length are in the same unit: pixels, or bytes for packed RGB (row_length 3 * width).
int check_image(const void *pixels, std::int32_t width, std::int32_t height, std::int32_t stride,
                std::int32_t row_length, std::int32_t want_width, std::int32_t want_height, const char *what,
                ErrorText &why);

}  // namespace amb
