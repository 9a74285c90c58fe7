// template_tracker.hpp: finding the hand again after a small move by zero-mean NCC (Sec. 4.2.2).
//
// The template is the hand's bounding box from the wave, optionally masked to the blocks that moved with
// the wave so that the still background inside the box does not pull the match back to where it was.
// The search is exhaustive over +-search_radius; the scores of the last search are kept for the
// sub-pixel refinement of the peak.
#pragma once

#include <cstdint>

#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/flow.h"

namespace amb {

class TemplateTracker {
public:
    using Config = amb_template_tracker_config;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, TemplateTracker *self);
    explicit TemplateTracker(const Config &config) : config_(config) {}

    int set(const amb_grey_image &image, const amb_pixel_box &box, const std::uint8_t *mask, std::int32_t mask_stride);
    int find(const amb_grey_image &image, std::int32_t guess_x, std::int32_t guess_y, amb_template_match &match);
    const char *last_error() const { return error_.c_str(); }

private:
    int check_image(const amb_grey_image &image);
    // Zero-mean NCC of the template with the image window whose top-left corner is (x, y).
    float score_at(const amb_grey_image &image, std::int32_t x, std::int32_t y) const;

    Config config_;
    ErrorText error_;
    std::uint8_t *masked_ = nullptr;  // mask * template, row-major, width_ x height_
    std::uint8_t *mask_ = nullptr;    // 1 inside the mask, 0 outside
    float *scores_ = nullptr;         // (2 search_radius + 1)^2 of the last search
    std::int32_t width_ = 0, height_ = 0;
    double pixels_ = 0.0;  // n, the masked pixel count
    double mean_ = 0.0;    // the template's mean over the mask
    double norm_ = 0.0;    // |m (T - mean)|
};

}  // namespace amb

struct amb_template_tracker : amb::TemplateTracker {
    using TemplateTracker::TemplateTracker;
};
