// template_tracker.cpp: exhaustive zero-mean NCC search with a parabolic sub-pixel peak (Sec. 4.2.2).
#include "amb/flow/template_tracker.hpp"
#include "amb/core/image_checks.hpp"

#include <cmath>

namespace amb {
namespace {

constexpr std::int32_t kMaxRadius = 512;
constexpr std::int32_t kMaxSide = 16384;  // keeps every row sum of score_at within 32 bits
constexpr float kNotSearched = -2.0f;  // below every NCC

// The vertex of the parabola through (-1, a), (0, b), (1, c), for a peak at b; 0 when flat.
double peak_offset(double a, double b, double c) {
    const double curvature = a - 2.0 * b + c;
    if (!(curvature < 0.0)) return 0.0;
    const double offset = 0.5 * (a - c) / curvature;
    return offset < -0.5 ? -0.5 : (offset > 0.5 ? 0.5 : offset);
}

}  // namespace

int TemplateTracker::check_config(const Config &c, ErrorText &why) {
    if (c.width <= 0 || c.height <= 0 || c.width > kMaxSide || c.height > kMaxSide)
        return why.fail(AMB_E_INVALID_ARGUMENT, "image size %dx%d must be within 1x1..%dx%d", c.width, c.height,
                        kMaxSide, kMaxSide);
    if (c.max_template_pixels < 4)
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_template_pixels %d must be >= 4", c.max_template_pixels);
    if (c.search_radius < 0 || c.search_radius > kMaxRadius)
        return why.fail(AMB_E_INVALID_ARGUMENT, "search_radius %d must be within 0..%d", c.search_radius, kMaxRadius);
    if (!(c.min_score >= -1.0) || !(c.min_score <= 1.0))
        return why.fail(AMB_E_INVALID_ARGUMENT, "min_score %g must be within [-1, 1]", c.min_score);
    return AMB_OK;
}

void TemplateTracker::lay_out(MemoryLayout &layout, const Config &c, TemplateTracker *self) {
    const std::size_t side = 2 * static_cast<std::size_t>(c.search_radius) + 1;
    std::uint8_t *masked = layout.take<std::uint8_t>(static_cast<std::size_t>(c.max_template_pixels));
    std::uint8_t *mask = layout.take<std::uint8_t>(static_cast<std::size_t>(c.max_template_pixels));
    float *scores = layout.take<float>(side * side);
    if (!self) return;
    self->masked_ = masked;
    self->mask_ = mask;
    self->scores_ = scores;
}

int TemplateTracker::check_image(const amb_grey_image &image) {
    return amb::check_image(image.pixels, image.width, image.height, image.stride, image.width, config_.width,
                       config_.height, "image", error_);
}

int TemplateTracker::set(const amb_grey_image &image, const amb_pixel_box &box, const std::uint8_t *mask,
                         std::int32_t mask_stride) {
    if (const int status = check_image(image)) return status;
    if (box.width <= 0 || box.height <= 0 || box.x < 0 || box.y < 0 || box.x + box.width > image.width ||
        box.y + box.height > image.height)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "box (%d, %d) %dx%d is not inside the %dx%d image", box.x, box.y,
                           box.width, box.height, image.width, image.height);
    if (static_cast<long long>(box.width) * box.height > config_.max_template_pixels)
        return error_.fail(AMB_E_CAPACITY, "box %dx%d exceeds max_template_pixels %d", box.width, box.height,
                           config_.max_template_pixels);
    if (mask && mask_stride < box.width)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "mask stride %d is less than the box width %d", mask_stride, box.width);

    double count = 0.0, sum = 0.0, squares = 0.0;
    for (std::int32_t v = 0; v < box.height; ++v)
        for (std::int32_t u = 0; u < box.width; ++u) {
            const std::uint8_t inside = !mask || mask[static_cast<std::ptrdiff_t>(v) * mask_stride + u];
            const std::uint8_t value = image.pixels[static_cast<std::ptrdiff_t>(box.y + v) * image.stride + box.x + u];
            mask_[v * box.width + u] = inside;
            masked_[v * box.width + u] = inside ? value : 0;
            count += inside;
            sum += inside * value;
            squares += inside * double(value) * value;
        }
    if (count < 4) return error_.fail(AMB_E_INVALID_ARGUMENT, "the mask leaves %g pixels; a template needs 4", count);
    const double spread_squared = squares - sum * sum / count;
    if (spread_squared < 1.0) return error_.fail(AMB_E_INVALID_ARGUMENT, "the template has no contrast");
    width_ = box.width;
    height_ = box.height;
    pixels_ = count;
    mean_ = sum / count;
    norm_ = std::sqrt(spread_squared);
    error_.clear();
    return AMB_OK;
}

