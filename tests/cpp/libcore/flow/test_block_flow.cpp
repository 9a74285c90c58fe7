// The block flow component (Sec. 4.2.1): its configuration, its frames, sub-pixel refinement against an
// analytic shift, and no allocation per frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "flow_test_support.hpp"

namespace {


using amb::test::FlowInMemory;
using amb::test::GreyImage;
using amb::test::flow_config;
using amb::test::random_image;

std::string config_error(const amb_block_flow_config &c) {
    char why[AMB_ERROR_TEXT_BYTES] = {};
    EXPECT_EQ(amb_block_flow_check_config(&c, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_block_flow_bytes_required(&c), 0u);
    return why;
}

TEST(BlockFlow, RefusesBadConfigsNamingWhatIsWrong) {
    EXPECT_NE(config_error(flow_config(640, 480, 0, AMB_FLOW_KERNEL_AUTO)).find("radius 0"), std::string::npos);
    EXPECT_NE(config_error(flow_config(640, 480, 33, AMB_FLOW_KERNEL_AUTO)).find("radius 33"), std::string::npos);
    EXPECT_NE(config_error(flow_config(7, 480, 8, AMB_FLOW_KERNEL_AUTO)).find("7x480"), std::string::npos);
    EXPECT_NE(config_error(flow_config(640, 480, 8, static_cast<amb_flow_kernel>(9))).find("kernel 9"), std::string::npos);
    amb_block_flow_config negative = flow_config(640, 480, 8, AMB_FLOW_KERNEL_AUTO);
    negative.still_margin = -1;
    EXPECT_NE(config_error(negative).find("still_margin -1"), std::string::npos);
    EXPECT_NE(config_error(flow_config(640, 480, 8, AMB_FLOW_KERNEL_AUTO, static_cast<amb_flow_subpixel>(5)))
                  .find("subpixel 5"),
              std::string::npos);
    if (!amb_flow_kernel_available(AMB_FLOW_KERNEL_AVX2)) {
        EXPECT_NE(config_error(flow_config(640, 480, 8, AMB_FLOW_KERNEL_AVX2)).find("avx2"), std::string::npos);
    }
    EXPECT_EQ(amb_block_flow_check_config(nullptr, nullptr, 0), AMB_E_INVALID_ARGUMENT);
}

TEST(BlockFlow, AutoPicksAnAvailableKernelAndTheGridCoversWholeBlocks) {
    FlowInMemory flow(flow_config(645, 479, 8, AMB_FLOW_KERNEL_AUTO));
    ASSERT_EQ(flow.status, AMB_OK);
    EXPECT_NE(amb_block_flow_kernel(flow.handle), AMB_FLOW_KERNEL_AUTO);
    EXPECT_TRUE(amb_flow_kernel_available(amb_block_flow_kernel(flow.handle)));
    EXPECT_EQ(amb_block_flow_blocks_x(flow.handle), 80);
    EXPECT_EQ(amb_block_flow_blocks_y(flow.handle), 59);
}

TEST(BlockFlow, MotionStartsWithTheSecondFrameAndRestartForgetsThePrevious) {
    FlowInMemory flow(flow_config(64, 48, 4, AMB_FLOW_KERNEL_AUTO));
    ASSERT_EQ(flow.status, AMB_OK);
    const GreyImage a = random_image(64, 48, 1);
    const GreyImage b = amb::test::shifted(a, 2, -1, random_image(64, 48, 2));
    const amb_grey_image va = a.view(), vb = b.view();
    ASSERT_EQ(amb_block_flow_push(flow.handle, &va), AMB_OK);
    EXPECT_FALSE(amb_block_flow_has_motion(flow.handle));
    ASSERT_EQ(amb_block_flow_push(flow.handle, &vb), AMB_OK);
    EXPECT_TRUE(amb_block_flow_has_motion(flow.handle));
    const amb_block_motion &centre = amb_block_flow_motions(flow.handle)[2 * 8 + 3];
    EXPECT_EQ(centre.search_dx, 2);
    EXPECT_EQ(centre.search_dy, -1);
    amb_block_flow_restart(flow.handle);
    ASSERT_EQ(amb_block_flow_push(flow.handle, &vb), AMB_OK);
    EXPECT_FALSE(amb_block_flow_has_motion(flow.handle));
    ASSERT_EQ(amb_block_flow_push(flow.handle, &va), AMB_OK);
    EXPECT_EQ(amb_block_flow_motions(flow.handle)[2 * 8 + 3].search_dx, -2);
}

TEST(BlockFlow, RefusesFramesOfTheWrongShapeAndKeepsItsState) {
    FlowInMemory flow(flow_config(64, 48, 4, AMB_FLOW_KERNEL_AUTO));
    ASSERT_EQ(flow.status, AMB_OK);
    const GreyImage small = random_image(32, 48, 1);
    const amb_grey_image wrong = small.view();
    EXPECT_EQ(amb_block_flow_push(flow.handle, &wrong), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_block_flow_last_error(flow.handle)).find("32x48"), std::string::npos);
    const GreyImage good = random_image(64, 48, 1);
    amb_grey_image narrow = good.view();
    narrow.stride = 10;
    EXPECT_EQ(amb_block_flow_push(flow.handle, &narrow), AMB_E_INVALID_ARGUMENT);
    amb_grey_image empty = good.view();
    empty.pixels = nullptr;
    EXPECT_EQ(amb_block_flow_push(flow.handle, &empty), AMB_E_INVALID_ARGUMENT);
    EXPECT_FALSE(amb_block_flow_has_motion(flow.handle));
    EXPECT_EQ(amb_block_flow_push(nullptr, &wrong), AMB_E_INVALID_ARGUMENT);
}

TEST(BlockFlow, RefusesMemoryTooSmallOrMisaligned) {
    const amb_block_flow_config c = flow_config(64, 48, 4, AMB_FLOW_KERNEL_AUTO);
    const std::size_t bytes = amb_block_flow_bytes_required(&c);
    void *memory = std::aligned_alloc(AMB_ALIGNMENT, bytes + AMB_ALIGNMENT);
    amb_block_flow *flow = nullptr;
    EXPECT_EQ(amb_block_flow_init(memory, bytes - 1, &c, &flow), AMB_E_MEMORY_TOO_SMALL);
    EXPECT_EQ(amb_block_flow_init(static_cast<char *>(memory) + 1, bytes, &c, &flow), AMB_E_MISALIGNED);
    EXPECT_EQ(flow, nullptr);
    std::free(memory);
}

TEST(BlockFlow, AStillMarginKeepsNoiseOnAFlatBlockFromMoving) {
    // A flat grey wall seen twice with camera noise (the grey of the Kinect's colour noise of 2 levels
    // per channel: 1.4 levels), and one textured patch that moves by (3, 2).
    GreyImage a(64, 48), b(64, 48);
    std::mt19937 random(4);
    std::normal_distribution<double> noise(0.0, 1.4);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            a.at(x, y) = static_cast<std::uint8_t>(std::lround(120 + noise(random)));
            b.at(x, y) = static_cast<std::uint8_t>(std::lround(120 + noise(random)));
        }
    const GreyImage patch = random_image(16, 16, 5);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) a.at(16 + x, 16 + y) = patch.at(x, y), b.at(19 + x, 18 + y) = patch.at(x, y);
    const amb_grey_image va = a.view(), vb = b.view();
    int moved_flat[2] = {0, 0};
    for (int margin : {0, 64}) {
        amb_block_flow_config c = flow_config(64, 48, 8, AMB_FLOW_KERNEL_AUTO);
        c.still_margin = margin;
        FlowInMemory flow(c);
        ASSERT_EQ(flow.status, AMB_OK);
        amb_block_flow_push(flow.handle, &va);
        amb_block_flow_push(flow.handle, &vb);
        const amb_block_motion *m = amb_block_flow_motions(flow.handle);
        for (int by = 0; by < 6; ++by)
            for (int bx = 0; bx < 8; ++bx) {
                const bool on_patch = bx >= 2 && bx <= 3 && by >= 2 && by <= 3;
                const amb_block_motion &block = m[by * 8 + bx];
                if (on_patch) {
                    EXPECT_EQ(block.search_dx, 3);
                    EXPECT_EQ(block.search_dy, 2);
                } else if (bx > 4 || by > 4) {
                    const bool moved = block.search_dx != 0 || block.search_dy != 0;
                    moved_flat[margin > 0] += moved;
                }
            }
    }
    EXPECT_GT(moved_flat[0], 5) << "without a margin, noise moves flat blocks anywhere";
    EXPECT_EQ(moved_flat[1], 0);
}

