// sad_search_scalar.cpp: the reference block search, written for clarity (Sec. 4.2.1).
#include <cstdlib>

#include "amb/flow/sad_search.hpp"

namespace amb::flow {
namespace {

// Whether candidate a beats candidate b: less SAD, then less dx^2 + dy^2, then less dy, then less dx.
bool better(const BlockMatch &a, const BlockMatch &b) {
    if (a.sad != b.sad) return a.sad < b.sad;
    const int norm_a = a.dx * a.dx + a.dy * a.dy, norm_b = b.dx * b.dx + b.dy * b.dy;
    if (norm_a != norm_b) return norm_a < norm_b;
    if (a.dy != b.dy) return a.dy < b.dy;
    return a.dx < b.dx;
}

}  // namespace

BlockMatch search_block_scalar(const SadSearch &s, std::uint16_t *costs) {
    BlockMatch best{0, 0, 0xFFFF};
    bool found = false;
    for (int dy = s.dy_min; dy <= s.dy_max; ++dy) {
        for (int dx = s.dx_min; dx <= s.dx_max; ++dx) {
            // SAD(dx, dy) = sum over the block of |previous(x, y) - new(x + dx, y + dy)|.
            int sad = 0;
            for (int r = 0; r < AMB_FLOW_BLOCK_SIZE; ++r) {
                const std::uint8_t *a = s.block + r * s.stride;
                const std::uint8_t *b = s.origin + (r + dy) * s.stride + dx;
                for (int c = 0; c < AMB_FLOW_BLOCK_SIZE; ++c) sad += std::abs(int(a[c]) - int(b[c]));
            }
            costs[(dy + s.radius) * s.lanes + dx + s.radius] = static_cast<std::uint16_t>(sad);
            const BlockMatch candidate{static_cast<std::int16_t>(dx), static_cast<std::int16_t>(dy),
                                       static_cast<std::uint16_t>(sad)};
            if (!found || better(candidate, best)) best = candidate;
            found = true;
        }
    }
    return best;
}

}  // namespace amb::flow
