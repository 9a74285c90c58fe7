// sync_producer.hpp: the SYNC producer (CiA 301 Sec. 7.2.5): an empty frame on 0x080 every period_s
// (0x1006 communication cycle period; 10 ms gives the thesis's 100 Hz position read-back).
#pragma once

#include <cstdint>

#include "devices/can/can_bus.hpp"

namespace amb::host::canopen {

class SyncProducer {
public:
    void init(can::CanBus &bus, double period_s, double start_s);
    // Sends a SYNC when one is due; true when it did. A late call sends one SYNC, not a burst, and keeps
    // the phase of the period.
    bool process(double now_s);
    double next_s() const { return next_s_; }
    double period_s() const { return period_s_; }
    std::uint64_t count() const { return count_; }

private:
    can::CanBus *bus_ = nullptr;
    double period_s_ = 0.01;
    double next_s_ = 0.0;
    std::uint64_t count_ = 0;
};

}  // namespace amb::host::canopen
