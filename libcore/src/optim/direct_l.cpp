// direct_l.cpp: DIRECT-L (Gablonsky and Kelley 2001) over the unit cube, in fixed memory.
#include "amb/optim/direct_l.hpp"

#include <cmath>
#include <cstring>

#include "amb/optim/direct_hull.hpp"

namespace amb {
namespace {

// 3^-level, the side of a rectangle trisected level times along it.
double side_of_level(std::int32_t level) {
    double side = 1.0;
    for (std::int32_t i = 0; i < level; ++i) side /= 3.0;
    return side;
}

}  // namespace

int DirectL::check_config(const Config &c, ErrorText &why) {
    if (c.max_dimensions < 1 || c.max_dimensions > AMB_DIRECT_MAX_DIMENSIONS)
        return why.fail(AMB_E_INVALID_ARGUMENT, "max_dimensions %d must be in [1, %d]", c.max_dimensions,
                        AMB_DIRECT_MAX_DIMENSIONS);
    if (c.max_rectangles < 1) return why.fail(AMB_E_INVALID_ARGUMENT, "max_rectangles %d must be >= 1", c.max_rectangles);
    return AMB_OK;
}

void DirectL::lay_out(MemoryLayout &layout, const Config &c, DirectL *self) {
    const std::size_t rectangles = static_cast<std::size_t>(c.max_rectangles);
    const std::size_t n = static_cast<std::size_t>(c.max_dimensions);
    double *centres = layout.take<double>(rectangles * n);
    double *values = layout.take<double>(rectangles);
    std::int32_t *ages = layout.take<std::int32_t>(rectangles);
    std::uint8_t *levels = layout.take<std::uint8_t>(rectangles * n);
    std::uint8_t *size_levels = layout.take<std::uint8_t>(rectangles);
    std::int32_t *best_of_level = layout.take<std::int32_t>(kLevels);
    double *candidate_sizes = layout.take<double>(kLevels);
    double *candidate_values = layout.take<double>(kLevels);
    std::int32_t *candidate_rectangles = layout.take<std::int32_t>(kLevels);
    std::int32_t *hull = layout.take<std::int32_t>(kLevels);
    std::int32_t *chosen = layout.take<std::int32_t>(kLevels);
    double *point = layout.take<double>(n);
    double *side_values = layout.take<double>(2 * n);
    std::int32_t *side_order = layout.take<std::int32_t>(n);
    double *x_scaled = layout.take<double>(n);
    double *best_unit = layout.take<double>(n);
    if (!self) return;
    self->centres_ = centres;
    self->values_ = values;
    self->ages_ = ages;
    self->levels_ = levels;
    self->size_levels_ = size_levels;
    self->best_of_level_ = best_of_level;
    self->candidate_sizes_ = candidate_sizes;
    self->candidate_values_ = candidate_values;
    self->candidate_rectangles_ = candidate_rectangles;
    self->hull_ = hull;
    self->chosen_ = chosen;
    self->point_ = point;
    self->side_values_ = side_values;
    self->side_order_ = side_order;
    self->x_scaled_ = x_scaled;
    self->best_unit_ = best_unit;
}

int DirectL::check_search(std::int32_t dimensions, const double *lower, const double *upper,
                          const amb_direct_options &o) {
    if (dimensions < 1 || dimensions > config_.max_dimensions)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "dimensions %d must be in [1, max_dimensions %d]", dimensions,
                           config_.max_dimensions);
    if (!lower || !upper) return error_.fail(AMB_E_INVALID_ARGUMENT, "lower or upper bounds are NULL");
    for (std::int32_t i = 0; i < dimensions; ++i)
        if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || !(lower[i] < upper[i]))
            return error_.fail(AMB_E_INVALID_ARGUMENT, "bounds of dimension %d, [%g, %g], must be finite with lower < upper",
                               i, lower[i], upper[i]);
    if (o.max_evaluations < 1)
        return error_.fail(AMB_E_INVALID_ARGUMENT, "max_evaluations %d must be >= 1", o.max_evaluations);
    if (std::isnan(o.stop_value)) return error_.fail(AMB_E_INVALID_ARGUMENT, "stop_value is NaN (use -INFINITY for off)");
    if (!(o.min_side >= 0.0 && o.min_side < 1.0))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "min_side %g must be in [0, 1)", o.min_side);
    if (!(o.epsilon >= 0.0) || !std::isfinite(o.epsilon))
        return error_.fail(AMB_E_INVALID_ARGUMENT, "epsilon %g must be finite and >= 0", o.epsilon);
    return AMB_OK;
}

