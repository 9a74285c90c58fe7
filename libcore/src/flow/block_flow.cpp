// block_flow.cpp: the block grid, the padded frames and the per-block search (Sec. 4.2.1).
#include "amb/flow/block_flow.hpp"

#include <algorithm>
#include <cstring>

#include "amb/flow/subpixel.hpp"
#include "amb/core/image_checks.hpp"

namespace amb {
namespace {

constexpr std::int32_t kMaxSide = 16384;  // frames larger than this are refused (sizes stay in int range)

int lanes_for(int radius) { return (2 * radius + 1 + 7) / 8 * 8; }
int pad_for(int radius) { return (radius + 16 + 31) / 32 * 32; }
std::ptrdiff_t stride_for(int width, int radius) { return (width + 2 * pad_for(radius) + 63) / 64 * 64; }
std::size_t frame_bytes(const amb_block_flow_config &c) {
    return static_cast<std::size_t>(stride_for(c.width, c.radius)) * static_cast<std::size_t>(c.height + 2 * c.radius);
}

// The int a C caller stored in an enum field: C lets the field hold any int, and loading one outside the
// enum's values as the enum is undefined in C++, so a bad value is read as the int it is.
template <class Enum>
int stored_int(const Enum &field) {
    static_assert(sizeof(Enum) == sizeof(int), "an enum field of the C API is an int");
    int value;
    std::memcpy(&value, &field, sizeof value);
    return value;
}

}  // namespace

int BlockFlow::check_config(const Config &c, ErrorText &why) {
    if (c.width < AMB_FLOW_BLOCK_SIZE || c.height < AMB_FLOW_BLOCK_SIZE || c.width > kMaxSide || c.height > kMaxSide)
        return why.fail(AMB_E_INVALID_ARGUMENT, "frame size %dx%d must be within %dx%d..%dx%d", c.width, c.height,
                        AMB_FLOW_BLOCK_SIZE, AMB_FLOW_BLOCK_SIZE, kMaxSide, kMaxSide);
    if (c.radius < 1 || c.radius > AMB_FLOW_MAX_RADIUS)
        return why.fail(AMB_E_INVALID_ARGUMENT, "radius %d must be within 1..%d", c.radius, AMB_FLOW_MAX_RADIUS);
    if (stored_int(c.kernel) < AMB_FLOW_KERNEL_AUTO || stored_int(c.kernel) > AMB_FLOW_KERNEL_NEON)
        return why.fail(AMB_E_INVALID_ARGUMENT, "kernel %d is not an amb_flow_kernel", stored_int(c.kernel));
    if (!flow::kernel_available(c.kernel))
        return why.fail(AMB_E_INVALID_ARGUMENT, "kernel %s cannot run on this CPU", amb_flow_kernel_name(c.kernel));
    if (stored_int(c.subpixel) < AMB_FLOW_SUBPIXEL_NONE || stored_int(c.subpixel) > AMB_FLOW_SUBPIXEL_EQUIANGULAR)
        return why.fail(AMB_E_INVALID_ARGUMENT, "subpixel %d is not an amb_flow_subpixel", stored_int(c.subpixel));
    if (c.still_margin < 0 || c.still_margin > 64 * 255)
        return why.fail(AMB_E_INVALID_ARGUMENT, "still_margin %d must be within 0..%d", c.still_margin, 64 * 255);
    if (c.normalise_brightness != 0 && c.normalise_brightness != 1)
        return why.fail(AMB_E_INVALID_ARGUMENT, "normalise_brightness %d must be 0 or 1", c.normalise_brightness);
    return AMB_OK;
}

BlockFlow::BlockFlow(const Config &c)
    : config_(c),
      kernel_(flow::resolve_kernel(c.kernel)),
      search_(flow::kernel_function(kernel_)),
      blocks_x_(c.width / AMB_FLOW_BLOCK_SIZE),
      blocks_y_(c.height / AMB_FLOW_BLOCK_SIZE),
      lanes_(lanes_for(c.radius)),
      pad_(pad_for(c.radius)),
      stride_(stride_for(c.width, c.radius)) {}

void BlockFlow::lay_out(MemoryLayout &layout, const Config &c, BlockFlow *self) {
    const std::size_t rows = 2 * static_cast<std::size_t>(c.radius) + 1;
    const std::size_t lanes = static_cast<std::size_t>(lanes_for(c.radius));
    std::uint8_t *frame_a = layout.take<std::uint8_t>(frame_bytes(c));
    std::uint8_t *frame_b = layout.take<std::uint8_t>(frame_bytes(c));
    std::uint16_t *costs = layout.take<std::uint16_t>(rows * lanes);
    std::uint32_t *rank_of_lane = layout.take<std::uint32_t>(rows * lanes);
    std::uint16_t *lane_of_rank = layout.take<std::uint16_t>(rows * rows);
    amb_block_motion *motions = layout.take<amb_block_motion>(
        static_cast<std::size_t>(c.width / AMB_FLOW_BLOCK_SIZE) * static_cast<std::size_t>(c.height / AMB_FLOW_BLOCK_SIZE));
    if (!self) return;
    // The pads (and any cost a kernel does not write) are read but never chosen; zero them once so that
    // every byte a kernel reads is defined.
    std::memset(frame_a, 0, frame_bytes(c));
    std::memset(frame_b, 0, frame_bytes(c));
    std::memset(costs, 0, rows * lanes * sizeof *costs);
    self->previous_ = frame_a;
    self->latest_ = frame_b;
    self->costs_ = costs;
    self->rank_of_lane_ = rank_of_lane;
    self->lane_of_rank_ = lane_of_rank;
    self->motions_ = motions;
    self->fill_rank_tables();
}

// Ranks every displacement by the tie-break order of the reference: least dx^2 + dy^2, then least dy,
// then least dx. Counting the displacements that come before each one needs no sort (and no memory).
void BlockFlow::fill_rank_tables() {
    const int r = config_.radius;
    std::fill(rank_of_lane_, rank_of_lane_ + (2 * r + 1) * lanes_, 0u);
    for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
            std::uint32_t before = 0;
            for (int ey = -r; ey <= r; ++ey)
                for (int ex = -r; ex <= r; ++ex) {
                    const int n = dx * dx + dy * dy, m = ex * ex + ey * ey;
                    before += m < n || (m == n && (ey < dy || (ey == dy && ex < dx)));
                }
            const int lane = (dy + r) * lanes_ + dx + r;
            rank_of_lane_[lane] = before;
            lane_of_rank_[before] = static_cast<std::uint16_t>(lane);
        }
    }
}

