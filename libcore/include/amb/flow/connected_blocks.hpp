// connected_blocks.hpp: the 8-connected sets of marked blocks of a grid, largest first (Sec. 4.2.1).
#pragma once

#include <cstdint>

namespace amb::flow {

struct BlockSet {
    std::int32_t blocks;
    std::int32_t first_block;  // row-major index of its first block, which orders sets of equal size
    std::int32_t min_x, min_y, max_x, max_y;  // block coordinates, inclusive
    double score_sum;          // sum of the blocks' scores
};

// Labels the marked blocks (marked[i] != 0) of a width x height grid: labels[i] = 0 for unmarked blocks,
// k for the set of rank k - 1 (sets[0] the largest; equal sizes keep the order of their first block).
// Returns the number of sets. scratch holds width * height entries; sets has room for width * height.
std::int32_t label_connected_blocks(const std::uint8_t *marked, const float *scores, std::int32_t width,
                                    std::int32_t height, std::int32_t *labels, std::int32_t *scratch, BlockSet *sets);

}  // namespace amb::flow