DirectL::Step DirectL::evaluate(const double *unit, double &value) {
    for (std::int32_t i = 0; i < dimensions_; ++i) x_scaled_[i] = lower_[i] + unit[i] * (upper_[i] - lower_[i]);
    value = objective_(x_scaled_, dimensions_);
    ++evaluations_;
    if (!std::isfinite(value)) {
        bad_value_ = true;
        return Step::stop;
    }
    if (value < best_value_) {
        best_value_ = value;
        std::memcpy(best_unit_, unit, sizeof(double) * static_cast<std::size_t>(dimensions_));
    }
    if (value <= options_.stop_value) {
        stopped_by_ = AMB_DIRECT_STOPPED_VALUE;
        return Step::stop;
    }
    if (evaluations_ >= options_.max_evaluations) {
        stopped_by_ = AMB_DIRECT_STOPPED_EVALUATIONS;
        return Step::stop;
    }
    return Step::go_on;
}

void DirectL::add_rectangle(const double *centre, const std::uint8_t *levels, double value) {
    const std::size_t n = static_cast<std::size_t>(config_.max_dimensions);
    const std::size_t at = static_cast<std::size_t>(count_);
    std::memcpy(centres_ + at * n, centre, sizeof(double) * static_cast<std::size_t>(dimensions_));
    std::memcpy(levels_ + at * n, levels, static_cast<std::size_t>(dimensions_));
    values_[at] = value;
    ages_[at] = next_age_++;
    if (value == best_value_ && std::memcmp(centre, best_unit_, sizeof(double) * static_cast<std::size_t>(dimensions_)) == 0)
        best_rectangle_ = count_;
    size_levels_[at] = static_cast<std::uint8_t>(smallest_level(count_));
    ++count_;
}

std::int32_t DirectL::smallest_level(std::int32_t rectangle) const {
    const std::uint8_t *levels = levels_ + static_cast<std::size_t>(rectangle) * config_.max_dimensions;
    std::int32_t smallest = levels[0];
    for (std::int32_t i = 1; i < dimensions_; ++i)
        if (levels[i] < smallest) smallest = levels[i];
    return smallest;
}

bool DirectL::is_small(std::int32_t rectangle) const {
    const std::uint8_t *levels = levels_ + static_cast<std::size_t>(rectangle) * config_.max_dimensions;
    for (std::int32_t i = 0; i < dimensions_; ++i)
        if (side_of_level(levels[i]) > options_.min_side) return false;
    return true;
}

std::int32_t DirectL::choose_rectangles() {
    for (std::int32_t k = 0; k < kLevels; ++k) best_of_level_[k] = -1;
    // The best of each size: the lowest value, the oldest of equal values (DIRECT-L takes one of them).
    for (std::int32_t r = 0; r < count_; ++r) {
        const std::int32_t k = size_levels_[r];
        if (k >= kLevels) continue;
        const std::int32_t b = best_of_level_[k];
        if (b < 0 || values_[r] < values_[b] || (values_[r] == values_[b] && ages_[r] < ages_[b])) best_of_level_[k] = r;
    }
    // Gablonsky's size, half the longest side, grows as the level falls.
    std::int32_t candidates = 0;
    for (std::int32_t k = kLevels - 1; k >= 0; --k) {
        const std::int32_t b = best_of_level_[k];
        if (b < 0) continue;
        candidate_sizes_[candidates] = 0.5 * side_of_level(k);
        candidate_values_[candidates] = values_[b];
        candidate_rectangles_[candidates] = b;
        ++candidates;
    }
    const std::int32_t chosen = potentially_optimal(candidate_sizes_, candidate_values_, candidates, best_value_,
                                                    options_.epsilon, hull_, chosen_);
    for (std::int32_t i = 0; i < chosen; ++i) chosen_[i] = candidate_rectangles_[chosen_[i]];
    return chosen;
}

