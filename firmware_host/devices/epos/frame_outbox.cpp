// frame_outbox.cpp: a small time-ordered queue of frames in fixed memory.
#include "devices/epos/frame_outbox.hpp"

namespace amb::host::epos {

bool FrameOutbox::push(const can::CanFrame &frame, double due_s) {
    if (count_ == capacity) return false;
    entries_[count_++] = {frame, due_s};
    return true;
}

bool FrameOutbox::pop_due(double now_s, can::CanFrame &frame) {
    std::size_t best = count_;
    for (std::size_t i = 0; i < count_; ++i)
        if (entries_[i].due_s <= now_s && (best == count_ || entries_[i].due_s < entries_[best].due_s)) best = i;
    if (best == count_) return false;
    frame = entries_[best].frame;
    for (std::size_t i = best + 1; i < count_; ++i) entries_[i - 1] = entries_[i];
    --count_;
    return true;
}

double FrameOutbox::next_due_s() const {
    double next = 1e300;
    for (std::size_t i = 0; i < count_; ++i)
        if (entries_[i].due_s < next) next = entries_[i].due_s;
    return next;
}

}  // namespace amb::host::epos
