// direct_hull.cpp: the potentially optimal rectangles of DIRECT-L (Jones et al. 1993, Lemma 2.3).
#include "amb/optim/direct_hull.hpp"

#include <cmath>

namespace amb {
namespace {

// Positive when o -> a -> b turns left (counter-clockwise) in the (size, value) plane.
double turn(const double *sizes, const double *values, std::int32_t o, std::int32_t a, std::int32_t b) {
    return (sizes[a] - sizes[o]) * (values[b] - values[o]) - (values[a] - values[o]) * (sizes[b] - sizes[o]);
}

}  // namespace

std::int32_t potentially_optimal(const double *sizes, const double *values, std::int32_t count, double best_value,
                                 double epsilon, std::int32_t *hull, std::int32_t *chosen) {
    // Andrew's monotone chain, lower half: vertices on a straight stretch of the hull stay on it.
    std::int32_t vertices = 0;
    for (std::int32_t i = 0; i < count; ++i) {
        while (vertices >= 2 && turn(sizes, values, hull[vertices - 2], hull[vertices - 1], i) < 0) --vertices;
        hull[vertices++] = i;
    }
    // Jones et al.: f_j - K d_j <= f_min - epsilon |f_min| for the largest rate K that keeps j on the hull,
    // the slope to the next larger vertex; the largest rectangle is taken whatever its value.
    const double threshold = best_value - epsilon * std::fabs(best_value);
    std::int32_t taken = 0;
    for (std::int32_t v = 0; v < vertices; ++v) {
        const std::int32_t j = hull[v];
        if (v + 1 < vertices) {
            const std::int32_t next = hull[v + 1];
            const double rate = (values[next] - values[j]) / (sizes[next] - sizes[j]);
            if (values[j] - rate * sizes[j] > threshold) continue;
        }
        chosen[taken++] = j;
    }
    return taken;
}

}  // namespace amb
