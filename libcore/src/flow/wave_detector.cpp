// wave_detector.cpp: normalised cross-correlation of block motion with the delayed wave (Eq. 4.1-4.5).
#include "amb/flow/wave_detector.hpp"

#include <algorithm>
#include <cmath>

namespace amb {
namespace {

constexpr std::int32_t kMaxBlocks = 1 << 20;
constexpr std::int32_t kMaxFrames = 1 << 16;
// A series whose spread (root of the summed squared deviations) is below this did not move: its
// correlation is reported as 0 rather than as noise divided by nearly nothing.
constexpr double kStillSpread = 1e-4;
constexpr std::int32_t kMaxSmoothingFrames = 31;
// A motion is stored in 1/kMotionUnitsPerPx pixel (wave_detector.hpp), so it is at most this many pixels.
constexpr double kMotionUnitsPerPx = 256.0;
constexpr double kMaxMotionPx = 32767.0 / kMotionUnitsPerPx;

std::int16_t stored_motion(float px) { return static_cast<std::int16_t>(std::lround(px * kMotionUnitsPerPx)); }

}  // namespace

int WaveDetector::check_config(const Config &c, ErrorText &why) {
    if (c.blocks_x <= 0 || c.blocks_y <= 0 || static_cast<long long>(c.blocks_x) * c.blocks_y > kMaxBlocks)
        return why.fail(AMB_E_INVALID_ARGUMENT, "block grid %dx%d must be positive and at most %d blocks", c.blocks_x,
                        c.blocks_y, kMaxBlocks);
    if (c.block_size_px <= 0) return why.fail(AMB_E_INVALID_ARGUMENT, "block_size_px %d must be > 0", c.block_size_px);
    if (c.max_frames < 3 || c.max_frames > kMaxFrames)
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_frames %d must be within 3..%d", c.max_frames, kMaxFrames);
    if (c.max_delays < 1 || c.max_delays > kMaxFrames)
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_delays %d must be within 1..%d", c.max_delays, kMaxFrames);
    if (!(c.lambda_hand > -1.0) || !(c.lambda_hand <= 1.0))
        return why.fail(AMB_E_INVALID_ARGUMENT, "lambda_hand %g must be within (-1, 1]", c.lambda_hand);
    if (c.smoothing_frames < 0 || c.smoothing_frames > kMaxSmoothingFrames ||
        (c.smoothing_frames > 1 && c.smoothing_frames % 2 == 0))
        return why.fail(AMB_E_INVALID_ARGUMENT, "smoothing_frames %d must be 0, 1 or odd within 3..%d",
                        c.smoothing_frames, kMaxSmoothingFrames);
    return AMB_OK;
}

void WaveDetector::lay_out(MemoryLayout &layout, const Config &c, WaveDetector *self) {
    const std::size_t blocks = static_cast<std::size_t>(c.blocks_x) * static_cast<std::size_t>(c.blocks_y);
    const std::size_t frames = static_cast<std::size_t>(c.max_frames);
    std::int16_t *motion_x = layout.take<std::int16_t>(blocks * frames);
    std::int16_t *motion_y = layout.take<std::int16_t>(blocks * frames);
    double *times = layout.take<double>(frames);
    float *signals = layout.take<float>(static_cast<std::size_t>(c.max_delays) * frames);
    float *ncc_x = layout.take<float>(blocks);
    float *ncc_y = layout.take<float>(blocks);
    std::int32_t *delay_x = layout.take<std::int32_t>(blocks);
    std::int32_t *delay_y = layout.take<std::int32_t>(blocks);
    std::uint8_t *matched = layout.take<std::uint8_t>(blocks);
    float *scores = layout.take<float>(blocks);
    std::int32_t *labels = layout.take<std::int32_t>(blocks);
    std::int32_t *scratch = layout.take<std::int32_t>(blocks);
    flow::BlockSet *sets = layout.take<flow::BlockSet>(blocks);
    float *smoothed = layout.take<float>(frames);
    if (!self) return;
    self->smoothed_ = smoothed;
    self->motion_x_ = motion_x;
    self->motion_y_ = motion_y;
    self->times_ = times;
    self->signals_ = signals;
    self->ncc_x_ = ncc_x;
    self->ncc_y_ = ncc_y;
    self->delay_x_ = delay_x;
    self->delay_y_ = delay_y;
    self->matched_ = matched;
    self->scores_ = scores;
    self->labels_ = labels;
    self->scratch_ = scratch;
    self->sets_ = sets;
    std::fill(ncc_x, ncc_x + blocks, 0.0f);
    std::fill(ncc_y, ncc_y + blocks, 0.0f);
    std::fill(delay_x, delay_x + blocks, 0);
    std::fill(delay_y, delay_y + blocks, 0);
    std::fill(labels, labels + blocks, 0);
}

int WaveDetector::add_motion(const amb_block_motion *motions, std::int32_t count, double time_s) {
    if (!motions) return error_.fail(AMB_E_INVALID_ARGUMENT, "motions is NULL");
    if (count != blocks_)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "%d motions given, the grid has %d blocks", count, blocks_);
    if (!std::isfinite(time_s)) return error_.fail(AMB_E_INVALID_ARGUMENT, "time_s is not finite");
    if (frames_ >= config_.max_frames)
        return error_.fail(AMB_E_CAPACITY, "the episode is full: max_frames %d", config_.max_frames);
    for (std::int32_t b = 0; b < blocks_; ++b)
        if (!(std::abs(motions[b].dx) <= kMaxMotionPx) || !(std::abs(motions[b].dy) <= kMaxMotionPx))
            return error_.fail(AMB_E_INVALID_ARGUMENT, "block %d moves (%g, %g) px: a motion must be finite and within %g px",
                               b, motions[b].dx, motions[b].dy, kMaxMotionPx);
    const std::size_t stride = static_cast<std::size_t>(config_.max_frames);
    for (std::int32_t b = 0; b < blocks_; ++b) {
        motion_x_[b * stride + frames_] = stored_motion(motions[b].dx);
        motion_y_[b * stride + frames_] = stored_motion(motions[b].dy);
    }
    times_[frames_] = time_s;
    ++frames_;
    error_.clear();
    return AMB_OK;
}

