// image_pyramid.cpp: the pyramid of the initial search (Sec. 6.4.3) by 2x2 pooling.
#include "amb/box/image_pyramid.hpp"

namespace amb {

void ImagePyramid::lay_out(MemoryLayout &layout, const amb_intrinsics &camera, std::int32_t levels, ImagePyramid *self) {
    std::int32_t width = camera.width, height = camera.height;
    amb_intrinsics k = camera;
    if (self) {
        self->levels_ = levels;
        self->images_[0].camera = camera;
    }
    for (std::int32_t l = 1; l < levels; ++l) {
        width /= 2;
        height /= 2;
        k.fx *= 0.5;
        k.fy *= 0.5;
        k.cx = 0.5 * (k.cx - 0.5);
        k.cy = 0.5 * (k.cy - 0.5);
        k.width = width;
        k.height = height;
        const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        std::uint8_t *edges = layout.take<std::uint8_t>(pixels);
        std::int16_t *gx = layout.take<std::int16_t>(pixels);
        std::int16_t *gy = layout.take<std::int16_t>(pixels);
        std::uint8_t *hs = layout.take<std::uint8_t>(2 * pixels);
        if (!self) continue;
        self->edges_[l] = edges;
        self->gradient_x_[l] = gx;
        self->gradient_y_[l] = gy;
        self->hue_saturation_[l] = hs;
        self->images_[l] = BoxImages{edges, gx, gy, hs, width, height, width, k};
    }
}

void ImagePyramid::build(const BoxImages &level_0) {
    const amb_intrinsics camera = images_[0].camera;
    images_[0] = level_0;
    images_[0].camera = camera;
    for (std::int32_t l = 1; l < levels_; ++l) {
        const BoxImages &below = images_[l - 1];
        BoxImages &here = images_[l];
        for (std::int32_t y = 0; y < here.height; ++y)
            for (std::int32_t x = 0; x < here.width; ++x) {
                const std::int32_t top_left = 2 * y * below.stride + 2 * x;
                const std::int32_t block[4] = {top_left, top_left + 1, top_left + below.stride, top_left + below.stride + 1};
                std::int32_t chosen = top_left;
                bool edge = false;
                for (std::int32_t b = 0; b < 4 && !edge; ++b)
                    if (below.edges[block[b]]) {
                        chosen = block[b];
                        edge = true;
                    }
                const std::int32_t at = y * here.stride + x;
                edges_[l][at] = edge ? 255 : 0;
                gradient_x_[l][at] = below.gradient_x[chosen];
                gradient_y_[l][at] = below.gradient_y[chosen];
                hue_saturation_[l][2 * at] = below.hue_saturation[2 * chosen];
                hue_saturation_[l][2 * at + 1] = below.hue_saturation[2 * chosen + 1];
            }
    }
}

}  // namespace amb
