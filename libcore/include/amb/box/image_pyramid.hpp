// image_pyramid.hpp: the pyramid of Sec. 6.4.3, each level half the width and height of the one below.
//
// Level l + 1 pixel (x, y) stands for the 2x2 block (2x .. 2x + 1, 2y .. 2y + 1) of level l: it is an edge
// when any pixel of the block is, and takes the gradient and colour of the block's first edge pixel (in
// raster order; the top left one when none is). The camera of level l + 1 has half the focal lengths and
// the principal point (c - 0.5) / 2, so that a point projects onto the level pixel whose block it hits.
#pragma once

#include <cstdint>

#include "amb/box/box_images.hpp"
#include "amb/core/memory_layout.hpp"

namespace amb {

class ImagePyramid {
public:
    static constexpr std::int32_t kMaxLevels = 6;

    // Room for levels 1 .. levels - 1 of frames of camera's size (level 0 is the caller's frame).
    static void lay_out(MemoryLayout &layout, const amb_intrinsics &camera, std::int32_t levels, ImagePyramid *self);
    void build(const BoxImages &level_0);
    std::int32_t levels() const { return levels_; }
    const BoxImages &level(std::int32_t l) const { return images_[l]; }

private:
    std::int32_t levels_ = 1;
    BoxImages images_[kMaxLevels];
    // The pixels of levels 1 .., each width_l * height_l (colour twice that).
    std::uint8_t *edges_[kMaxLevels] = {};
    std::int16_t *gradient_x_[kMaxLevels] = {};
    std::int16_t *gradient_y_[kMaxLevels] = {};
    std::uint8_t *hue_saturation_[kMaxLevels] = {};
};

}  // namespace amb
