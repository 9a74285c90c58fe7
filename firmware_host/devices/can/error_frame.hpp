// error_frame.hpp: what a SocketCAN error frame reports (linux/can/error.h): bus-off, controller
// problems (error passive, overflow), missing ACK, protocol violations, restarts.
#pragma once

#include <cstddef>
#include <cstdint>

#include "devices/can/can_frame.hpp"

namespace amb::host::can {

// The error classes the CANopen master asks for: everything that means the bus may not carry frames.
std::uint32_t error_classes_of_interest();

bool is_bus_off(const CanFrame &frame);
// Error passive or bus-off: the controller no longer takes part in the bus normally.
bool is_bus_degraded(const CanFrame &frame);

// One line describing the error frame, e.g. "bus off" or "controller problem: TX error passive", written
// into text (always terminated). Writes nothing else and allocates nothing.
void describe_error_frame(const CanFrame &frame, char *text, std::size_t text_bytes);

}  // namespace amb::host::can
