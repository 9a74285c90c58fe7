// sad_search_neon.cpp: the block search with NEON (every aarch64 CPU; ARMv7 CPUs that have it).
//
// As with psadbw: the block row is copied into both halves of a 16-byte register, and 16 bytes of the new
// frame's row loaded from the pixel of displacement dx; vabd gives their absolute differences and vpadal
// adds them in pairs into eight 16-bit sums, four for dx and four for dx + 8. Eight loads per row (dx to
// dx + 7) cover 16 displacements, whose eight sums are reduced by three rounds of pairwise adds into the
// SADs of all 16 at once. Each group's SADs are ranked at once by their keys, (sad << 16) | rank, with
// candidates outside the frame forced to kInvalidKey.
//
// On ARMv7 NEON is optional (Debian's armhf baseline is VFPv3-D16), so there the kernel is compiled for
// NEON function by function, not by a flag on this file: the inline functions of shared headers are then
// compiled without it, and no copy the linker keeps can hold NEON instructions. The dispatcher only calls
// it where the CPU has NEON.
#if defined(__aarch64__) || defined(__arm__)
#include <arm_neon.h>

#include "amb/flow/sad_search.hpp"

#if defined(__aarch64__)
#define AMB_TARGET_NEON
#else
#define AMB_TARGET_NEON __attribute__((target("fpu=neon")))
#endif

namespace amb::flow {
namespace {

constexpr int kMaxGroups = (2 * AMB_FLOW_MAX_RADIUS + 1 + 15) / 16;

// Lanes 0-3: a's lanes added in pairs, lanes 4-7: b's (aarch64's vpaddq_u16, made of the 64-bit pairwise
// add that ARMv7 has too).
AMB_TARGET_NEON uint16x8_t pairwise_add(uint16x8_t a, uint16x8_t b) {
    return vcombine_u16(vpadd_u16(vget_low_u16(a), vget_high_u16(a)), vpadd_u16(vget_low_u16(b), vget_high_u16(b)));
}

// The SADs of the 16 displacements whose windows start at `at` .. `at` + 15: lanes 0-7 of val[0] and
// val[1] are displacements 0-7 and 8-15.
AMB_TARGET_NEON uint16x8x2_t sads_of_sixteen(const uint8x16_t *block_rows, const std::uint8_t *at,
                                             std::ptrdiff_t stride) {
    // sums[k]: lanes 0-3 the pair sums of displacement k, lanes 4-7 those of k + 8.
    uint16x8_t sums[8];
    for (int k = 0; k < 8; ++k) {
        sums[k] = vdupq_n_u16(0);
        for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r)
            sums[k] = vpadalq_u8(sums[k], vabdq_u8(vld1q_u8(at + r * stride + k), block_rows[r]));
    }
    // Lanes of the first: 0, 8, 1, 9, 2, 10, 3, 11; of the second: 4, 12, ..., 7, 15.
    const uint16x8_t first = pairwise_add(pairwise_add(sums[0], sums[1]), pairwise_add(sums[2], sums[3]));
    const uint16x8_t second = pairwise_add(pairwise_add(sums[4], sums[5]), pairwise_add(sums[6], sums[7]));
    return vuzpq_u16(first, second);
}

// The least key of eight SADs against their lanes' ranks and validity masks.
AMB_TARGET_NEON int32x4_t least_key(uint16x8_t sads, const std::uint32_t *ranks, const int32x4_t *invalid_masks) {
    const uint32x4_t low = vorrq_u32(vshlq_n_u32(vmovl_u16(vget_low_u16(sads)), 16), vld1q_u32(ranks));
    const uint32x4_t high = vorrq_u32(vshlq_n_u32(vmovl_u16(vget_high_u16(sads)), 16), vld1q_u32(ranks + 4));
    return vminq_s32(vmaxq_s32(vreinterpretq_s32_u32(low), invalid_masks[0]),
                     vmaxq_s32(vreinterpretq_s32_u32(high), invalid_masks[1]));
}

}  // namespace

AMB_TARGET_NEON BlockMatch search_block_neon(const SadSearch &s, std::uint16_t *costs) {
    uint8x16_t block_rows[AMB_FLOW_BLOCK_SIZE];
    for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r) {
        const uint8x8_t row = vld1_u8(s.block + r * s.stride);
        block_rows[r] = vcombine_u8(row, row);
    }
    const std::ptrdiff_t stride = s.stride;
    const int candidates = 2 * s.radius + 1;
    const int groups = (candidates + 15) / 16;

    // Per four lanes: kInvalidKey where dx is outside [dx_min, dx_max], else 0.
    int32x4_t invalid_masks[4 * kMaxGroups];
    const int32x4_t invalid = vdupq_n_s32(kInvalidKey);
    const int32x4_t lowest = vdupq_n_s32(s.dx_min - 1), highest = vdupq_n_s32(s.dx_max + 1);
    const std::int32_t steps[4] = {0, 1, 2, 3};
    for (int q = 0; q < 4 * groups; ++q) {
        const int32x4_t dx = vaddq_s32(vdupq_n_s32(4 * q - s.radius), vld1q_s32(steps));
        const uint32x4_t inside = vandq_u32(vcgtq_s32(dx, lowest), vcgtq_s32(highest, dx));
        invalid_masks[q] = vbicq_s32(invalid, vreinterpretq_s32_u32(inside));
    }

    int32x4_t best = invalid;
    for (int dy = s.dy_min; dy <= s.dy_max; ++dy) {
        const std::uint8_t *window = s.origin + dy * stride - s.radius;  // lane 0: dx = -radius
        const int row_start = (dy + s.radius) * s.lanes;
        std::uint16_t *row_costs = costs + row_start;
        const std::uint32_t *row_ranks = s.rank_of_lane + row_start;
        for (int g = 0; g < groups; ++g) {
            const int lane = 16 * g;
            const uint16x8x2_t sads = sads_of_sixteen(block_rows, window + lane, stride);
            vst1q_u16(row_costs + lane, sads.val[0]);
            best = vminq_s32(best, least_key(sads.val[0], row_ranks + lane, invalid_masks + 4 * g));
            // A last group of eight or fewer candidates has no second half in the row.
            if (lane + 8 < candidates) {
                vst1q_u16(row_costs + lane + 8, sads.val[1]);
                best = vminq_s32(best, least_key(sads.val[1], row_ranks + lane + 8, invalid_masks + 4 * g + 2));
            }
        }
    }
    int32x2_t least = vpmin_s32(vget_low_s32(best), vget_high_s32(best));
    least = vpmin_s32(least, least);
    return match_of_key(s, vget_lane_s32(least, 0));
}

}  // namespace amb::flow
#endif  // __aarch64__ || __arm__
