// haptic_test.hpp: is the box bending where the test motion bends it? (Sec. 6.4.4.3, Fig. 6.7)
//
// The arm's effort is the magnitude of the Cartesian force at its end, at 100 Hz and very noisy, smoothed by
// a moving average of `window` samples. A baseline profile, recorded once while the same motion bent a
// known hinge, is smoothed the same way. When the smoothed effort exceeds the baseline at the same sample
// by more than zeta_h, no hinge is there and the motion is stopped before the box is damaged. Samples past
// the baseline's end are compared with its last value.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "amb/host/status.hpp"

namespace amb::host {

struct HapticSettings {
    int window = 50;      // samples of the moving average
    double zeta_h_n = 4.0;
};

class HapticTest {
public:
    // baseline_n: the force magnitudes of the recorded motion over a known hinge, one per sample.
    static Status make(const std::vector<double> &baseline_n, const HapticSettings &settings, HapticTest &out);

    void begin();
    // The next force sample (newtons, the force vector at the arm's end); true once the test has failed.
    bool add(const Eigen::Vector3d &force_n);
    bool failed() const { return failed_; }
    // The largest excess of the smoothed effort over the smoothed baseline so far.
    double worst_excess_n() const { return worst_excess_n_; }
    // The smoothed effort of every sample so far (room for twice the baseline is kept; later ones drop).
    const std::vector<double> &smoothed() const { return smoothed_; }
    const std::vector<double> &smoothed_baseline() const { return smoothed_baseline_; }

private:
    HapticSettings settings_;
    std::vector<double> smoothed_baseline_;
    std::vector<double> window_;  // the last `window` magnitudes, a ring
    std::vector<double> smoothed_;
    std::size_t samples_ = 0;
    double window_sum_ = 0.0;
    double worst_excess_n_ = 0.0;
    bool failed_ = false;
};

// The moving average of `window` samples (fewer at the start), one output per input.
std::vector<double> moving_average(const std::vector<double> &values, int window);

}  // namespace amb::host
