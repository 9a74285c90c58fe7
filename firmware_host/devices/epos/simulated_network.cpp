// simulated_network.cpp: stepping simulated time and the simulated nodes.
#include "devices/epos/simulated_network.hpp"

#include <sys/socket.h>

namespace amb::host::epos {

SimulatedNetwork::SimulatedNetwork(can::CanBus node_side, std::vector<SimulatedEpos *> nodes, double step_s)
    : bus_(std::move(node_side)), nodes_(std::move(nodes)), step_s_(step_s), random_(0) {
    for (SimulatedEpos *n : nodes_) n->process(now_s_, outbox_);
}

void SimulatedNetwork::set_frame_loss(double probability, std::uint32_t seed) {
    loss_ = probability;
    random_.seed(seed);
}

bool SimulatedNetwork::lost() {
    return loss_ > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(random_) < loss_;
}

SimulatedEpos *SimulatedNetwork::node(int node_id) {
    for (SimulatedEpos *n : nodes_)
        if (n->node() == node_id) return n;
    return nullptr;
}

bool SimulatedNetwork::step() {
    bool wrote = false;
    can::CanFrame frame;
    for (;;) {
        const can::ReadResult r = bus_.read(frame);
        if (r == can::ReadResult::empty || r == can::ReadResult::closed || r == can::ReadResult::failed) break;
        if (r != can::ReadResult::frame || lost()) continue;
        if (traffic_) frame.time_s = now_s_, traffic_->push_back(frame);
        for (SimulatedEpos *n : nodes_) n->on_frame(frame, now_s_, outbox_);
    }
    for (SimulatedEpos *n : nodes_) n->process(now_s_, outbox_);
    while (outbox_.pop_due(now_s_, frame)) {
        if (lost()) continue;
        if (traffic_) frame.time_s = now_s_, traffic_->push_back(frame);
        wrote = bus_.try_write(frame) || wrote;
    }
    return wrote;
}

void SimulatedNetwork::wait_until(const can::CanBus &master, double until_s) {
    for (;;) {
        step();
        if (master.wait_readable(0.0) || now_s_ >= until_s) return;
        now_s_ = std::min(until_s, now_s_ + step_s_);
    }
}

bool SimulatedNetwork::advance_until(double until_s) {
    for (;;) {
        if (step()) return true;
        if (now_s_ >= until_s) return false;
        now_s_ = std::min(until_s, now_s_ + step_s_);
    }
}

void SimulatedNetwork::run_for(double duration_s) {
    const double end = now_s_ + duration_s;
    while (now_s_ < end) {
        step();
        now_s_ = std::min(end, now_s_ + step_s_);
    }
}

void SimulatedNetwork::send_malformed() {
    const std::uint8_t short_datagram[5] = {0x81, 0x01, 0, 0, 2};
    send(bus_.fd(), short_datagram, sizeof short_datagram, MSG_DONTWAIT);
    std::uint8_t too_long[16] = {0x81, 0x01, 0, 0, 12};  // can_id 0x181, len 12
    send(bus_.fd(), too_long, sizeof too_long, MSG_DONTWAIT);
}

void SimulatedNetwork::send_error_frame(std::uint32_t error_classes, std::uint8_t data1) {
    can::CanFrame error;
    error.error = true;
    error.id = error_classes;
    error.len = 8;
    error.data[1] = data1;
    bus_.try_write(error);
}

}  // namespace amb::host::epos
