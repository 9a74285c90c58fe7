// frame_decoder.hpp: what a CAN frame means in CANopen terms, for logs, `amb-host can decode` and the
// check against Wireshark's dissector: the service (by COB-ID, CiA 301 Table 43), the node, and for SDO
// frames the command, object index, sub-index and data bytes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "devices/can/can_frame.hpp"

namespace amb::host::canopen {

enum class FrameKind { nmt, sync, emcy, time, tpdo, rpdo, sdo_rx, sdo_tx, heartbeat, boot_up, lss, error_frame, unknown };

// Wireshark's names: "NMT", "SYNC", "EMCY", "TIME", "PDO1 (tx)", ..., "Default-SDO (rx)" (master to
// node), "Default-SDO (tx)" (node to master), "NMT Error Control", ...
const char *frame_kind_name(FrameKind kind, int pdo_number);

struct DecodedFrame {
    FrameKind kind = FrameKind::unknown;
    int node = 0;              // 0 where the service has none (NMT, SYNC)
    int pdo_number = 0;        // 1..4 for PDOs
    // SDO frames
    const char *command = "";  // "Initiate upload request", "Download segment response", "Abort transfer", ...
    bool has_object = false;   // index and sub are in the frame (initiate and abort)
    std::uint16_t index = 0;
    std::uint8_t sub = 0;
    bool expedited = false;
    bool size_indicated = false;
    int data_bytes = 0;        // meaningful bytes of data[]: an expedited value's size, a segment's size
    std::uint8_t data[7] = {}; // the 4 bytes after the object (initiate/abort) or a segment's 7 bytes
    std::uint32_t value = 0;   // expedited data or abort code, little-endian
};

DecodedFrame decode_frame(const can::CanFrame &frame);

// One line such as "Default-SDO (tx) node 1: Initiate upload response 0x6041:00 expedited 2 bytes 0x0140".
void describe_frame(const can::CanFrame &frame, char *text, std::size_t text_bytes);

}  // namespace amb::host::canopen
