// image_checks.cpp: see image_checks.hpp.
#include "amb/core/image_checks.hpp"

namespace amb {

int check_image(const void *pixels, std::int32_t width, std::int32_t height, std::int32_t stride,
                std::int32_t row_length, std::int32_t want_width, std::int32_t want_height, const char *what,
                ErrorText &why) {
    if (!pixels) return why.fail(AMB_E_INVALID_ARGUMENT, "%s has no pixels", what);
    if (width != want_width || height != want_height)
        return why.fail(AMB_E_INVALID_ARGUMENT, "%s is %dx%d, not the configured %dx%d", what, width, height,
                        want_width, want_height);
    if (stride < row_length)
        return why.fail(AMB_E_INVALID_ARGUMENT, "%s stride %d is less than its row of %d", what, stride, row_length);
    return AMB_OK;
}

}  // namespace amb
