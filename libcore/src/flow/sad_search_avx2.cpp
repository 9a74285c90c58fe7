// sad_search_avx2.cpp: the block search with mpsadbw (AVX2), compiled for AVX2 function by function so
// that the library still runs on CPUs without it (the dispatcher only calls it where AVX2 exists).
//
// mpsadbw compares one 4-byte group of the block row with the eight 4-byte groups starting at
// consecutive bytes of the new frame's row: two of them (block bytes 0-3 against row bytes k..k+3, block
// bytes 4-7 against row bytes k+4..k+7) add up to the row's SADs at eight consecutive displacements. The
// 256-bit form does two groups of eight at once, one per 128-bit lane. When the displacements leave one
// over (radius 8, 16, 24, 32: dx = +radius), its row is already in the upper half of the last pair's
// load, and psadbw of that load gives it. Any other odd group of eight uses the 128-bit mpsadbw.
//
// Each group's SADs are ranked at once by their keys, (sad << 16) | rank, with candidates outside the
// frame forced to kInvalidKey.
#if defined(__x86_64__)
#include <immintrin.h>

#include <cstring>

#include "amb/flow/sad_search.hpp"

#define AMB_TARGET_AVX2 __attribute__((target("avx2")))

namespace amb::flow {
namespace {

constexpr int kLowGroup = 0x00;   // block bytes 0-3 against row bytes k..k+3, both 128-bit lanes
constexpr int kHighGroup = 0x2D;  // block bytes 4-7 against row bytes k+4..k+7, both 128-bit lanes
constexpr int kMaxGroups = (2 * AMB_FLOW_MAX_RADIUS + 1 + 7) / 8;

std::int64_t load_row(const std::uint8_t *row) {
    std::int64_t bytes;
    std::memcpy(&bytes, row, sizeof bytes);
    return bytes;
}

// Lane 0: bytes p[0..15], lane 1: bytes p[8..23], the rows for displacement groups g and g + 1.
AMB_TARGET_AVX2 __m256i load_two_groups(const std::uint8_t *p) {
    const __m128i low = _mm_loadu_si128(reinterpret_cast<const __m128i *>(p));
    const __m128i high = _mm_loadu_si128(reinterpret_cast<const __m128i *>(p + 8));
    return _mm256_inserti128_si256(_mm256_castsi128_si256(low), high, 1);
}

// The keys of eight SADs, widened to 32 bits, against the lanes' ranks and validity mask.
AMB_TARGET_AVX2 __m256i keys_of(__m128i sads, const std::uint32_t *ranks, __m256i invalid_mask) {
    const __m256i rank = _mm256_loadu_si256(reinterpret_cast<const __m256i *>(ranks));
    const __m256i key = _mm256_or_si256(_mm256_slli_epi32(_mm256_cvtepu16_epi32(sads), 16), rank);
    return _mm256_max_epi32(key, invalid_mask);
}

}  // namespace

AMB_TARGET_AVX2 BlockMatch search_block_avx2(const SadSearch &s, std::uint16_t *costs) {
    __m256i block_rows[AMB_FLOW_BLOCK_SIZE];
    for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r) block_rows[r] = _mm256_set1_epi64x(load_row(s.block + r * s.stride));
    const std::ptrdiff_t stride = s.stride;
    const int candidates = 2 * s.radius + 1;
    const int groups = (candidates + 7) / 8;
    const int paired_groups = groups & ~1;
    const bool odd_single = (groups & 1) && candidates - 8 * paired_groups == 1 && paired_groups > 0;
    const bool odd_group = (groups & 1) && !odd_single;

    // Per group of eight lanes: kInvalidKey where dx is outside [dx_min, dx_max], else 0.
    __m256i invalid_masks[kMaxGroups];
    const __m256i invalid = _mm256_set1_epi32(kInvalidKey);
    const __m256i lowest = _mm256_set1_epi32(s.dx_min - 1), highest = _mm256_set1_epi32(s.dx_max + 1);
    for (int g = 0; g < groups; ++g) {
        const __m256i dx = _mm256_add_epi32(_mm256_set1_epi32(8 * g - s.radius), _mm256_set_epi32(7, 6, 5, 4, 3, 2, 1, 0));
        const __m256i inside = _mm256_and_si256(_mm256_cmpgt_epi32(dx, lowest), _mm256_cmpgt_epi32(highest, dx));
        invalid_masks[g] = _mm256_andnot_si256(inside, invalid);
    }
    const bool single_inside = odd_single && s.dx_max == s.radius;

