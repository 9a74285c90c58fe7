// simulated_network.hpp: simulated EPOS nodes on the far end of a socketpair bus, in simulated time.
//
// The network is the master's clock: wait_until() advances time in steps of step_s, delivering the
// master's frames to every node, running the nodes, and writing their due frames back, and returns as
// soon as the master has something to read. Faults of the wire itself are injected here: a fraction
// of frames lost in either direction (seeded), malformed datagrams, error frames such as bus-off.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "devices/can/bus_clock.hpp"
#include "devices/can/can_bus.hpp"
#include "devices/epos/frame_outbox.hpp"
#include "devices/epos/simulated_epos.hpp"

namespace amb::host::epos {

class SimulatedNetwork : public can::BusClock {
public:
    // Takes the nodes' end of the bus; nodes stay owned by the caller and must outlive the network.
    SimulatedNetwork(can::CanBus node_side, std::vector<SimulatedEpos *> nodes, double step_s = 0.0005);

    double now_s() override { return now_s_; }
    void wait_until(const can::CanBus &bus, double until_s) override;
    // The same for a master in another process (can/lockstep_clock.hpp): advances towards until_s and
    // returns true as soon as a node has written a frame to the master, false at until_s.
    bool advance_until(double until_s);
    // Runs the network for duration_s without a master waiting (frames to the master queue up).
    void run_for(double duration_s);

    // Each frame is lost with this probability, from the master and to the master (seeded).
    void set_frame_loss(double probability, std::uint32_t seed);
    // Writes datagrams to the master that are not CAN frames (a short one, then an over-long length).
    void send_malformed();
    // Writes a SocketCAN error frame of error_classes (CAN_ERR_*) with data bytes to the master.
    void send_error_frame(std::uint32_t error_classes, std::uint8_t data1 = 0);

    // Every frame that crossed the wire in either direction (after losses), for checks and bus load.
    void record_traffic(std::vector<can::CanFrame> *traffic) { traffic_ = traffic; }
    SimulatedEpos *node(int node_id);
    FrameOutbox &outbox() { return outbox_; }

private:
    bool step();  // true when a frame went to the master
    bool lost();

    can::CanBus bus_;
    std::vector<SimulatedEpos *> nodes_;
    double step_s_;
    double now_s_ = 0.0;
    FrameOutbox outbox_;
    double loss_ = 0.0;
    std::mt19937 random_;
    std::vector<can::CanFrame> *traffic_ = nullptr;
};

}  // namespace amb::host::epos
