// bus_load.hpp: how many bit times a frame occupies on the wire (ISO 11898-1): the frame's fields, the
// CRC-15 over them, the stuff bits the controller inserts after five equal bits, and the delimiters,
// ACK, end of frame and intermission that follow.
#pragma once

#include "devices/can/can_frame.hpp"

namespace amb::host::can {

int frame_bits_on_wire(const CanFrame &frame);

}  // namespace amb::host::can
