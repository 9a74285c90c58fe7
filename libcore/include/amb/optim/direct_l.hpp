// direct_l.hpp: DIRECT-L (Gablonsky and Kelley 2001) in fixed memory; see amb/optim.h for the method.
//
// The rectangles live in the unit cube: rectangle r has its centre (max_dimensions doubles), the value
// there, an age (the order in which rectangles were made or last divided, to break ties towards the
// oldest) and, per dimension, how many times it has been trisected along it: a side of level l is 3^-l
// long. Its size is half its longest side, 3^-k / 2 with k its smallest level, so the rectangles fall
// into a few sizes, one per level.
#pragma once

#include <cstdint>

#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"
#include "amb/optim.h"
#include "amb/optim/objective.hpp"

namespace amb {

class DirectL {
public:
    using Config = amb_direct_config;
    // Sides are trisected at most this many times (3^-40 of the box is far below a double's resolution).
    static constexpr std::int32_t kLevels = 40;

    static int check_config(const Config &config, ErrorText &why);
    static void lay_out(MemoryLayout &layout, const Config &config, DirectL *self);
    explicit DirectL(const Config &config) : config_(config) {}

    // See amb_direct_minimise.
    int minimise(const Objective &objective, std::int32_t dimensions, const double *lower, const double *upper,
                 const amb_direct_options &options, double *x_best, amb_direct_result &result);

    const char *last_error() const { return error_.c_str(); }

private:
    enum class Step { go_on, stop };

    int check_search(std::int32_t dimensions, const double *lower, const double *upper,
                     const amb_direct_options &options);
    // Evaluates the objective at the unit-cube point unit, keeping the best; stop when a criterion is met.
    Step evaluate(const double *unit, double &value);
    std::int32_t choose_rectangles();
    Step divide(std::int32_t rectangle);
    std::int32_t smallest_level(std::int32_t rectangle) const;
    bool is_small(std::int32_t rectangle) const;
    void add_rectangle(const double *centre, const std::uint8_t *levels, double value);
    int finish(int status, std::int32_t stopped_by, double *x_best, amb_direct_result &result);

    Config config_;
    ErrorText error_;
    // The rectangles, max_rectangles long.
    double *centres_ = nullptr;        // max_dimensions per rectangle
    double *values_ = nullptr;
    std::int32_t *ages_ = nullptr;
    std::uint8_t *levels_ = nullptr;   // max_dimensions per rectangle
    std::uint8_t *size_levels_ = nullptr;  // the smallest level of each rectangle, which sets its size
    std::int32_t count_ = 0;
    std::int32_t next_age_ = 0;
    // Choosing: the best rectangle of each level, as hull candidates.
    std::int32_t *best_of_level_ = nullptr;  // kLevels
    double *candidate_sizes_ = nullptr;      // kLevels
    double *candidate_values_ = nullptr;     // kLevels
    std::int32_t *candidate_rectangles_ = nullptr;
    std::int32_t *hull_ = nullptr;
    std::int32_t *chosen_ = nullptr;         // kLevels
    // Dividing: the samples along each longest side and their order.
    double *point_ = nullptr;                // max_dimensions
    double *side_values_ = nullptr;          // 2 per dimension
    std::int32_t *side_order_ = nullptr;     // max_dimensions
    // The search under way.
    Objective objective_;
    std::int32_t dimensions_ = 0;
    const double *lower_ = nullptr, *upper_ = nullptr;
    amb_direct_options options_{};
    double *x_scaled_ = nullptr;             // max_dimensions: the point handed to the objective
    double *best_unit_ = nullptr;            // max_dimensions
    double best_value_ = 0.0;
    std::int32_t best_rectangle_ = 0;        // the rectangle whose centre is best_unit_
    std::int32_t evaluations_ = 0;
    std::int32_t stopped_by_ = 0;
    bool bad_value_ = false;
};

}  // namespace amb

// The C handle is the C++ object itself.
struct amb_direct : amb::DirectL {
    using DirectL::DirectL;
};
