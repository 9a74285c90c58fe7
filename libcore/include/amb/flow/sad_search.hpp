// sad_search.hpp: the full search of one 8x8 block by sum of absolute differences (Sec. 4.2.1).
//
// Every kernel fills the costs of the displacements it searches and returns the least one, with the same
// tie-break as the reference (least SAD, then least dx^2 + dy^2, then least dy, then least dx), so that
// all kernels give identical integer results. The frames are padded (see BlockFlow), so a kernel may read
// up to radius + 16 pixels beyond either side of a row; candidates outside [dx_min, dx_max] x
// [dy_min, dy_max] are computed or not, but never chosen.
#pragma once

#include <cstddef>
#include <cstdint>

#include "amb/flow.h"

namespace amb::flow {

// One block's search. costs has (2 radius + 1) rows of `lanes` entries, entry (dy + radius) * lanes +
// (dx + radius) the SAD of displacement (dx, dy); a SAD never exceeds 64 * 255 < 2^14.
struct SadSearch {
    const std::uint8_t *block;   // top-left pixel of the block in the previous frame
    const std::uint8_t *origin;  // the same pixel position in the new frame (displacement 0)
    std::ptrdiff_t stride;       // bytes between rows, the same for both frames
    int radius;
    int dx_min, dx_max, dy_min, dy_max;  // displacements whose window lies inside the new frame
    int lanes;                           // entries per row of costs: 2 radius + 1 rounded up to 8
    const std::uint32_t *rank_of_lane;   // (2 radius + 1) * lanes tie-break ranks (0: the best)
    const std::uint16_t *lane_of_rank;   // the inverse: rank -> row * lanes + lane
};

struct BlockMatch {
    std::int16_t dx, dy;
    std::uint16_t sad;
};

using SadKernel = BlockMatch (*)(const SadSearch &search, std::uint16_t *costs);

// The reference: plain loops over the valid displacements, explicit comparisons.
BlockMatch search_block_scalar(const SadSearch &search, std::uint16_t *costs);
// psadbw: one 16-byte load of a new-frame row gives the SADs of displacements dx and dx + 8.
BlockMatch search_block_sse2(const SadSearch &search, std::uint16_t *costs);
// mpsadbw: eight consecutive displacements per instruction and 128-bit lane.
BlockMatch search_block_avx2(const SadSearch &search, std::uint16_t *costs);
// vabd and vpadal: 16 consecutive displacements per eight loads of each row.
BlockMatch search_block_neon(const SadSearch &search, std::uint16_t *costs);

// The key by which SIMD kernels select: (sad << 16) | rank, unique per candidate, ordered as the
// tie-break; a candidate that may not be chosen gets the largest key.
constexpr std::int32_t kInvalidKey = 0x7FFFFFFF;
inline BlockMatch match_of_key(const SadSearch &search, std::int32_t key) {
    const int index = search.lane_of_rank[key & 0xFFFF];
    return {static_cast<std::int16_t>(index % search.lanes - search.radius),
            static_cast<std::int16_t>(index / search.lanes - search.radius),
            static_cast<std::uint16_t>(key >> 16)};
}

bool kernel_available(amb_flow_kernel kernel);
// The fastest available kernel for AUTO, the kernel itself otherwise.
amb_flow_kernel resolve_kernel(amb_flow_kernel kernel);
SadKernel kernel_function(amb_flow_kernel resolved);

}  // namespace amb::flow
