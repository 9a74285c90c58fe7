// connected_blocks.cpp: breadth-first labelling of the matching blocks, then ranking the sets by size.
#include "amb/flow/connected_blocks.hpp"

#include <algorithm>

namespace amb::flow {

std::int32_t label_connected_blocks(const std::uint8_t *marked, const float *scores, std::int32_t width,
                                    std::int32_t height, std::int32_t *labels, std::int32_t *scratch, BlockSet *sets) {
    const std::int32_t count = width * height;
    std::fill(labels, labels + count, 0);
    std::int32_t found = 0;
    std::int32_t *queue = scratch;
    for (std::int32_t start = 0; start < count; ++start) {
        if (!marked[start] || labels[start]) continue;
        BlockSet &set = sets[found];
        set = {0, start, width, height, -1, -1, 0.0};
        ++found;
        std::int32_t head = 0, tail = 0;
        queue[tail++] = start;
        labels[start] = found;
        while (head < tail) {
            const std::int32_t at = queue[head++];
            const std::int32_t x = at % width, y = at / width;
            ++set.blocks;
            set.score_sum += scores[at];
            set.min_x = std::min(set.min_x, x);
            set.max_x = std::max(set.max_x, x);
            set.min_y = std::min(set.min_y, y);
            set.max_y = std::max(set.max_y, y);
            for (std::int32_t ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny)
                for (std::int32_t nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
                    const std::int32_t next = ny * width + nx;
                    if (marked[next] && !labels[next]) {
                        labels[next] = found;
                        queue[tail++] = next;
                    }
                }
        }
    }
    // Rank the sets: more blocks first, then the earlier first block (the keys are unique, so the order is
    // fully determined), and relabel the blocks by rank.
    std::sort(sets, sets + found, [](const BlockSet &a, const BlockSet &b) {
        return a.blocks != b.blocks ? a.blocks > b.blocks : a.first_block < b.first_block;
    });
    std::int32_t *rank_of_label = scratch;  // the queue is done with
    for (std::int32_t rank = 0; rank < found; ++rank) rank_of_label[labels[sets[rank].first_block] - 1] = rank + 1;
    for (std::int32_t i = 0; i < count; ++i)
        if (labels[i]) labels[i] = rank_of_label[labels[i] - 1];
    return found;
}

}  // namespace amb::flow
