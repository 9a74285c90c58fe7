// png_writing.hpp: PNG files for the tests, written with libpng's simplified API (independent of the
// decoder under test).
#pragma once

#include <png.h>

#include <cstdint>
#include <string>
#include <vector>

namespace amb::openni2::test {

inline std::vector<std::uint8_t> encode_png(const void *pixels, int width, int height, bool depth) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = png_uint_32(width);
    image.height = png_uint_32(height);
    image.format = depth ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_RGB;
    png_alloc_size_t size = 0;
    png_image_write_to_memory(&image, nullptr, &size, 0, pixels, 0, nullptr);
    std::vector<std::uint8_t> bytes(size);
    png_image_write_to_memory(&image, bytes.data(), &size, 0, pixels, 0, nullptr);
    bytes.resize(size);
    return bytes;
}

inline void write_file(const std::string &path, const std::vector<std::uint8_t> &bytes) {
    FILE *f = std::fopen(path.c_str(), "wb");
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
}

inline void write_text(const std::string &path, const std::string &text) {
    FILE *f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
}

}  // namespace amb::openni2::test