TEST(BlockFlow, NoAllocationPerFrame) {
    FlowInMemory flow(flow_config(640, 480, 8, AMB_FLOW_KERNEL_AUTO, AMB_FLOW_SUBPIXEL_PARABOLA));
    ASSERT_EQ(flow.status, AMB_OK);
    const GreyImage a = random_image(640, 480, 1), b = amb::test::shifted(a, 3, 1, a);
    const amb_grey_image va = a.view(), vb = b.view();
    amb::test::CountAllocations scope;
    for (int i = 0; i < 200; ++i) ASSERT_EQ(amb_block_flow_push(flow.handle, i % 2 ? &vb : &va), AMB_OK);
    EXPECT_EQ(scope.count(), 0u);
}

// A band-limited random texture that can be sampled at any real position: the sum of many plane waves
// of random direction and phase, their frequencies drawn from a Gaussian spectrum (noise smoothed by a
// Gaussian of 1 pixel), so that every block is textured in every direction and a shift is exact.
struct RandomField {
    explicit RandomField(std::uint32_t seed) {
        std::mt19937 random(seed);
        std::normal_distribution<double> frequency(0.0, 1.0 / (2 * M_PI * 1.0));  // cycles per pixel
        std::uniform_real_distribution<double> phase(0.0, 2 * M_PI);
        for (auto &w : waves) w = {2 * M_PI * frequency(random), 2 * M_PI * frequency(random), phase(random)};
    }
    double operator()(double x, double y) const {
        double sum = 0;
        for (const auto &w : waves) sum += std::sin(w.kx * x + w.ky * y + w.phase);
        return 128 + 60 * sum / std::sqrt(waves.size() / 2.0);
    }
    struct Wave { double kx, ky, phase; };
    std::array<Wave, 200> waves;
};

