// centring_step.cpp: Eq. 4.7 with the joint limits as constraints, by fixing joints at their limits.
#include "centring_step.hpp"

#include <algorithm>
#include <cmath>

namespace amb::host {

namespace {

// The targets the step leads to, each clamped to its limits.
CentringStepResult &with_targets(const CentringStepInput &in, CentringStepResult &out) {
    out.target_rad.resize(out.step_rad.size());
    for (std::size_t j = 0; j < out.step_rad.size(); ++j)
        out.target_rad[j] = std::clamp(in.positions[j] + out.step_rad[j], in.limits[j].lower_rad, in.limits[j].upper_rad);
    return out;
}

}  // namespace

CentringStepResult centring_step(const CentringStepInput &in) {
    const std::size_t n = in.positions.size();
    CentringStepResult out;
    out.step_rad.assign(n, 0.0);
    std::vector<bool> fixed(n, false);
    for (std::size_t attempt = 0; attempt <= n; ++attempt) {
        // The error left for the free joints once the fixed ones have taken their steps.
        double error_u = in.error_u, error_v = in.error_v;
        std::vector<std::size_t> free;
        for (std::size_t j = 0; j < n; ++j) {
            if (!fixed[j]) {
                free.push_back(j);
                continue;
            }
            error_u -= in.jacobian[j] * out.step_rad[j] / in.gain;
            error_v -= in.jacobian[n + j] * out.step_rad[j] / in.gain;
        }
        if (free.empty()) break;
        // Eq. 4.7: delta_theta = k J^+ (x_c - x) with J^+ = J^T (J J^T)^+. J J^T = [a b; b c] is 2x2: its
        // inverse where both directions are moved in, A / trace^2 (the pseudoinverse of rank one) where
        // the free joints only move the hand along one line.
        double a = 0.0, b = 0.0, c = 0.0;
        for (std::size_t j : free) {
            a += in.jacobian[j] * in.jacobian[j];
            b += in.jacobian[j] * in.jacobian[n + j];
            c += in.jacobian[n + j] * in.jacobian[n + j];
        }
        const double trace = a + c, determinant = a * c - b * b;
        double pu = 0.0, pv = 0.0;  // (J J^T)^+ (x_c - x)
        if (determinant > 1e-6 * trace * trace) {
            pu = (c * error_u - b * error_v) / determinant;
            pv = (a * error_v - b * error_u) / determinant;
        } else if (trace > 0.0) {
            pu = (a * error_u + b * error_v) / (trace * trace);
            pv = (b * error_u + c * error_v) / (trace * trace);
        }
        for (std::size_t j : free) out.step_rad[j] = in.gain * (in.jacobian[j] * pu + in.jacobian[n + j] * pv);

        double scale = 1.0;
        for (std::size_t j = 0; j < n; ++j)
            if (std::abs(out.step_rad[j]) > in.max_step_rad) scale = std::min(scale, in.max_step_rad / std::abs(out.step_rad[j]));
        if (scale < 1.0) {
            out.limited = true;
            for (double &s : out.step_rad) s *= scale;
        }
        // Stop the joint that overshoots its limit furthest at the limit, and solve the others again.
        std::size_t worst = n;
        double worst_excess = 0.0;
        for (std::size_t j : free) {
            const double target = in.positions[j] + out.step_rad[j];
            const double excess = std::max(in.limits[j].lower_rad - target, target - in.limits[j].upper_rad);
            if (excess > worst_excess) worst_excess = excess, worst = j;
        }
        if (worst == n) return with_targets(in, out);
        out.limited = true;
        fixed[worst] = true;
        out.step_rad[worst] = std::clamp(in.positions[worst] + out.step_rad[worst], in.limits[worst].lower_rad,
                                         in.limits[worst].upper_rad) - in.positions[worst];
    }
    // Every joint fixed (or a last overshoot): clamp, so that the targets can never leave the limits.
    for (std::size_t j = 0; j < n; ++j)
        out.step_rad[j] = std::clamp(in.positions[j] + out.step_rad[j], in.limits[j].lower_rad, in.limits[j].upper_rad) -
                          in.positions[j];
    return with_targets(in, out);
}

}  // namespace amb::host