int WaveDetector::check_signal(const amb_wave_signal &s) {
    if (!(s.frequency_hz > 0) || !std::isfinite(s.frequency_hz))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "frequency_hz %g must be > 0", s.frequency_hz);
    if (!(s.cycles > 0) || !std::isfinite(s.cycles))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "cycles %g must be > 0", s.cycles);
    if (!std::isfinite(s.start_time_s)) return error_.fail(AMB_E_INVALID_ARGUMENT, "start_time_s is not finite");
    if (s.delays < 1 || s.delays > config_.max_delays)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "delays %d must be within 1..max_delays %d", s.delays,
                           config_.max_delays);
    if (frames_ < 3) return error_.fail(AMB_E_STATE, "the episode has %d frames; detection needs 3", frames_);
    return AMB_OK;
}

// Row k of signals_: the input of Eq. 4.1, gamma(t) = sin(2 pi f (t - start)), delayed by tau_k =
// k / (f delays) within the interval the wave played (0 while the wrist was held still), sampled at the
// episode's times, then made zero-mean and unit-norm (all zeros if the wave missed the episode). Keeping
// the interval fixed makes each delay a pure phase shift: the image velocity of Eq. 4.2-4.4 is the
// sine's derivative, a quarter period ahead, with either sign, and one of the delays matches it.
void WaveDetector::build_delayed_signals(const amb_wave_signal &s) {
    const double duration = s.cycles / s.frequency_hz;
    for (std::int32_t k = 0; k < s.delays; ++k) {
        float *row = signals_ + static_cast<std::size_t>(k) * config_.max_frames;
        const double delay = k / (s.frequency_hz * s.delays);
        double sum = 0.0;
        for (std::int32_t i = 0; i < frames_; ++i) {
            const double t = times_[i] - s.start_time_s;
            row[i] = (t >= 0.0 && t <= duration) ? static_cast<float>(std::sin(2.0 * M_PI * s.frequency_hz * (t - delay)))
                                                 : 0.0f;
            sum += row[i];
        }
        const double mean = sum / frames_;
        double squares = 0.0;
        for (std::int32_t i = 0; i < frames_; ++i) squares += (row[i] - mean) * (row[i] - mean);
        const double scale = squares > 0.0 ? 1.0 / std::sqrt(squares) : 0.0;
        for (std::int32_t i = 0; i < frames_; ++i) row[i] = static_cast<float>((row[i] - mean) * scale);
    }
}

// The running mean over the frames i - h .. i + h that exist (h = smoothing_frames / 2; h = 0 is the series
// itself), by a running sum of the stored integers, which cannot drift.
const float *WaveDetector::prepared(const std::int16_t *series) {
    const std::int32_t h = config_.smoothing_frames / 2;
    std::int64_t sum = 0;
    std::int32_t first = 0, end = 0;  // the window [first, end)
    for (std::int32_t i = 0; i < frames_; ++i) {
        for (; end < std::min(frames_, i + h + 1); ++end) sum += series[end];
        for (; first < i - h; ++first) sum -= series[first];
        smoothed_[i] = static_cast<float>(static_cast<double>(sum) / (kMotionUnitsPerPx * (end - first)));
    }
    return smoothed_;
}

