// frame_outbox.hpp: where a simulated node puts the frames it sends, each with the time it is due on
// the bus (a node answers after its processing time; a fault may delay answers further).
#pragma once

#include <cstddef>

#include "devices/can/can_frame.hpp"

namespace amb::host::epos {

class FrameOutbox {
public:
    static constexpr std::size_t capacity = 512;

    // false when full (the frame is lost, as on a real node whose transmit queue overflows).
    bool push(const can::CanFrame &frame, double due_s);
    // Takes the earliest frame due at or before now_s, in the order pushed among equal times.
    bool pop_due(double now_s, can::CanFrame &frame);
    // The time the next frame is due, or a large number when there is none.
    double next_due_s() const;
    std::size_t size() const { return count_; }
    void clear() { count_ = 0; }

private:
    struct Entry {
        can::CanFrame frame;
        double due_s;
    };
    Entry entries_[capacity];
    std::size_t count_ = 0;
};

}  // namespace amb::host::epos
