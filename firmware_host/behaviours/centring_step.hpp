// centring_step.hpp: the joint step of Eq. 4.7, delta_theta = k J^+ (x_c - x), kept within the limits.
#pragma once

#include <vector>

#include "config/robot_config.hpp"

namespace amb::host {

struct CentringStepInput {
    std::vector<double> jacobian;     // 2 x n row-major: column j is d(u, v) / d(theta_j), pixels per radian
    double error_u = 0.0, error_v = 0.0;  // x_c - x, pixels
    double gain = 1.0;                // k
    std::vector<double> positions;    // the n joints' angles now
    std::vector<JointRange> limits;   // and their limits
    double max_step_rad = 0.5;        // no joint moves further than this in one step
};

struct CentringStepResult {
    std::vector<double> step_rad;     // delta_theta, n values
    std::vector<double> target_rad;   // positions + step, clamped: within the limits exactly (positions + step
                                      // itself can round one bit past a limit the step was cut to)
    bool limited = false;             // a limit or max_step_rad shortened the step of Eq. 4.7
};

// The minimum-norm step of Eq. 4.7 (Moore-Penrose pseudoinverse). A joint the step would take past a
// limit is stopped at it and the others are solved again for the rest of the error; a step longer than
// max_step_rad for some joint is scaled down as a whole, keeping its direction.
CentringStepResult centring_step(const CentringStepInput &input);

}  // namespace amb::host
