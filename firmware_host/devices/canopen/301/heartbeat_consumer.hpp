// heartbeat_consumer.hpp: the heartbeat consumer (CiA 301 Sec. 7.2.8.3.2.2, object 0x1016): watches
// the heartbeat (0x700 + node) of each node it is given and reports a boot-up message, a state
// change and a heartbeat that is later than its consumer time.
#pragma once

#include <cstdint>

#include "devices/can/can_frame.hpp"
#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/nmt.hpp"

namespace amb::host::canopen {

enum class HeartbeatEvent { none, boot_up, state_changed, lost };

class HeartbeatConsumer {
public:
    // Watches node with the given consumer time (0 stops watching); the clock starts at now_s.
    void watch(int node, double consumer_time_s, double now_s);

    // Handles a heartbeat or boot-up frame; returns what it means (none for other frames).
    HeartbeatEvent on_frame(const can::CanFrame &frame, double now_s, int &node);
    // Reports the first watched node whose heartbeat is overdue (once per loss), or none.
    HeartbeatEvent process(double now_s, int &node);

    NmtState state(int node) const { return nodes_[node].state; }
    double last_heard_s(int node) const { return nodes_[node].last_s; }
    bool is_lost(int node) const { return nodes_[node].lost; }

private:
    struct Node {
        double consumer_time_s = 0.0;   // 0: not watched
        double last_s = 0.0;
        NmtState state = NmtState::unknown;
        bool lost = false;
    };
    Node nodes_[max_node_id + 1];
};

}  // namespace amb::host::canopen
