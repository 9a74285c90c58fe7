// box_images.hpp: one level of a frame as the fitness reads it: the caller's images (level 0) or a level
// of the initial search's pyramid, with the camera scaled to it.
#pragma once

#include <cstdint>

#include "amb/box.h"

namespace amb {

struct BoxImages {
    const std::uint8_t *edges = nullptr;
    const std::int16_t *gradient_x = nullptr;
    const std::int16_t *gradient_y = nullptr;
    const std::uint8_t *hue_saturation = nullptr;
    std::int32_t width = 0, height = 0, stride = 0;
    amb_intrinsics camera{};

    static BoxImages of(const amb_box_frame &frame, const amb_intrinsics &camera) {
        return {frame.edges, frame.gradient_x, frame.gradient_y, frame.hue_saturation,
                frame.width, frame.height, frame.stride, camera};
    }
    // Whether pixel (u, v), rounded to the nearest, is inside; sets the index of that pixel.
    bool pixel_at(double u, double v, std::int32_t &index) const {
        const double x = u + 0.5, y = v + 0.5;
        if (!(x >= 0.0 && y >= 0.0 && x < width && y < height)) return false;
        index = static_cast<std::int32_t>(y) * stride + static_cast<std::int32_t>(x);
        return true;
    }
};

}  // namespace amb