double WaveDetector::spread(const float *series) const {
    double sum = 0.0, squares = 0.0;
    for (std::int32_t i = 0; i < frames_; ++i) sum += series[i];
    const double mean = sum / frames_;
    for (std::int32_t i = 0; i < frames_; ++i) squares += (series[i] - mean) * (series[i] - mean);
    return std::sqrt(squares);
}

// Eq. 4.5: rho(X, Y) = cov(X, Y) / sqrt(var(X) var(Y)). Each delayed X is already zero-mean and of unit
// norm, so rho_k = sum_i X_k[i] (Y[i] - mean Y) / |Y - mean Y| = sum_i X_k[i] Y[i] / |Y - mean Y|.
float WaveDetector::correlation(const float *series, double series_spread, std::int32_t delay) const {
    if (series_spread < kStillSpread) return 0.0f;
    const float *signal = signals_ + static_cast<std::size_t>(delay) * config_.max_frames;
    float dot = 0.0f;
    for (std::int32_t i = 0; i < frames_; ++i) dot += signal[i] * series[i];
    return static_cast<float>(dot / series_spread);
}

float WaveDetector::best_correlation(const float *series, std::int32_t *best_delay, std::int32_t delays) const {
    const double series_spread = spread(series);
    float best = correlation(series, series_spread, 0);
    *best_delay = 0;
    for (std::int32_t k = 1; k < delays; ++k) {
        const float rho = correlation(series, series_spread, k);
        if (rho > best) {
            best = rho;
            *best_delay = k;
        }
    }
    return best;
}

int WaveDetector::detect(const amb_wave_signal &signal, amb_wave_detection &detection) {
    if (const int status = check_signal(signal)) return status;
    build_delayed_signals(signal);
    const std::size_t stride = static_cast<std::size_t>(config_.max_frames);
    std::int32_t matched = 0;
    for (std::int32_t b = 0; b < blocks_; ++b) {
        ncc_x_[b] = best_correlation(prepared(motion_x_ + b * stride), &delay_x_[b], signal.delays);
        ncc_y_[b] = best_correlation(prepared(motion_y_ + b * stride), &delay_y_[b], signal.delays);
        // Sec. 4.2.1: a block matches the exploratory wave when both components reach lambda_hand.
        matched_[b] = ncc_x_[b] >= config_.lambda_hand && ncc_y_[b] >= config_.lambda_hand;
        scores_[b] = std::min(ncc_x_[b], ncc_y_[b]);
        matched += matched_[b];
    }
    // The hand is the largest connected set of matching blocks (Fig. 4.3).
    components_ = flow::label_connected_blocks(matched_, scores_, config_.blocks_x, config_.blocks_y, labels_,
                                               scratch_, sets_);
    detection.matched_blocks = matched;
    detection.components = components_;
    error_.clear();
    return AMB_OK;
}

int WaveDetector::component_at(std::int32_t index, amb_wave_component &component) const {
    if (index < 0 || index >= components_) return AMB_E_INVALID_ARGUMENT;
    const flow::BlockSet &set = sets_[index];
    const std::int32_t size = config_.block_size_px;
    component.blocks = set.blocks;
    component.box = {set.min_x * size, set.min_y * size, (set.max_x - set.min_x + 1) * size,
                     (set.max_y - set.min_y + 1) * size};
    component.mean_ncc = set.score_sum / set.blocks;
    return AMB_OK;
}

int WaveDetector::ncc_curve(const amb_wave_signal &signal, std::int32_t block, float *ncc_x, float *ncc_y) {
    if (!ncc_x || !ncc_y) return error_.fail(AMB_E_INVALID_ARGUMENT, "output arrays are NULL");
    if (block < 0 || block >= blocks_)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "block %d is outside the grid of %d blocks", block, blocks_);
    if (const int status = check_signal(signal)) return status;
    build_delayed_signals(signal);
    const std::size_t stride = static_cast<std::size_t>(config_.max_frames);
    const float *series_x = prepared(motion_x_ + block * stride);
    const double spread_x = spread(series_x);
    for (std::int32_t k = 0; k < signal.delays; ++k) ncc_x[k] = correlation(series_x, spread_x, k);
    const float *series_y = prepared(motion_y_ + block * stride);
    const double spread_y = spread(series_y);
    for (std::int32_t k = 0; k < signal.delays; ++k) ncc_y[k] = correlation(series_y, spread_y, k);
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
