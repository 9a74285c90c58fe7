// recorded_frames.hpp: the frames of one hinge test, copied into storage made once, for the search of
// Eq. 6.15 which tracks them again with every hinge it tries.
#pragma once

#include <cstdint>
#include <vector>

#include "amb/amb.h"
#include "amb/host/status.hpp"

namespace amb::host {

class RecordedFrames {
public:
    RecordedFrames(int width, int height, int capacity);

    void clear() { count_ = 0; }
    // Copies a frame of the recorder's size; a frame beyond the capacity is refused.
    Status record(const amb_box_frame &frame);
    int count() const { return count_; }
    int capacity() const { return capacity_; }
    amb_box_frame frame(int i) const;

private:
    int width_, height_, capacity_;
    int count_ = 0;
    std::vector<std::uint8_t> edges_, hue_saturation_;
    std::vector<std::int16_t> gradient_x_, gradient_y_;
};

}  // namespace amb::host
