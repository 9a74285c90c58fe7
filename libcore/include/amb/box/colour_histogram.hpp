// colour_histogram.hpp: hue-saturation histograms and the normalised Hellinger distance (Eq. 6.8-6.9).
#pragma once

#include <cstdint>

#include "amb/core/memory_layout.hpp"

namespace amb {

// Which bin a hue (OpenCV's 8-bit [0, 180)) and a saturation ([0, 256)) fall into, hue major.
class ColourBins {
public:
    void set(std::int32_t hue_bins, std::int32_t saturation_bins);
    std::int32_t count() const { return count_; }
    std::int32_t bin(std::uint8_t hue, std::uint8_t saturation) const {
        return hue_bin_[hue] * saturation_bins_ + saturation_bin_[saturation];
    }

private:
    std::uint8_t hue_bin_[256] = {};
    std::uint8_t saturation_bin_[256] = {};
    std::int32_t saturation_bins_ = 1, count_ = 1;
};

// Integer counts of one evaluation's samples; clearing touches only the bins that were filled.
class SampleHistogram {
public:
    static void lay_out(MemoryLayout &layout, std::int32_t bins, SampleHistogram *self);
    void clear();
    void add(std::int32_t bin) {
        if (counts_[bin]++ == 0) filled_[filled_count_++] = bin;
        ++total_;
    }
    std::int32_t total() const { return total_; }
    std::int32_t filled_count() const { return filled_count_; }
    const std::int32_t *filled() const { return filled_; }
    std::int32_t count(std::int32_t bin) const { return counts_[bin]; }

private:
    std::int32_t *counts_ = nullptr;
    std::int32_t *filled_ = nullptr;
    std::int32_t filled_count_ = 0, total_ = 0;
};

// The box's own histogram B, with the square root of each bin kept for the distance.
class ReferenceHistogram {
public:
    static void lay_out(MemoryLayout &layout, std::int32_t bins, ReferenceHistogram *self);
    void clear();
    void add(const SampleHistogram &samples);
    double total() const { return total_; }
    const double *counts() const { return counts_; }
    // Eq. 6.8-6.9: d(B, H) = sqrt(1 - sum_b sqrt(B(b) H(b)) / sqrt(mean(B) mean(H) n^2)); the mean times the
    // number of bins n is the total, so the denominator is sqrt(total(B) total(H)). 1 when either is empty.
    double hellinger_distance(const SampleHistogram &h) const;

private:
    double *counts_ = nullptr;
    double *square_roots_ = nullptr;
    std::int32_t bins_ = 0;
    double total_ = 0.0;
};

}  // namespace amb
