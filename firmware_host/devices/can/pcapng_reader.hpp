// pcapng_reader.hpp: CAN frames from a pcapng capture of a SocketCAN interface (Wireshark, tcpdump).
//
// Only what a CAN capture needs: section headers of either byte order, interface descriptions (link type
// 227, LINKTYPE_CAN_SOCKETCAN, and the timestamp resolution option), enhanced and simple packet blocks.
// Each packet is a 16-byte struct can_frame whose identifier word is big-endian.
#pragma once

#include <string>
#include <vector>

#include "devices/can/can_frame.hpp"
#include "amb/host/status.hpp"

namespace amb::host::can {

// Reads every CAN frame of the capture in order; time_s is the capture timestamp. Errors name the file,
// the byte offset of the bad block and what is wrong with it.
Status read_pcapng_can(const std::string &path, std::vector<CanFrame> &frames);

// The same from a capture in memory; file names it in messages.
Status parse_pcapng_can(const std::string &bytes, const std::string &file, std::vector<CanFrame> &frames);

}  // namespace amb::host::can