int BlockFlow::push(const amb_grey_image &frame) {
    if (const int status = check_image(frame.pixels, frame.width, frame.height, frame.stride, frame.width,
                                       config_.width, config_.height, "frame", error_);
        status != AMB_OK)
        return status;

    std::swap(previous_, latest_);
    if (config_.normalise_brightness)
        copy_normalised(frame);
    else
        copy(frame);
    frames_ = std::min(frames_ + 1, 2);
    if (has_motion()) compute_motions();
    error_.clear();
    return AMB_OK;
}

void BlockFlow::copy(const amb_grey_image &frame) {
    std::uint8_t *interior = latest_ + config_.radius * stride_ + pad_;
    for (std::int32_t v = 0; v < config_.height; ++v)
        std::memcpy(interior + v * stride_, frame.pixels + static_cast<std::ptrdiff_t>(v) * frame.stride,
                    static_cast<std::size_t>(config_.width));
}

// A global change of the light scales every grey level by one gain; the frame is scaled back by the ratio
// of the reference frame's grey-level sum to its own, through a table of the 256 levels.
void BlockFlow::copy_normalised(const amb_grey_image &frame) {
    std::uint64_t sum = 0;
    for (std::int32_t v = 0; v < config_.height; ++v) {
        const std::uint8_t *row = frame.pixels + static_cast<std::ptrdiff_t>(v) * frame.stride;
        std::uint32_t row_sum = 0;  // < 2^32: a row is at most kMaxSide pixels
        for (std::int32_t u = 0; u < config_.width; ++u) row_sum += row[u];
        sum += row_sum;
    }
    if (frames_ == 0) reference_sum_ = sum;
    // The gain in 16.16 fixed point; a black frame (or reference) is left as it is.
    const std::uint64_t gain = sum > 0 && reference_sum_ > 0 ? (reference_sum_ << 16) / sum : std::uint64_t{1} << 16;
    std::uint8_t level[256];
    for (std::uint32_t g = 0; g < 256; ++g)
        level[g] = static_cast<std::uint8_t>(std::min<std::uint64_t>(255, (g * gain + 0x8000) >> 16));
    std::uint8_t *interior = latest_ + config_.radius * stride_ + pad_;
    for (std::int32_t v = 0; v < config_.height; ++v) {
        const std::uint8_t *in = frame.pixels + static_cast<std::ptrdiff_t>(v) * frame.stride;
        std::uint8_t *out = interior + v * stride_;
        for (std::int32_t u = 0; u < config_.width; ++u) out[u] = level[in[u]];
    }
}

