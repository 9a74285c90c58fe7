// png_decoder.hpp: decodes one PNG held in memory straight into caller memory, with no heap allocation.
//
// libpng and zlib get their working memory from an arena the decoder owns (sized once at construction and
// reset before every image), so decoding frame after frame never touches the heap. Only the two formats of
// a fixture are accepted: 16-bit greyscale (depth in millimetres) and 8-bit RGB (colour).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

namespace amb::openni2 {

enum class PngFormat { gray16, rgb8 };

class PngDecoder {
public:
    explicit PngDecoder(std::size_t arena_bytes = std::size_t(1) << 20);

    // Decodes png (size bytes) into pixels: width x height values of the format, rows packed, 16-bit values
    // in host order. On failure returns false and error() says what is wrong.
    bool decode(const std::uint8_t *png, std::size_t size, PngFormat format, std::int32_t width,
                std::int32_t height, void *pixels);
    const char *error() const { return error_; }

private:
    friend struct PngCallbacks;
    void *allocate(std::size_t bytes);
    void fail(const char *message);

    std::unique_ptr<std::uint8_t[]> arena_;
    std::size_t arena_bytes_ = 0, arena_used_ = 0;
    const std::uint8_t *input_ = nullptr;
    std::size_t input_size_ = 0, input_read_ = 0;
    char error_[160] = {};
};

}  // namespace amb::openni2
