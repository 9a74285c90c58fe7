// The fixture driver's PNG decoder: exact pixels, no heap allocation per image, clear errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "png_decoder.hpp"
#include "png_writing.hpp"

namespace amb::openni2 {
namespace {

constexpr int kWidth = 64, kHeight = 48;

std::vector<std::uint16_t> depth_ramp() {
    std::vector<std::uint16_t> depth(kWidth * kHeight);
    for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = std::uint16_t(i * 37 % 10000 + (i % 3 ? 0 : 300));
    return depth;
}

TEST(PngDecoder, DecodesDepthAndColourExactly) {
    const std::vector<std::uint16_t> depth = depth_ramp();
    std::vector<std::uint8_t> rgb(3 * kWidth * kHeight);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t(i * 7 + 1);
    PngDecoder decoder;
    std::vector<std::uint16_t> depth_out(depth.size());
    std::vector<std::uint8_t> rgb_out(rgb.size());
    const auto depth_png = test::encode_png(depth.data(), kWidth, kHeight, true);
    const auto rgb_png = test::encode_png(rgb.data(), kWidth, kHeight, false);
    ASSERT_TRUE(decoder.decode(depth_png.data(), depth_png.size(), PngFormat::gray16, kWidth, kHeight,
                               depth_out.data()))
        << decoder.error();
    ASSERT_TRUE(decoder.decode(rgb_png.data(), rgb_png.size(), PngFormat::rgb8, kWidth, kHeight, rgb_out.data()))
        << decoder.error();
    EXPECT_EQ(depth_out, depth);
    EXPECT_EQ(rgb_out, rgb);
}

TEST(PngDecoder, DecodingFrameAfterFrameAllocatesNothing) {
    const std::vector<std::uint16_t> depth = depth_ramp();
    const auto png = test::encode_png(depth.data(), kWidth, kHeight, true);
    PngDecoder decoder;
    std::vector<std::uint16_t> out(depth.size());
    amb::test::CountAllocations scope;
    for (int i = 0; i < 50; ++i)
        ASSERT_TRUE(decoder.decode(png.data(), png.size(), PngFormat::gray16, kWidth, kHeight, out.data()));
    EXPECT_EQ(scope.count(), 0u);
}

TEST(PngDecoder, SaysWhatIsWrong) {
    const std::vector<std::uint16_t> depth = depth_ramp();
    const auto png = test::encode_png(depth.data(), kWidth, kHeight, true);
    PngDecoder decoder;
    std::vector<std::uint8_t> out(3 * kWidth * kHeight);

    EXPECT_FALSE(decoder.decode(png.data(), png.size(), PngFormat::rgb8, kWidth, kHeight, out.data()));
    EXPECT_NE(std::string(decoder.error()).find("expected 8-bit RGB"), std::string::npos) << decoder.error();

    EXPECT_FALSE(decoder.decode(png.data(), png.size(), PngFormat::gray16, kWidth + 2, kHeight, out.data()));
    EXPECT_NE(std::string(decoder.error()).find("expected 66x48 pixels, found 64x48"), std::string::npos);

    EXPECT_FALSE(decoder.decode(png.data(), png.size() / 2, PngFormat::gray16, kWidth, kHeight, out.data()));
    EXPECT_NE(std::string(decoder.error()).find("ends inside"), std::string::npos) << decoder.error();

    std::vector<std::uint8_t> damaged = png;
    damaged[damaged.size() / 2] ^= 0x55;  // inside the image data: its checksum no longer matches
    EXPECT_FALSE(decoder.decode(damaged.data(), damaged.size(), PngFormat::gray16, kWidth, kHeight, out.data()));
    EXPECT_STRNE(decoder.error(), "");

    const std::uint8_t text[] = "not a png at all";
    EXPECT_FALSE(decoder.decode(text, sizeof text, PngFormat::gray16, kWidth, kHeight, out.data()));
    EXPECT_STREQ(decoder.error(), "not a PNG file (bad signature)");
}

TEST(PngDecoder, AnArenaTooSmallIsAnError) {
    const std::vector<std::uint16_t> depth = depth_ramp();
    const auto png = test::encode_png(depth.data(), kWidth, kHeight, true);
    PngDecoder decoder(4096);
    std::vector<std::uint16_t> out(depth.size());
    EXPECT_FALSE(decoder.decode(png.data(), png.size(), PngFormat::gray16, kWidth, kHeight, out.data()));
    EXPECT_STRNE(decoder.error(), "");
}

}  // namespace
}  // namespace amb::openni2
