// sad_search_sse2.cpp: the block search with psadbw (SSE2, every x86-64 CPU).
//
// psadbw sums |a - b| over each 8-byte half of two 16-byte registers. With the block row copied into
// both halves and 16 bytes of the new frame's row loaded from the pixel of displacement dx, the two sums
// are the row's SADs at dx and dx + 8; eight loads per row cover 16 displacements. The costs are then
// ranked four at a time by their keys, (sad << 16) | rank, which order candidates as the reference's
// tie-break.
#if defined(__x86_64__)
#include <emmintrin.h>

#include <cstring>

#include "amb/flow/sad_search.hpp"

namespace amb::flow {
namespace {

__m128i load_block_row_twice(const std::uint8_t *row) {
    std::int64_t bytes;
    std::memcpy(&bytes, row, sizeof bytes);
    return _mm_set1_epi64x(bytes);
}

// The SADs of displacements at lanes `at` (low half) and `at` + 8 (high half) of one row of candidates.
__m128i sad_pair(const __m128i *block_rows, const std::uint8_t *at, std::ptrdiff_t stride) {
    __m128i sums = _mm_setzero_si128();
    for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r)
        sums = _mm_add_epi64(sums, _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i *>(at + r * stride)),
                                                block_rows[r]));
    return sums;
}

// Signed 32-bit min and max (SSE2 has them for 16 bits only).
__m128i select(__m128i condition, __m128i if_true, __m128i if_false) {
    return _mm_or_si128(_mm_and_si128(condition, if_true), _mm_andnot_si128(condition, if_false));
}
__m128i min_epi32(__m128i a, __m128i b) { return select(_mm_cmpgt_epi32(a, b), b, a); }
__m128i max_epi32(__m128i a, __m128i b) { return select(_mm_cmpgt_epi32(a, b), a, b); }

}  // namespace

BlockMatch search_block_sse2(const SadSearch &s, std::uint16_t *costs) {
    __m128i block_rows[AMB_FLOW_BLOCK_SIZE];
    for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r) block_rows[r] = load_block_row_twice(s.block + r * s.stride);
    const std::ptrdiff_t stride = s.stride;
    const int candidates = 2 * s.radius + 1;

    for (int dy = s.dy_min; dy <= s.dy_max; ++dy) {
        const std::uint8_t *window = s.origin + dy * stride - s.radius;  // lane 0: dx = -radius
        std::uint16_t *row_costs = costs + (dy + s.radius) * s.lanes;
        int base = 0;
        for (; base + 16 <= candidates; base += 16) {
            for (int k = 0; k < 8; ++k) {
                const __m128i sums = sad_pair(block_rows, window + base + k, stride);
                row_costs[base + k] = static_cast<std::uint16_t>(_mm_cvtsi128_si32(sums));
                row_costs[base + k + 8] = static_cast<std::uint16_t>(_mm_extract_epi16(sums, 4));
            }
        }
        for (int k = 0; base + k < candidates; ++k) {
            const __m128i sums = sad_pair(block_rows, window + base + k, stride);
            row_costs[base + k] = static_cast<std::uint16_t>(_mm_cvtsi128_si32(sums));
            if (base + k + 8 < candidates) row_costs[base + k + 8] = static_cast<std::uint16_t>(_mm_extract_epi16(sums, 4));
        }
    }

    // Select by key: (sad << 16) | rank, with every candidate outside the valid window forced to kInvalidKey.
    const __m128i invalid = _mm_set1_epi32(kInvalidKey);
    const __m128i lowest = _mm_set1_epi32(s.dx_min - 1), highest = _mm_set1_epi32(s.dx_max + 1);
    __m128i best = invalid;
    for (int lane = 0; lane < candidates; lane += 4) {
        const __m128i dx = _mm_add_epi32(_mm_set1_epi32(lane - s.radius), _mm_set_epi32(3, 2, 1, 0));
        const __m128i inside = _mm_and_si128(_mm_cmpgt_epi32(dx, lowest), _mm_cmpgt_epi32(highest, dx));
        const __m128i lane_mask = _mm_andnot_si128(inside, invalid);
        for (int dy = s.dy_min; dy <= s.dy_max; ++dy) {
            const int at = (dy + s.radius) * s.lanes + lane;
            const __m128i sad = _mm_unpacklo_epi16(
                _mm_loadl_epi64(reinterpret_cast<const __m128i *>(costs + at)), _mm_setzero_si128());
            const __m128i rank = _mm_loadu_si128(reinterpret_cast<const __m128i *>(s.rank_of_lane + at));
            const __m128i key = _mm_or_si128(_mm_slli_epi32(sad, 16), rank);
            best = min_epi32(best, max_epi32(key, lane_mask));
        }
    }
    best = min_epi32(best, _mm_shuffle_epi32(best, _MM_SHUFFLE(1, 0, 3, 2)));
    best = min_epi32(best, _mm_shuffle_epi32(best, _MM_SHUFFLE(2, 3, 0, 1)));
    return match_of_key(s, _mm_cvtsi128_si32(best));
}

}  // namespace amb::flow
#endif  // __x86_64__
