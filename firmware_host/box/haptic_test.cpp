// haptic_test.cpp: the smoothed effort against the smoothed baseline, zeta_h over it stops the motion.
#include "haptic_test.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace amb::host {

std::vector<double> moving_average(const std::vector<double> &values, int window) {
    std::vector<double> out(values.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        sum += values[i];
        if (i >= static_cast<std::size_t>(window)) sum -= values[i - static_cast<std::size_t>(window)];
        out[i] = sum / static_cast<double>(std::min<std::size_t>(i + 1, static_cast<std::size_t>(window)));
    }
    return out;
}

Status HapticTest::make(const std::vector<double> &baseline_n, const HapticSettings &settings, HapticTest &out) {
    if (baseline_n.empty()) return Status::error(Status::Code::invalid_argument, "haptic test: the baseline profile is empty");
    if (settings.window < 1 || !(settings.zeta_h_n > 0))
        return Status::error(Status::Code::invalid_argument, "haptic test: window must be >= 1 and zeta_h > 0 N");
    for (double f : baseline_n)
        if (!std::isfinite(f) || f < 0)
            return Status::error(Status::Code::invalid_argument, "haptic test: baseline magnitudes must be finite and >= 0");
    out.settings_ = settings;
    out.smoothed_baseline_ = moving_average(baseline_n, settings.window);
    out.window_.assign(static_cast<std::size_t>(settings.window), 0.0);
    out.smoothed_.reserve(2 * baseline_n.size());
    out.begin();
    return Status::ok();
}

void HapticTest::begin() {
    std::fill(window_.begin(), window_.end(), 0.0);
    smoothed_.clear();
    samples_ = 0;
    window_sum_ = worst_excess_n_ = 0.0;
    failed_ = false;
}

bool HapticTest::add(const Eigen::Vector3d &force_n) {
    const double magnitude = force_n.norm();
    const std::size_t slot = samples_ % window_.size();
    window_sum_ += magnitude - window_[slot];
    window_[slot] = magnitude;
    ++samples_;
    const double smoothed = window_sum_ / static_cast<double>(std::min(samples_, window_.size()));
    if (smoothed_.size() < smoothed_.capacity()) smoothed_.push_back(smoothed);
    const double baseline = smoothed_baseline_[std::min(samples_, smoothed_baseline_.size()) - 1];
    worst_excess_n_ = std::max(worst_excess_n_, smoothed - baseline);
    if (smoothed - baseline > settings_.zeta_h_n) failed_ = true;
    return failed_;
}

}  // namespace amb::host
