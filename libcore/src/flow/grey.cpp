// grey.cpp: the grey image block matching works on, from the Kinect's colour image (Sec. 4.2.1).
#include "amb/flow.h"

extern "C" int amb_grey_from_rgb(const uint8_t *rgb, int32_t width, int32_t height, int32_t rgb_stride, uint8_t *grey,
                                 int32_t grey_stride) {
    if (!rgb || !grey || width <= 0 || height <= 0 || rgb_stride < 3 * width || grey_stride < width)
        return AMB_E_INVALID_ARGUMENT;
    for (int32_t v = 0; v < height; ++v) {
        const uint8_t *in = rgb + static_cast<ptrdiff_t>(v) * rgb_stride;
        uint8_t *out = grey + static_cast<ptrdiff_t>(v) * grey_stride;
        // ITU-R BT.601 luma, 0.299 R + 0.587 G + 0.114 B, in 8-bit fixed point (77 + 150 + 29 = 256).
        for (int32_t u = 0; u < width; ++u)
            out[u] = static_cast<uint8_t>((77 * in[3 * u] + 150 * in[3 * u + 1] + 29 * in[3 * u + 2] + 128) >> 8);
    }
    return AMB_OK;
}
