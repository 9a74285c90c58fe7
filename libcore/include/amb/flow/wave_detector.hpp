// wave_detector.hpp: the detection episode of Sec. 4.2.1 (Eq. 4.1-4.5, Fig. 4.2, Fig. 4.3).
//
// An episode stores each block's x and y motion, frame by frame, block-major so that a block's series is
// contiguous, in 1/256 pixel as int16: half the memory of floats (an episode of 12 s at 30 Hz and 640x480
// holds 3.5 M of them), exact for the integer flow and finer than any sub-pixel refinement of it. Detection builds the delayed input signals once (zero-mean, unit-norm), correlates every
// block's two series (optionally smoothed by a running mean) with each of them, and labels the connected
// sets of blocks that match.
#pragma once

#include <cstdint>

#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/flow.h"
#include "amb/flow/connected_blocks.hpp"

namespace amb {

class WaveDetector {
public:
    using Config = amb_wave_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, WaveDetector *self);
    explicit WaveDetector(const Config &config) : config_(config), blocks_(config.blocks_x * config.blocks_y) {}

    void begin() { frames_ = 0; components_ = 0; }
    int add_motion(const amb_block_motion *motions, std::int32_t count, double time_s);
    std::int32_t frames() const { return frames_; }
    int detect(const amb_wave_signal &signal, amb_wave_detection &detection);
    int component_at(std::int32_t index, amb_wave_component &component) const;
    int ncc_curve(const amb_wave_signal &signal, std::int32_t block, float *ncc_x, float *ncc_y);

    const float *ncc_x() const { return ncc_x_; }
    const float *ncc_y() const { return ncc_y_; }
    const std::int32_t *best_delay_x() const { return delay_x_; }
    const std::int32_t *best_delay_y() const { return delay_y_; }
    const std::int32_t *labels() const { return labels_; }
    const char *last_error() const { return error_.c_str(); }

private:
    int check_signal(const amb_wave_signal &signal);
    void build_delayed_signals(const amb_wave_signal &signal);
    // The series of one block's motion as correlated, in pixels: itself, or its running mean (in smoothed_).
    const float *prepared(const std::int16_t *series);
    // Root of the summed squared deviations of a series from its mean.
    double spread(const float *series) const;
    // Eq. 4.5 between a series and delayed signal `delay`; 0 for a series that did not move.
    float correlation(const float *series, double series_spread, std::int32_t delay) const;
    // The best correlation of one series over the delayed signals, and the delay reaching it.
    float best_correlation(const float *series, std::int32_t *best_delay, std::int32_t delays) const;

    Config config_;
    ErrorText error_;
    std::int32_t blocks_;
    std::int32_t frames_ = 0;
    std::int32_t components_ = 0;
    std::int16_t *motion_x_ = nullptr, *motion_y_ = nullptr;  // blocks * max_frames, block-major, 1/256 px
    double *times_ = nullptr;                          // max_frames
    float *signals_ = nullptr;                         // max_delays * max_frames, normalised delayed inputs
    float *ncc_x_ = nullptr, *ncc_y_ = nullptr;
    std::int32_t *delay_x_ = nullptr, *delay_y_ = nullptr;
    std::uint8_t *matched_ = nullptr;
    float *scores_ = nullptr;  // min(ncc x, ncc y) per block
    float *smoothed_ = nullptr;  // max_frames: one series after the running mean
    std::int32_t *labels_ = nullptr, *scratch_ = nullptr;
    flow::BlockSet *sets_ = nullptr;
};

}  // namespace amb

struct amb_wave : amb::WaveDetector {
    using WaveDetector::WaveDetector;
};
