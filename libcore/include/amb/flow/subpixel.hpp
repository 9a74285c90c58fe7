// subpixel.hpp: refining an integer SAD minimum from its neighbours' costs (Sec. 4.2.1).
#pragma once

#include "amb/flow.h"

namespace amb::flow {

// The offset in [-0.5, 0.5] of the true minimum from the middle of three costs at -1, 0, +1, where
// cost_mid is the least of them; 0 when the three are equal.
float subpixel_offset(amb_flow_subpixel method, float cost_minus, float cost_mid, float cost_plus);

}  // namespace amb::flow
