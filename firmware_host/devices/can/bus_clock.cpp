// bus_clock.cpp: the monotonic clock and poll() on the bus.
#include "devices/can/bus_clock.hpp"

#include <ctime>

namespace amb::host::can {

double MonotonicClock::now_s() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

void MonotonicClock::wait_until(const CanBus &bus, double until_s) {
    const double wait = until_s - now_s();
    bus.wait_readable(wait > 0 ? wait : 0.0);
}

}  // namespace amb::host::can
