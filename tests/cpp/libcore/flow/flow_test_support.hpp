// flow_test_support.hpp: components in aligned memory and synthetic grey images for the flow tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

#include "amb/amb.h"

namespace amb::test {

// A libcore component initialised in its own aligned block, freed at the end of the scope.
template <class Handle, class Config>
struct InMemory {
    using BytesRequired = std::size_t (*)(const Config *);
    using Init = int (*)(void *, std::size_t, const Config *, Handle **);
    InMemory(const Config &config, BytesRequired bytes_required, Init init) {
        bytes = bytes_required(&config);
        memory = std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT + AMB_ALIGNMENT);
        status = init(memory, bytes, &config, &handle);
    }
    ~InMemory() { std::free(memory); }
    InMemory(const InMemory &) = delete;
    InMemory &operator=(const InMemory &) = delete;
    std::size_t bytes = 0;
    void *memory = nullptr;
    Handle *handle = nullptr;
    int status = AMB_E_STATE;
};

struct FlowInMemory : InMemory<amb_block_flow, amb_block_flow_config> {
    explicit FlowInMemory(const amb_block_flow_config &c)
        : InMemory(c, amb_block_flow_bytes_required, amb_block_flow_init) {}
};
struct WaveInMemory : InMemory<amb_wave, amb_wave_config> {
    explicit WaveInMemory(const amb_wave_config &c) : InMemory(c, amb_wave_bytes_required, amb_wave_init) {}
};
struct TrackerInMemory : InMemory<amb_template_tracker, amb_template_tracker_config> {
    explicit TrackerInMemory(const amb_template_tracker_config &c)
        : InMemory(c, amb_template_tracker_bytes_required, amb_template_tracker_init) {}
};

// A grey image that owns its pixels.
struct GreyImage {
    GreyImage(int width, int height) : width(width), height(height), pixels(static_cast<std::size_t>(width) * height) {}
    std::uint8_t &at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
    amb_grey_image view() const { return {pixels.data(), width, height, width}; }
    int width, height;
    std::vector<std::uint8_t> pixels;
};

// Uniform noise: every block is textured, every SAD minimum unique.
inline GreyImage random_image(int width, int height, std::uint32_t seed) {
    GreyImage image(width, height);
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> value(0, 255);
    for (auto &p : image.pixels) p = static_cast<std::uint8_t>(value(random));
    return image;
}

// The image moved by (dx, dy) pixels: out(x, y) = in(x - dx, y - dy), uncovered pixels from `fill`.
inline GreyImage shifted(const GreyImage &in, int dx, int dy, const GreyImage &fill) {
    GreyImage out = fill;
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            const int sx = x - dx, sy = y - dy;
            if (sx >= 0 && sy >= 0 && sx < in.width && sy < in.height) out.at(x, y) = in.at(sx, sy);
        }
    return out;
}

inline amb_block_flow_config flow_config(int width, int height, int radius, amb_flow_kernel kernel,
                                         amb_flow_subpixel subpixel = AMB_FLOW_SUBPIXEL_NONE) {
    amb_block_flow_config c{};
    c.width = width;
    c.height = height;
    c.radius = radius;
    c.kernel = kernel;
    c.subpixel = subpixel;
    return c;
}

}  // namespace amb::test