DirectL::Step DirectL::divide(std::int32_t rectangle) {
    const std::size_t n = static_cast<std::size_t>(config_.max_dimensions);
    double *centre = centres_ + static_cast<std::size_t>(rectangle) * n;
    std::uint8_t *levels = levels_ + static_cast<std::size_t>(rectangle) * n;
    const std::int32_t level = size_levels_[rectangle];
    std::int32_t longest = 0;
    for (std::int32_t i = 0; i < dimensions_; ++i)
        if (levels[i] == level) side_order_[longest++] = i;
    if (count_ + 2 * longest > config_.max_rectangles) {
        stopped_by_ = AMB_DIRECT_STOPPED_CAPACITY;
        error_.fail(AMB_E_CAPACITY, "dividing a rectangle needs %d more rectangles; %d of max_rectangles %d are left",
                    2 * longest, config_.max_rectangles - count_, config_.max_rectangles);
        return Step::stop;
    }
    // Sample one third of the longest side away from the centre, on both sides, along every longest side.
    const double offset = side_of_level(level + 1);
    std::memcpy(point_, centre, sizeof(double) * static_cast<std::size_t>(dimensions_));
    for (std::int32_t s = 0; s < longest; ++s) {
        const std::int32_t i = side_order_[s];
        point_[i] = centre[i] - offset;
        if (evaluate(point_, side_values_[2 * i]) == Step::stop) return Step::stop;
        point_[i] = centre[i] + offset;
        if (evaluate(point_, side_values_[2 * i + 1]) == Step::stop) return Step::stop;
        point_[i] = centre[i];
    }
    // Trisect first along the side whose best sample is lowest, so that it keeps the largest rectangles.
    auto best_sample = [&](std::int32_t i) { return std::fmin(side_values_[2 * i], side_values_[2 * i + 1]); };
    for (std::int32_t s = 1; s < longest; ++s) {
        const std::int32_t i = side_order_[s];
        std::int32_t t = s;
        for (; t > 0 && best_sample(side_order_[t - 1]) > best_sample(i); --t) side_order_[t] = side_order_[t - 1];
        side_order_[t] = i;
    }
    for (std::int32_t s = 0; s < longest; ++s) {
        const std::int32_t i = side_order_[s];
        ++levels[i];
        ages_[rectangle] = next_age_++;
        for (int side = 0; side < 2; ++side) {
            point_[i] = centre[i] + (side ? offset : -offset);
            add_rectangle(point_, levels, side_values_[2 * i + side]);
        }
        point_[i] = centre[i];
    }
    size_levels_[rectangle] = static_cast<std::uint8_t>(smallest_level(rectangle));
    return Step::go_on;
}

int DirectL::finish(int status, std::int32_t stopped_by, double *x_best, amb_direct_result &result) {
    for (std::int32_t i = 0; i < dimensions_; ++i) x_best[i] = lower_[i] + best_unit_[i] * (upper_[i] - lower_[i]);
    result.best_value = best_value_;
    result.evaluations = evaluations_;
    result.rectangles = count_;
    result.stopped_by = stopped_by;
    if (status == AMB_OK) error_.clear();
    return status;
}

int DirectL::minimise(const Objective &objective, std::int32_t dimensions, const double *lower, const double *upper,
                      const amb_direct_options &options, double *x_best, amb_direct_result &result) {
    if (!objective.function || !x_best) return error_.fail(AMB_E_INVALID_ARGUMENT, "objective or x_best is NULL");
    if (int status = check_search(dimensions, lower, upper, options); status != AMB_OK) return status;
    objective_ = objective;
    dimensions_ = dimensions;
    lower_ = lower;
    upper_ = upper;
    options_ = options;
    count_ = next_age_ = evaluations_ = 0;
    best_value_ = HUGE_VAL;
    best_rectangle_ = 0;
    bad_value_ = false;
    result = amb_direct_result{};

    for (std::int32_t i = 0; i < dimensions; ++i) point_[i] = best_unit_[i] = 0.5;
    std::uint8_t *first_levels = levels_;
    std::memset(first_levels, 0, static_cast<std::size_t>(dimensions));
    double value = 0.0;
    Step step = evaluate(point_, value);
    if (!bad_value_) add_rectangle(point_, first_levels, value);
    while (step == Step::go_on) {
        ++result.iterations;
        const std::int32_t chosen = choose_rectangles();
        if (chosen == 0) {  // every rectangle is as small as a side can get
            stopped_by_ = AMB_DIRECT_STOPPED_SIDE;
            break;
        }
        for (std::int32_t c = 0; c < chosen && step == Step::go_on; ++c) step = divide(chosen_[c]);
        if (step == Step::go_on && options.min_side > 0.0 && is_small(best_rectangle_)) {
            stopped_by_ = AMB_DIRECT_STOPPED_SIDE;
            break;
        }
    }
    if (bad_value_)
        return finish(error_.fail(AMB_E_INVALID_ARGUMENT, "the objective returned a value that is not finite at evaluation %d",
                                  evaluations_),
                      stopped_by_, x_best, result);
    return finish(stopped_by_ == AMB_DIRECT_STOPPED_CAPACITY ? AMB_E_CAPACITY : AMB_OK, stopped_by_, x_best, result);
}

}  // namespace amb
