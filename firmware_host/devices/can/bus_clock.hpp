// bus_clock.hpp: the time a CANopen master runs on, and how it waits for the bus.
//
// On the robot the clock is the monotonic clock and waiting is poll() on the bus socket. In tests and
// in the simulated robot the clock is simulated: waiting advances simulated time and runs the
// simulated nodes on the other end of the bus, so a whole move takes microseconds and is exactly
// repeatable.
#pragma once

#include "devices/can/can_bus.hpp"

namespace amb::host::can {

class BusClock {
public:
    virtual ~BusClock() = default;
    virtual double now_s() = 0;
    // Returns when bus has a frame to read or the clock reaches until_s, whichever is first.
    virtual void wait_until(const CanBus &bus, double until_s) = 0;
};

class MonotonicClock : public BusClock {
public:
    double now_s() override;
    void wait_until(const CanBus &bus, double until_s) override;
};

}  // namespace amb::host::can
