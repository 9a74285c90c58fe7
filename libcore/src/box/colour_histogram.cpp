// colour_histogram.cpp: hue-saturation bins, sample counts and the normalised Hellinger distance.
#include "amb/box/colour_histogram.hpp"

#include <cmath>

namespace amb {
namespace {

// OpenCV's 8-bit hue runs over [0, 180); a larger byte is taken as the last hue.
constexpr std::int32_t kHueRange = 180;

}  // namespace

void ColourBins::set(std::int32_t hue_bins, std::int32_t saturation_bins) {
    for (std::int32_t value = 0; value < 256; ++value) {
        const std::int32_t hue = value < kHueRange ? value : kHueRange - 1;
        hue_bin_[value] = static_cast<std::uint8_t>(hue * hue_bins / kHueRange);
        saturation_bin_[value] = static_cast<std::uint8_t>(value * saturation_bins / 256);
    }
    saturation_bins_ = saturation_bins;
    count_ = hue_bins * saturation_bins;
}

void SampleHistogram::lay_out(MemoryLayout &layout, std::int32_t bins, SampleHistogram *self) {
    std::int32_t *counts = layout.take<std::int32_t>(static_cast<std::size_t>(bins));
    std::int32_t *filled = layout.take<std::int32_t>(static_cast<std::size_t>(bins));
    if (!self) return;
    self->counts_ = counts;
    self->filled_ = filled;
    for (std::int32_t b = 0; b < bins; ++b) counts[b] = 0;
    self->filled_count_ = self->total_ = 0;
}

void SampleHistogram::clear() {
    for (std::int32_t i = 0; i < filled_count_; ++i) counts_[filled_[i]] = 0;
    filled_count_ = total_ = 0;
}

void ReferenceHistogram::lay_out(MemoryLayout &layout, std::int32_t bins, ReferenceHistogram *self) {
    double *counts = layout.take<double>(static_cast<std::size_t>(bins));
    double *roots = layout.take<double>(static_cast<std::size_t>(bins));
    if (!self) return;
    self->counts_ = counts;
    self->square_roots_ = roots;
    self->bins_ = bins;
    self->clear();
}

void ReferenceHistogram::clear() {
    for (std::int32_t b = 0; b < bins_; ++b) counts_[b] = square_roots_[b] = 0.0;
    total_ = 0.0;
}

void ReferenceHistogram::add(const SampleHistogram &samples) {
    for (std::int32_t i = 0; i < samples.filled_count(); ++i) {
        const std::int32_t b = samples.filled()[i];
        counts_[b] += samples.count(b);
        square_roots_[b] = std::sqrt(counts_[b]);
    }
    total_ += samples.total();
}

double ReferenceHistogram::hellinger_distance(const SampleHistogram &h) const {
    if (total_ <= 0.0 || h.total() == 0) return 1.0;
    double overlap = 0.0;  // only bins that h fills contribute
    for (std::int32_t i = 0; i < h.filled_count(); ++i) {
        const std::int32_t b = h.filled()[i];
        overlap += square_roots_[b] * std::sqrt(static_cast<double>(h.count(b)));
    }
    // Eq. 6.8, with Eq. 6.9's means times the bin count written as the totals.
    const double similarity = overlap / std::sqrt(total_ * h.total());
    return std::sqrt(std::fmax(0.0, 1.0 - similarity));
}

}  // namespace amb
