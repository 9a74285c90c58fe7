// lockstep_clock.hpp: the host's clock paced by a simulator in another process (amb-host run --lockstep):
// time moves only when the host waits, and the simulated devices (the EPOS nodes at the far end of the CAN
// socket, the camera of the live OpenNI2 device) move with it.
//
// One request and one reply per wait, over a Unix SOCK_SEQPACKET socket to the simulator:
//   request  float64 until_s                    the host waits until then, or until the bus has a frame
//   reply    float64 now_s, uint64 frames_sent   the simulator's time, and the camera frames sent so far
// The simulator advances its world, its nodes and its camera towards until_s in small steps, stopping
// early once a node has written a frame to the host; the camera frames it renders on the way are sent
// before it replies (live_protocol.hpp). Everything else of the host runs as it does on the robot, where
// the clock is MonotonicClock. When the machine keeps up, that real-time path works against the simulator
// too; lock-step is for when it does not (rendering and tracking slower than the camera's rate).
//
// A simulator that goes away (the socket closes or answers nonsense) cannot move time on: now_s() then
// jumps far ahead, so that every wait of the host times out and its watchdogs halt the robot, and
// error() says why; nothing waits forever.
#pragma once

#include <cstdint>
#include <string>

#include "amb/host/status.hpp"
#include "devices/can/bus_clock.hpp"

namespace amb::host::can {

class LockstepClock : public BusClock {
public:
    // Adopts the connected socket (the clock closes it); asks the simulator for its time once.
    Status open(int fd);
    ~LockstepClock() override;

    double now_s() override { return now_s_; }
    void wait_until(const CanBus &bus, double until_s) override;

    // The camera frames the simulator has sent so far (their indices are 1 .. frames_sent).
    std::uint64_t frames_sent() const { return frames_sent_; }
    const std::string &error() const { return error_; }

private:
    bool exchange(double until_s);

    int fd_ = -1;
    double now_s_ = 0.0;
    std::uint64_t frames_sent_ = 0;
    std::string error_;
};

}  // namespace amb::host::can