GreyImage render(const RandomField &texture, int width, int height, double shift_x, double shift_y) {
    GreyImage image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.at(x, y) = static_cast<std::uint8_t>(std::clamp<long>(std::lround(texture(x - shift_x, y - shift_y)), 0, 255));
    return image;
}

struct SubpixelErrors {
    double mean_abs;      // mean |error| over the interior blocks and both components
    double median_x, median_y;  // median signed error of each component
};

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// The errors of the refined motion over the interior blocks, for a known sub-pixel shift.
SubpixelErrors subpixel_errors(amb_flow_subpixel method, double shift_x, double shift_y) {
    const RandomField texture(3);
    const GreyImage a = render(texture, 160, 120, 0, 0), b = render(texture, 160, 120, shift_x, shift_y);
    FlowInMemory flow(flow_config(160, 120, 4, AMB_FLOW_KERNEL_AUTO, method));
    const amb_grey_image va = a.view(), vb = b.view();
    amb_block_flow_push(flow.handle, &va);
    amb_block_flow_push(flow.handle, &vb);
    std::vector<double> errors_x, errors_y;
    double sum = 0;
    for (int by = 1; by < 14; ++by)
        for (int bx = 1; bx < 19; ++bx) {
            const amb_block_motion &m = amb_block_flow_motions(flow.handle)[by * 20 + bx];
            errors_x.push_back(m.dx - shift_x);
            errors_y.push_back(m.dy - shift_y);
            sum += std::abs(errors_x.back()) + std::abs(errors_y.back());
        }
    return {sum / (2 * errors_x.size()), median(errors_x), median(errors_y)};
}

