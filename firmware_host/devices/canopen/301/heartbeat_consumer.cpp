// heartbeat_consumer.cpp: heartbeat timing per node.
#include "devices/canopen/301/heartbeat_consumer.hpp"

namespace amb::host::canopen {

void HeartbeatConsumer::watch(int node, double consumer_time_s, double now_s) {
    if (node < 1 || node > max_node_id) return;
    nodes_[node].consumer_time_s = consumer_time_s;
    nodes_[node].last_s = now_s;
    nodes_[node].lost = false;
}

HeartbeatEvent HeartbeatConsumer::on_frame(const can::CanFrame &frame, double now_s, int &node) {
    if (frame.extended || frame.rtr || frame.error || frame.id <= cob_heartbeat ||
        frame.id > cob_heartbeat + max_node_id || frame.len != 1)
        return HeartbeatEvent::none;
    node = static_cast<int>(frame.id - cob_heartbeat);
    Node &n = nodes_[node];
    const NmtState state = static_cast<NmtState>(frame.data[0] & 0x7F);
    const NmtState before = n.state;
    n.last_s = now_s;
    n.lost = false;
    n.state = state;
    if (state == NmtState::boot_up) return HeartbeatEvent::boot_up;
    return state != before ? HeartbeatEvent::state_changed : HeartbeatEvent::none;
}

HeartbeatEvent HeartbeatConsumer::process(double now_s, int &node) {
    for (int i = 1; i <= max_node_id; ++i) {
        Node &n = nodes_[i];
        if (n.consumer_time_s > 0.0 && !n.lost && now_s - n.last_s > n.consumer_time_s) {
            n.lost = true;
            node = i;
            return HeartbeatEvent::lost;
        }
    }
    return HeartbeatEvent::none;
}

}  // namespace amb::host::canopen