    __m256i best = invalid;
    std::uint32_t best_single = static_cast<std::uint32_t>(kInvalidKey);
    for (int dy = s.dy_min; dy <= s.dy_max; ++dy) {
        const std::uint8_t *window = s.origin + dy * stride - s.radius;  // lane 0: dx = -radius
        const int row_start = (dy + s.radius) * s.lanes;
        std::uint16_t *row_costs = costs + row_start;
        const std::uint32_t *row_ranks = s.rank_of_lane + row_start;
        for (int g = 0; g < paired_groups; g += 2) {
            const bool with_single = odd_single && g + 2 == paired_groups;
            __m256i sums = _mm256_setzero_si256(), single = _mm256_setzero_si256();
            for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r) {
                const __m256i row = load_two_groups(window + r * stride + 8 * g);
                sums = _mm256_add_epi16(sums, _mm256_mpsadbw_epu8(row, block_rows[r], kLowGroup));
                sums = _mm256_add_epi16(sums, _mm256_mpsadbw_epu8(row, block_rows[r], kHighGroup));
                // Bytes 24-31 of the load are the row at dx = 8 (g + 2) - radius.
                if (with_single) single = _mm256_add_epi64(single, _mm256_sad_epu8(row, block_rows[r]));
            }
            _mm256_storeu_si256(reinterpret_cast<__m256i *>(row_costs + 8 * g), sums);
            best = _mm256_min_epi32(best, keys_of(_mm256_castsi256_si128(sums), row_ranks + 8 * g, invalid_masks[g]));
            best = _mm256_min_epi32(best, keys_of(_mm256_extracti128_si256(sums, 1), row_ranks + 8 * g + 8,
                                                  invalid_masks[g + 1]));
            if (with_single) {
                const int lane = 8 * paired_groups;
                const std::uint32_t sad = static_cast<std::uint32_t>(_mm256_extract_epi64(single, 3));
                row_costs[lane] = static_cast<std::uint16_t>(sad);
                const std::uint32_t key = sad << 16 | row_ranks[lane];
                if (single_inside && key < best_single) best_single = key;
            }
        }
        if (odd_group) {
            const int g = groups - 1;
            __m128i sums = _mm_setzero_si128();
            for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r) {
                const __m128i row = _mm_loadu_si128(reinterpret_cast<const __m128i *>(window + r * stride + 8 * g));
                const __m128i block_row = _mm256_castsi256_si128(block_rows[r]);
                sums = _mm_add_epi16(sums, _mm_mpsadbw_epu8(row, block_row, kLowGroup & 7));
                sums = _mm_add_epi16(sums, _mm_mpsadbw_epu8(row, block_row, kHighGroup & 7));
            }
            _mm_storeu_si128(reinterpret_cast<__m128i *>(row_costs + 8 * g), sums);
            best = _mm256_min_epi32(best, keys_of(sums, row_ranks + 8 * g, invalid_masks[g]));
        }
    }
    __m128i least = _mm_min_epi32(_mm256_castsi256_si128(best), _mm256_extracti128_si256(best, 1));
    least = _mm_min_epi32(least, _mm_shuffle_epi32(least, _MM_SHUFFLE(1, 0, 3, 2)));
    least = _mm_min_epi32(least, _mm_shuffle_epi32(least, _MM_SHUFFLE(2, 3, 0, 1)));
    const std::uint32_t vector_best = static_cast<std::uint32_t>(_mm_cvtsi128_si32(least));
    return match_of_key(s, static_cast<std::int32_t>(vector_best < best_single ? vector_best : best_single));
}

}  // namespace amb::flow
#endif  // __x86_64__
