// png_decoder.cpp: libpng over an in-memory file and a bump arena (see png_decoder.hpp).
#include "png_decoder.hpp"

#include <png.h>

#include <cstdio>
#include <cstring>

namespace amb::openni2 {

namespace {
constexpr std::size_t kArenaAlignment = 16;
}

// libpng's callbacks; a struct so that it can reach the decoder's private members as a friend.
struct PngCallbacks {
    static PngDecoder &decoder(png_structp png, bool error_side) {
        return *static_cast<PngDecoder *>(error_side ? png_get_error_ptr(png) : png_get_mem_ptr(png));
    }
    static png_voidp allocate(png_structp png, png_alloc_size_t bytes) {
        return decoder(png, false).allocate(bytes);
    }
    static void release(png_structp, png_voidp) {}  // the arena is reset as a whole before each image
    static void on_error(png_structp png, png_const_charp message) {
        decoder(png, true).fail(message);
        png_longjmp(png, 1);
    }
    static void on_warning(png_structp, png_const_charp) {}
    static void read(png_structp png, png_bytep out, png_size_t bytes) {
        auto &d = *static_cast<PngDecoder *>(png_get_io_ptr(png));
        if (d.input_size_ - d.input_read_ < bytes) png_error(png, "the file ends inside the image data");
        std::memcpy(out, d.input_ + d.input_read_, bytes);
        d.input_read_ += bytes;
    }
};

PngDecoder::PngDecoder(std::size_t arena_bytes)
    : arena_(new std::uint8_t[arena_bytes]), arena_bytes_(arena_bytes) {}

void *PngDecoder::allocate(std::size_t bytes) {
    std::size_t start = (arena_used_ + kArenaAlignment - 1) / kArenaAlignment * kArenaAlignment;
    if (start + bytes > arena_bytes_) return nullptr;  // libpng reports the failure as out of memory
    arena_used_ = start + bytes;
    return arena_.get() + start;
}

void PngDecoder::fail(const char *message) { std::snprintf(error_, sizeof error_, "%s", message); }

bool PngDecoder::decode(const std::uint8_t *png_bytes, std::size_t size, PngFormat format, std::int32_t width,
                        std::int32_t height, void *pixels) {
    error_[0] = '\0';
    arena_used_ = 0;
    input_ = png_bytes;
    input_size_ = size;
    input_read_ = 0;
    if (size < 8 || png_sig_cmp(png_bytes, 0, 8) != 0) {
        fail("not a PNG file (bad signature)");
        return false;
    }
    png_structp png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, this, PngCallbacks::on_error,
                                               PngCallbacks::on_warning, this, PngCallbacks::allocate,
                                               PngCallbacks::release);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        fail("the PNG decoder's arena is too small");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_set_read_fn(png, this, PngCallbacks::read);
    png_read_info(png, info);

    const int bit_depth = png_get_bit_depth(png, info);
    const int colour_type = png_get_color_type(png, info);
    const bool wanted = format == PngFormat::gray16 ? bit_depth == 16 && colour_type == PNG_COLOR_TYPE_GRAY
                                                    : bit_depth == 8 && colour_type == PNG_COLOR_TYPE_RGB;
    if (!wanted) {
        std::snprintf(error_, sizeof error_, "expected %s, found bit depth %d, colour type %d",
                      format == PngFormat::gray16 ? "16-bit greyscale" : "8-bit RGB", bit_depth, colour_type);
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    if (png_get_image_width(png, info) != png_uint_32(width) ||
        png_get_image_height(png, info) != png_uint_32(height)) {
        std::snprintf(error_, sizeof error_, "expected %dx%d pixels, found %ux%u", width, height,
                      png_get_image_width(png, info), png_get_image_height(png, info));
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) {
        fail("interlaced PNGs are not supported");
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    if (format == PngFormat::gray16) png_set_swap(png);  // PNG stores 16-bit samples big-endian
#endif
    png_read_update_info(png, info);

    const std::size_t row_bytes = std::size_t(width) * (format == PngFormat::gray16 ? 2 : 3);
    auto *row = static_cast<std::uint8_t *>(pixels);
    for (std::int32_t y = 0; y < height; ++y, row += row_bytes) png_read_row(png, row, nullptr);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

}  // namespace amb::openni2
