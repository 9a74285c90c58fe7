// nmt.hpp: network management (CiA 301 Sec. 7.2.8): the master's commands and the states a node
// reports in its heartbeat.
#pragma once

#include <cstdint>

#include "devices/can/can_frame.hpp"

namespace amb::host::canopen {

enum class NmtCommand : std::uint8_t {
    start = 0x01,                 // to operational
    stop = 0x02,                  // to stopped
    enter_pre_operational = 0x80,
    reset_node = 0x81,            // application and communication reset; the node then sends boot-up
    reset_communication = 0x82,   // communication reset only; also followed by boot-up
};

// The state byte of a heartbeat (0x700 + node ID).
enum class NmtState : std::uint8_t {
    boot_up = 0x00,
    stopped = 0x04,
    operational = 0x05,
    pre_operational = 0x7F,
    unknown = 0xFF,   // nothing heard yet
};

const char *nmt_state_name(NmtState state);

// The NMT frame (identifier 0) commanding node (0: every node).
inline can::CanFrame nmt_frame(NmtCommand command, int node) {
    return can::make_frame(0x000, {static_cast<std::uint8_t>(command), static_cast<std::uint8_t>(node)});
}

}  // namespace amb::host::canopen
