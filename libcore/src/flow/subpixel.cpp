// subpixel.cpp: sub-pixel position of a SAD minimum from three neighbouring costs (Sec. 4.2.1).
#include "amb/flow/subpixel.hpp"

#include <algorithm>

namespace amb::flow {

float subpixel_offset(amb_flow_subpixel method, float cost_minus, float cost_mid, float cost_plus) {
    float offset = 0.0f;
    if (method == AMB_FLOW_SUBPIXEL_PARABOLA) {
        // The vertex of c(t) = a t^2 + b t + c through (-1, c-), (0, c0), (1, c+): t = (c- - c+) / 2 (c- - 2 c0 + c+).
        const float curvature = cost_minus - 2.0f * cost_mid + cost_plus;
        if (curvature > 0.0f) offset = (cost_minus - cost_plus) / (2.0f * curvature);
    } else if (method == AMB_FLOW_SUBPIXEL_EQUIANGULAR) {
        // A V of slopes -s and +s through the three costs: s is the steeper side, t = (c- - c+) / 2 s.
        const float slope = std::max(cost_minus, cost_plus) - cost_mid;
        if (slope > 0.0f) offset = (cost_minus - cost_plus) / (2.0f * slope);
    }
    return std::clamp(offset, -0.5f, 0.5f);
}

}  // namespace amb::flow