// Zero-mean NCC over the n masked pixels (mask m, template T, image window I):
//   rho = sum m (T - mean T) I / (|m (T - mean T)| sqrt(sum m I^2 - (sum m I)^2 / n)),
// the numerator being sum m T I - mean T sum m I; the three sums are exact integers.
float TemplateTracker::score_at(const amb_grey_image &image, std::int32_t x, std::int32_t y) const {
    std::uint64_t cross = 0, sum = 0, squares = 0;
    for (std::int32_t v = 0; v < height_; ++v) {
        const std::uint8_t *row = image.pixels + static_cast<std::ptrdiff_t>(y + v) * image.stride + x;
        const std::uint8_t *t = masked_ + v * width_, *m = mask_ + v * width_;
        std::uint32_t row_cross = 0, row_sum = 0, row_squares = 0;  // < 2^32: rows are at most kMaxSide
        for (std::int32_t u = 0; u < width_; ++u) {
            const std::uint32_t value = row[u];
            row_cross += t[u] * value;
            row_sum += m[u] * value;
            row_squares += m[u] * value * value;
        }
        cross += row_cross;
        sum += row_sum;
        squares += row_squares;
    }
    const double mean_sum = static_cast<double>(sum);
    const double variance = static_cast<double>(squares) - mean_sum * mean_sum / pixels_;
    if (!(variance > 1.0)) return 0.0f;
    return static_cast<float>((static_cast<double>(cross) - mean_ * mean_sum) / (norm_ * std::sqrt(variance)));
}

int TemplateTracker::find(const amb_grey_image &image, std::int32_t guess_x, std::int32_t guess_y,
                          amb_template_match &match) {
    if (const int status = check_image(image)) return status;
    if (width_ == 0) return error_.fail(AMB_E_STATE, "no template has been set");
    const std::int32_t r = config_.search_radius, side = 2 * r + 1;
    float best = kNotSearched;
    std::int32_t best_x = 0, best_y = 0;
    for (std::int32_t oy = -r; oy <= r; ++oy)
        for (std::int32_t ox = -r; ox <= r; ++ox) {
            const std::int32_t x = guess_x + ox, y = guess_y + oy;
            float &score = scores_[(oy + r) * side + ox + r];
            const bool inside = x >= 0 && y >= 0 && x + width_ <= image.width && y + height_ <= image.height;
            score = inside ? score_at(image, x, y) : kNotSearched;
            if (score > best) {
                best = score;
                best_x = ox;
                best_y = oy;
            }
        }
    if (best == kNotSearched)
        return error_.fail(AMB_E_LOST, "every offset around (%d, %d) puts the template outside the image", guess_x, guess_y);
    // The sub-pixel peak, where both neighbours were searched.
    const float *at = scores_ + (best_y + r) * side + best_x + r;
    const bool x_inside = best_x > -r && best_x < r && at[-1] > kNotSearched && at[1] > kNotSearched;
    const bool y_inside = best_y > -r && best_y < r && at[-side] > kNotSearched && at[side] > kNotSearched;
    match.x = guess_x + best_x + (x_inside ? peak_offset(at[-1], best, at[1]) : 0.0);
    match.y = guess_y + best_y + (y_inside ? peak_offset(at[-side], best, at[side]) : 0.0);
    match.score = best;
    if (best < config_.min_score)
        return error_.fail(AMB_E_LOST, "best zero-mean NCC %.3f is below min_score %.3f", best, config_.min_score);
    error_.clear();
    return AMB_OK;
}

}  // namespace amb
