// direct_hull.hpp: which rectangles of DIRECT-L are potentially optimal (Jones et al. 1993, Lemma 2.3,
// with Gablonsky and Kelley's one rectangle per size).
//
// The candidates are the best rectangle of each size, as points (size d, value f) sorted by increasing
// size. Rectangle j is potentially optimal when some rate K > 0 makes it the best of all,
//     f_j - K d_j <= f_i - K d_i for every i,  and  f_j - K d_j <= f_min - epsilon |f_min|,
// which holds exactly for the vertices of the lower right convex hull that pass the epsilon test with K
// the slope to the next larger vertex; the largest rectangle is always taken.
#pragma once

#include <cstdint>

namespace amb {

// sizes and values: count candidates sorted by strictly increasing size. Writes the positions (into the
// candidate arrays) of the potentially optimal ones to chosen (room for count) and returns how many;
// hull is scratch for count positions.
std::int32_t potentially_optimal(const double *sizes, const double *values, std::int32_t count, double best_value,
                                 double epsilon, std::int32_t *hull, std::int32_t *chosen);

}  // namespace amb