// Sec. 4.2.1's optional refinement. The equiangular fit is the right model for a SAD, whose cost grows
// linearly away from the minimum; the parabola pulls estimates towards whole pixels.
TEST(BlockFlow, SubpixelRefinementRecoversAnAnalyticShift) {
    for (double shift : {0.2, 0.35, 0.5, 0.75, 1.3, -0.6}) {
        const SubpixelErrors integer = subpixel_errors(AMB_FLOW_SUBPIXEL_NONE, shift, -shift / 2);
        const SubpixelErrors parabola = subpixel_errors(AMB_FLOW_SUBPIXEL_PARABOLA, shift, -shift / 2);
        const SubpixelErrors equiangular = subpixel_errors(AMB_FLOW_SUBPIXEL_EQUIANGULAR, shift, -shift / 2);
        std::printf("shift (%.2f, %.2f): mean |error| integer %.3f parabola %.3f equiangular %.3f px; "
                    "median error equiangular (%.3f, %.3f), parabola (%.3f, %.3f)\n",
                    shift, -shift / 2, integer.mean_abs, parabola.mean_abs, equiangular.mean_abs, equiangular.median_x,
                    equiangular.median_y, parabola.median_x, parabola.median_y);
        EXPECT_LT(equiangular.mean_abs, 0.1) << "shift " << shift;
        EXPECT_LT(std::abs(equiangular.median_x), 0.1) << "shift " << shift;
        EXPECT_LT(std::abs(equiangular.median_y), 0.1) << "shift " << shift;
        EXPECT_LT(parabola.mean_abs, 0.15) << "shift " << shift;
        EXPECT_LT(parabola.mean_abs, integer.mean_abs) << "shift " << shift;
    }
}

// Flicker: the light dims by 20% between two frames of a low-contrast texture moved by (2, 1). Matched
// as they are, the dimmed frame's offset outweighs the texture and blocks go astray; scaled back to the
// first frame's brightness, every block finds the shift again.
TEST(BlockFlow, NormalisingBrightnessKeepsFlickerFromMovingBlocks) {
    const RandomField texture(5);
    GreyImage a(160, 120), b(160, 120);
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x) {
            a.at(x, y) = static_cast<std::uint8_t>(std::lround(128 + 0.2 * (texture(x, y) - 128)));
            b.at(x, y) = static_cast<std::uint8_t>(std::lround(0.8 * (128 + 0.2 * (texture(x - 2, y - 1) - 128))));
        }
    const amb_grey_image va = a.view(), vb = b.view();
    int found[2] = {0, 0}, interior = 0;
    for (int normalise : {0, 1}) {
        amb_block_flow_config c = flow_config(160, 120, 4, AMB_FLOW_KERNEL_AUTO);
        c.normalise_brightness = normalise;
        FlowInMemory flow(c);
        ASSERT_EQ(flow.status, AMB_OK);
        ASSERT_EQ(amb_block_flow_push(flow.handle, &va), AMB_OK);
        ASSERT_EQ(amb_block_flow_push(flow.handle, &vb), AMB_OK);
        interior = 0;
        for (int by = 1; by < 14; ++by)
            for (int bx = 1; bx < 19; ++bx, ++interior) {
                const amb_block_motion &m = amb_block_flow_motions(flow.handle)[by * 20 + bx];
                found[normalise] += m.search_dx == 2 && m.search_dy == 1;
            }
    }
    std::printf("blocks finding the shift: %d of %d as given, %d normalised\n", found[0], interior, found[1]);
    EXPECT_LT(found[0], interior * 3 / 4);
    EXPECT_EQ(found[1], interior);
    amb_block_flow_config bad = flow_config(160, 120, 4, AMB_FLOW_KERNEL_AUTO);
    bad.normalise_brightness = 2;
    EXPECT_NE(config_error(bad).find("normalise_brightness 2"), std::string::npos);
}

TEST(GreyFromRgb, WeighsTheChannelsAsBt601) {
    const std::uint8_t rgb[2 * 3 * 2] = {255, 0, 0, 0, 255, 0, /* row 1 */ 0, 0, 255, 10, 200, 30};
    std::uint8_t grey[2 * 2];
    ASSERT_EQ(amb_grey_from_rgb(rgb, 2, 2, 6, grey, 2), AMB_OK);
    EXPECT_EQ(grey[0], (77 * 255 + 128) >> 8);
    EXPECT_EQ(grey[1], (150 * 255 + 128) >> 8);
    EXPECT_EQ(grey[2], (29 * 255 + 128) >> 8);
    EXPECT_NEAR(grey[3], 0.299 * 10 + 0.587 * 200 + 0.114 * 30, 1.0);
    EXPECT_EQ(amb_grey_from_rgb(rgb, 2, 2, 5, grey, 2), AMB_E_INVALID_ARGUMENT);
}

}  // namespace
