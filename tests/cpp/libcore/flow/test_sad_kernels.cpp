// Block matching (Sec. 4.2.1): every SIMD kernel gives exactly the reference's integer motion, on random,
// tied and flat images, at the borders and for every search radius.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flow_test_support.hpp"

namespace {

using amb::test::FlowInMemory;
using amb::test::GreyImage;
using amb::test::flow_config;
using amb::test::random_image;

// The motions of each kernel that runs on this CPU for the pair (first, second).
std::vector<std::vector<amb_block_motion>> motions_by_kernel(const GreyImage &first, const GreyImage &second, int radius,
                                                             amb_flow_subpixel subpixel, std::vector<std::string> *names) {
    std::vector<std::vector<amb_block_motion>> all;
    for (amb_flow_kernel kernel :
         {AMB_FLOW_KERNEL_SCALAR, AMB_FLOW_KERNEL_SSE2, AMB_FLOW_KERNEL_AVX2, AMB_FLOW_KERNEL_NEON}) {
        if (!amb_flow_kernel_available(kernel)) continue;
        FlowInMemory flow(flow_config(first.width, first.height, radius, kernel, subpixel));
        EXPECT_EQ(flow.status, AMB_OK);
        const amb_grey_image a = first.view(), b = second.view();
        EXPECT_EQ(amb_block_flow_push(flow.handle, &a), AMB_OK);
        EXPECT_EQ(amb_block_flow_push(flow.handle, &b), AMB_OK);
        const int blocks = amb_block_flow_blocks_x(flow.handle) * amb_block_flow_blocks_y(flow.handle);
        const amb_block_motion *m = amb_block_flow_motions(flow.handle);
        all.emplace_back(m, m + blocks);
        names->push_back(amb_flow_kernel_name(kernel));
    }
    return all;
}

// Exact equality of every field (the floats too: the same costs give the same refinement).
void expect_all_kernels_agree(const GreyImage &first, const GreyImage &second, int radius,
                              amb_flow_subpixel subpixel = AMB_FLOW_SUBPIXEL_NONE) {
    std::vector<std::string> names;
    const auto all = motions_by_kernel(first, second, radius, subpixel, &names);
    ASSERT_GE(all.size(), 1u);
    const int blocks_x = first.width / 8;
    for (std::size_t k = 1; k < all.size(); ++k) {
        int mismatches = 0;
        for (std::size_t b = 0; b < all[0].size(); ++b) {
            const amb_block_motion &ref = all[0][b], &got = all[k][b];
            const bool same = ref.search_dx == got.search_dx && ref.search_dy == got.search_dy && ref.sad == got.sad &&
                              ref.dx == got.dx && ref.dy == got.dy;
            if (!same && ++mismatches <= 3)
                ADD_FAILURE() << names[k] << " differs from scalar at block (" << b % blocks_x << ", " << b / blocks_x
                              << ") radius " << radius << ": (" << got.search_dx << ", " << got.search_dy << ") sad "
                              << got.sad << " vs (" << ref.search_dx << ", " << ref.search_dy << ") sad " << ref.sad;
        }
        EXPECT_EQ(mismatches, 0) << names[k] << ", radius " << radius;
    }
}

// An image of few grey levels: many displacements tie on SAD, so the tie-break decides.
GreyImage few_levels(int width, int height, std::uint32_t seed, int levels) {
    GreyImage image = random_image(width, height, seed);
    for (auto &p : image.pixels) p = static_cast<std::uint8_t>(p % levels * (255 / (levels - 1)));
    return image;
}

TEST(SadKernels, SimdPathsExistWhereEveryCpuHasThemAndNowhereElse) {
#if defined(__x86_64__)
    EXPECT_TRUE(amb_flow_kernel_available(AMB_FLOW_KERNEL_SSE2));
    EXPECT_FALSE(amb_flow_kernel_available(AMB_FLOW_KERNEL_NEON));
    if (!amb_flow_kernel_available(AMB_FLOW_KERNEL_AVX2))
        std::printf("note: this CPU has no AVX2; the AVX2 kernel is not compared here\n");
#elif defined(__aarch64__)
    EXPECT_TRUE(amb_flow_kernel_available(AMB_FLOW_KERNEL_NEON));
#elif defined(__arm__)
    if (!amb_flow_kernel_available(AMB_FLOW_KERNEL_NEON))
        std::printf("note: this CPU has no NEON; the NEON kernel is not compared here\n");
#endif
#if !defined(__x86_64__)
    EXPECT_FALSE(amb_flow_kernel_available(AMB_FLOW_KERNEL_SSE2));
    EXPECT_FALSE(amb_flow_kernel_available(AMB_FLOW_KERNEL_AVX2));
#endif
    EXPECT_TRUE(amb_flow_kernel_available(AMB_FLOW_KERNEL_SCALAR));
    EXPECT_FALSE(amb_flow_kernel_available(static_cast<amb_flow_kernel>(7)));
}

TEST(SadKernels, AutoPicksTheFastestAvailable) {
    const amb_flow_kernel fastest = amb_flow_kernel_available(AMB_FLOW_KERNEL_AVX2)   ? AMB_FLOW_KERNEL_AVX2
                                    : amb_flow_kernel_available(AMB_FLOW_KERNEL_SSE2) ? AMB_FLOW_KERNEL_SSE2
                                    : amb_flow_kernel_available(AMB_FLOW_KERNEL_NEON) ? AMB_FLOW_KERNEL_NEON
                                                                                      : AMB_FLOW_KERNEL_SCALAR;
    FlowInMemory flow(flow_config(64, 48, 8, AMB_FLOW_KERNEL_AUTO));
    ASSERT_EQ(flow.status, AMB_OK);
    EXPECT_EQ(amb_block_flow_kernel(flow.handle), fastest) << amb_flow_kernel_name(amb_block_flow_kernel(flow.handle));
}

TEST(SadKernels, MatchTheReferenceOnUnrelatedRandomImagesForEveryRadius) {
    for (int radius : {1, 2, 3, 4, 5, 7, 8, 9, 11, 12, 15, 16, 17, 20, 24, 31, 32}) {
        const GreyImage a = random_image(96, 72, 100 + radius), b = random_image(96, 72, 200 + radius);
        expect_all_kernels_agree(a, b, radius);
    }
}

TEST(SadKernels, MatchTheReferenceWhereManyCandidatesTie) {
    for (int radius : {1, 3, 8, 13}) {
        for (int levels : {2, 3}) {
            const GreyImage a = few_levels(64, 48, 7 * radius + levels, levels);
            const GreyImage b = few_levels(64, 48, 11 * radius + levels, levels);
            expect_all_kernels_agree(a, b, radius);
        }
    }
}

TEST(SadKernels, FlatBlocksTieEverywhereAndStayAtZero) {
    GreyImage flat(64, 40);
    for (auto &p : flat.pixels) p = 128;
    expect_all_kernels_agree(flat, flat, 8);
    std::vector<std::string> names;
    for (const auto &motions : motions_by_kernel(flat, flat, 8, AMB_FLOW_SUBPIXEL_PARABOLA, &names))
        for (const amb_block_motion &m : motions) {
            EXPECT_EQ(m.search_dx, 0);
            EXPECT_EQ(m.search_dy, 0);
            EXPECT_EQ(m.sad, 0);
            EXPECT_EQ(m.dx, 0.0f);  // equal costs on both sides: no sub-pixel offset
        }
}

TEST(SadKernels, BorderBlocksOnlyChooseDisplacementsInsideTheFrame) {
    // Frame sizes that are not multiples of 8 leave a margin the blocks do not cover but may search into.
    for (int width : {8, 16, 37, 100}) {
        for (int height : {8, 23, 64}) {
            const GreyImage a = random_image(width, height, width * 31 + height);
            const GreyImage b = amb::test::shifted(a, -5, 3, random_image(width, height, 9));
            for (int radius : {2, 8, 17}) {
                expect_all_kernels_agree(a, b, radius);
                std::vector<std::string> names;
                for (const auto &motions : motions_by_kernel(a, b, radius, AMB_FLOW_SUBPIXEL_NONE, &names))
                    for (std::size_t i = 0; i < motions.size(); ++i) {
                        const int x = static_cast<int>(i % (width / 8)) * 8, y = static_cast<int>(i / (width / 8)) * 8;
                        const amb_block_motion &m = motions[i];
                        EXPECT_GE(x + m.search_dx, 0);
                        EXPECT_LE(x + m.search_dx + 8, width);
                        EXPECT_GE(y + m.search_dy, 0);
                        EXPECT_LE(y + m.search_dy + 8, height);
                    }
            }
        }
    }
}

TEST(SadKernels, RecoverAKnownIntegerShiftExactlyWithZeroSad) {
    const GreyImage a = random_image(160, 120, 5);
    for (int dx : {-8, -3, 0, 2, 8}) {
        for (int dy : {-8, -1, 0, 5, 8}) {
            const GreyImage b = amb::test::shifted(a, dx, dy, random_image(160, 120, 6));
            std::vector<std::string> names;
            for (const auto &motions : motions_by_kernel(a, b, 8, AMB_FLOW_SUBPIXEL_NONE, &names)) {
                int exact = 0, interior = 0;
                for (int by = 1; by < 120 / 8 - 1; ++by)
                    for (int bx = 1; bx < 160 / 8 - 1; ++bx) {
                        const amb_block_motion &m = motions[by * 20 + bx];
                        ++interior;
                        exact += m.search_dx == dx && m.search_dy == dy && m.sad == 0;
                    }
                EXPECT_EQ(exact, interior) << "shift (" << dx << ", " << dy << ")";
            }
        }
    }
}

TEST(SadKernels, SubpixelRefinementIsIdenticalAcrossKernels) {
    const GreyImage a = random_image(128, 96, 42), b = random_image(128, 96, 43);
    expect_all_kernels_agree(a, b, 8, AMB_FLOW_SUBPIXEL_PARABOLA);
    expect_all_kernels_agree(a, b, 8, AMB_FLOW_SUBPIXEL_EQUIANGULAR);
}

}  // namespace