void BlockFlow::compute_motions() {
    const int r = config_.radius, size = AMB_FLOW_BLOCK_SIZE;
    const std::ptrdiff_t interior = config_.radius * stride_ + pad_;
    flow::SadSearch search{};
    search.stride = stride_;
    search.radius = r;
    search.lanes = lanes_;
    search.rank_of_lane = rank_of_lane_;
    search.lane_of_rank = lane_of_rank_;
    for (std::int32_t by = 0; by < blocks_y_; ++by) {
        const int y = by * size;
        search.dy_min = std::max(-r, -y);
        search.dy_max = std::min(r, config_.height - size - y);
        for (std::int32_t bx = 0; bx < blocks_x_; ++bx) {
            const int x = bx * size;
            search.dx_min = std::max(-r, -x);
            search.dx_max = std::min(r, config_.width - size - x);
            search.block = previous_ + interior + y * stride_ + x;
            search.origin = latest_ + interior + y * stride_ + x;
            flow::BlockMatch match = search_(search, costs_);
            // Stay still unless moving is clearly better: noise on a flat block makes any displacement
            // about as good as any other.
            const std::uint16_t still_sad = costs_[r * lanes_ + r];
            if (still_sad < match.sad + config_.still_margin) match = {0, 0, still_sad};

            amb_block_motion &motion = motions_[by * blocks_x_ + bx];
            motion.search_dx = match.dx;
            motion.search_dy = match.dy;
            motion.sad = match.sad;
            motion.dx = match.dx;
            motion.dy = match.dy;
            if (config_.subpixel == AMB_FLOW_SUBPIXEL_NONE) continue;
            // Refine x and y separately where both neighbours were searched and the cost rises by the
            // still margin at least on one side: on a flat block the neighbours differ by noise only.
            const std::uint16_t *at = costs_ + (match.dy + r) * lanes_ + match.dx + r;
            const auto rises = [&](std::uint16_t minus, std::uint16_t plus) {
                return std::max(minus, plus) >= match.sad + config_.still_margin;
            };
            if (match.dx > search.dx_min && match.dx < search.dx_max && rises(at[-1], at[1]))
                motion.dx += flow::subpixel_offset(config_.subpixel, at[-1], match.sad, at[1]);
            if (match.dy > search.dy_min && match.dy < search.dy_max && rises(at[-lanes_], at[lanes_]))
                motion.dy += flow::subpixel_offset(config_.subpixel, at[-lanes_], match.sad, at[lanes_]);
        }
    }
}

}  // namespace amb
