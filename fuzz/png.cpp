// Fuzz target: the fixture driver's PNG decoder, with its fixed arena. The first three bytes choose the
// size the fixture's camera expects (1..128 pixels each way) and the format; the rest is the PNG.
#include "fuzz_input.hpp"
#include "png_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    static amb::openni2::PngDecoder decoder;
    static std::uint8_t pixels[128 * 128 * 3 + 16];
    if (size < 3) return 0;
    const std::int32_t width = 1 + data[0] % 128, height = 1 + data[1] % 128;
    const amb::openni2::PngFormat format = data[2] & 1 ? amb::openni2::PngFormat::rgb8 : amb::openni2::PngFormat::gray16;
    const std::size_t bytes = std::size_t(width) * height * (format == amb::openni2::PngFormat::rgb8 ? 3 : 2);
    for (std::size_t i = bytes; i < sizeof pixels; ++i) pixels[i] = 0x5A;
    const bool decoded = decoder.decode(data + 3, size - 3, format, width, height, pixels);
    if (!decoded && decoder.error()[0] == '\0') amb::fuzz::property_failed("png", "a failure without a reason");
    for (std::size_t i = bytes; i < sizeof pixels; ++i)
        if (pixels[i] != 0x5A) amb::fuzz::property_failed("png", "a write past the image");
    return 0;
}
