// recorded_frames.cpp: row by row copies into one block per image kind.
#include "recorded_frames.hpp"

#include <algorithm>
#include <string>

namespace amb::host {

RecordedFrames::RecordedFrames(int width, int height, int capacity)
    : width_(width), height_(height), capacity_(capacity),
      edges_(static_cast<std::size_t>(width) * height * capacity), hue_saturation_(2 * edges_.size()),
      gradient_x_(edges_.size()), gradient_y_(edges_.size()) {}

Status RecordedFrames::record(const amb_box_frame &f) {
    if (f.width != width_ || f.height != height_ || f.stride < f.width)
        return Status::error(Status::Code::invalid_argument, "recorded frames: a frame of " + std::to_string(f.width) + "x" +
                                                                 std::to_string(f.height) + ", the recorder's are " +
                                                                 std::to_string(width_) + "x" + std::to_string(height_));
    if (count_ >= capacity_)
        return Status::error(Status::Code::out_of_limits, "recorded frames: all " + std::to_string(capacity_) + " are in use");
    const std::size_t pixels = static_cast<std::size_t>(width_) * height_, at = pixels * count_;
    for (int y = 0; y < height_; ++y) {
        const std::size_t from = static_cast<std::size_t>(y) * f.stride, to = at + static_cast<std::size_t>(y) * width_;
        std::copy(f.edges + from, f.edges + from + width_, edges_.begin() + to);
        std::copy(f.gradient_x + from, f.gradient_x + from + width_, gradient_x_.begin() + to);
        std::copy(f.gradient_y + from, f.gradient_y + from + width_, gradient_y_.begin() + to);
        std::copy(f.hue_saturation + 2 * from, f.hue_saturation + 2 * (from + width_), hue_saturation_.begin() + 2 * to);
    }
    ++count_;
    return Status::ok();
}

amb_box_frame RecordedFrames::frame(int i) const {
    const std::size_t at = static_cast<std::size_t>(width_) * height_ * i;
    return {edges_.data() + at, gradient_x_.data() + at, gradient_y_.data() + at, hue_saturation_.data() + 2 * at,
            width_, height_, width_};
}

}  // namespace amb::host
