// block_flow.hpp: block-matching optical flow between consecutive frames (Sec. 4.2.1, Fig. 4.1).
//
// Each frame is copied into one of two padded buffers; the pad (radius + 16 pixels wide, zeros) lets the
// SIMD kernels load whole rows next to the image border. Blocks whose search window would leave the
// frame search only the displacements that stay inside it. Optionally every frame is scaled to the
// brightness of the first of the sequence on its way in, against flickering light.
#pragma once

#include <cstdint>

#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/flow.h"
#include "amb/flow/sad_search.hpp"

namespace amb {

class BlockFlow {
public:
    using Config = amb_block_flow_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, BlockFlow *self);
    explicit BlockFlow(const Config &config);

    int push(const amb_grey_image &frame);
    void restart() { frames_ = 0; }
    bool has_motion() const { return frames_ >= 2; }
    std::int32_t blocks_x() const { return blocks_x_; }
    std::int32_t blocks_y() const { return blocks_y_; }
    amb_flow_kernel kernel() const { return kernel_; }
    const amb_block_motion *motions() const { return motions_; }
    const char *last_error() const { return error_.c_str(); }

private:
    void fill_rank_tables();
    // The frame into the padded buffer latest_, as it is or scaled to the reference brightness.
    void copy(const amb_grey_image &frame);
    void copy_normalised(const amb_grey_image &frame);
    void compute_motions();

    Config config_;
    ErrorText error_;
    amb_flow_kernel kernel_;
    flow::SadKernel search_;
    std::int32_t blocks_x_, blocks_y_;
    int lanes_;              // costs per row of displacements
    int pad_;                // pixels of padding left and right of every row
    std::ptrdiff_t stride_;  // bytes per padded row
    std::uint8_t *previous_ = nullptr, *latest_ = nullptr;  // the padded frames, (height + 2 radius) rows
    std::uint16_t *costs_ = nullptr;                         // (2 radius + 1) * lanes_
    std::uint32_t *rank_of_lane_ = nullptr;
    std::uint16_t *lane_of_rank_ = nullptr;
    amb_block_motion *motions_ = nullptr;
    int frames_ = 0;  // frames pushed since the last restart (counts to 2)
    std::uint64_t reference_sum_ = 0;  // grey-level sum of the first frame since the restart (normalise_brightness)
};

}  // namespace amb

struct amb_block_flow : amb::BlockFlow {
    using BlockFlow::BlockFlow;
};
