// sync_producer.cpp: SYNC frames at a fixed period.
#include "devices/canopen/301/sync_producer.hpp"

#include <cmath>

#include "devices/canopen/301/cob_id.hpp"

namespace amb::host::canopen {

void SyncProducer::init(can::CanBus &bus, double period_s, double start_s) {
    bus_ = &bus;
    period_s_ = period_s;
    next_s_ = start_s;
    count_ = 0;
}

bool SyncProducer::process(double now_s) {
    if (now_s < next_s_) return false;
    can::CanFrame sync;
    sync.id = cob_sync;
    const bool sent = bus_->try_write(sync);
    if (sent) ++count_;
    // Keep the phase: the next SYNC is the first multiple of the period after now.
    next_s_ += period_s_ * std::floor((now_s - next_s_) / period_s_ + 1.0);
    return sent;
}

}  // namespace amb::host::canopen
