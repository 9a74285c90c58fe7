// emcy.cpp: encoding and decoding emergency messages and naming their error codes.
#include "devices/canopen/301/emcy.hpp"

#include "devices/canopen/301/cob_id.hpp"

namespace amb::host::canopen {

bool decode_emergency(const can::CanFrame &frame, Emergency &e) {
    if (frame.extended || frame.rtr || frame.error || frame.len != 8) return false;
    if (frame.id <= cob_emcy || frame.id > cob_emcy + max_node_id) return false;
    e.node = static_cast<int>(frame.id - cob_emcy);
    e.error_code = get_u16(frame.data.data());
    e.error_register = frame.data[2];
    for (int i = 0; i < 5; ++i) e.vendor[i] = frame.data[3 + i];
    return true;
}

can::CanFrame emergency_frame(const Emergency &e) {
    can::CanFrame frame;
    frame.id = cob_emcy + static_cast<std::uint32_t>(e.node);
    frame.len = 8;
    put_u16(frame.data.data(), e.error_code);
    frame.data[2] = e.error_register;
    for (int i = 0; i < 5; ++i) frame.data[3 + i] = e.vendor[i];
    return frame;
}

const char *emcy_error_text(std::uint16_t code) {
    switch (code) {
    case 0x0000: return "error reset or no error";
    case 0x1000: return "generic error";
    case 0x2310: return "overcurrent";
    case 0x3210: return "overvoltage";
    case 0x3220: return "undervoltage";
    case 0x4210: return "excess temperature device";
    case 0x5113: return "supply voltage (+5 V) too low";
    case 0x6100: return "internal software error";
    case 0x6320: return "software parameter error";
    case 0x7320: return "position sensor error";
    case 0x8110: return "CAN overrun (objects lost)";
    case 0x8111: return "CAN in error passive mode";
    case 0x8120: return "CAN error passive";
    case 0x8130: return "life guard or heartbeat error";
    case 0x8140: return "recovered from bus off";
    case 0x8150: return "CAN-ID collision";
    case 0x8210: return "PDO not processed due to length error";
    case 0x8220: return "PDO length exceeded";
    case 0x8611: return "following error";
    case 0xFF01: return "EPOS: hall sensor error";
    case 0xFF02: return "EPOS: index processing error";
    case 0xFF03: return "EPOS: encoder resolution error";
    case 0xFF04: return "EPOS: hall sensor not found";
    case 0xFF06: return "EPOS: negative limit switch error";
    case 0xFF07: return "EPOS: positive limit switch error";
    case 0xFF0B: return "EPOS: system overloaded";
    default: break;
    }
    switch (code >> 12) {
    case 0x1: return "generic error";
    case 0x2: return "current";
    case 0x3: return "voltage";
    case 0x4: return "temperature";
    case 0x5: return "device hardware";
    case 0x6: return "device software";
    case 0x7: return "additional modules";
    case 0x8: return (code >> 8) == 0x81 ? "communication" : (code >> 8) == 0x82 ? "protocol error" : "monitoring";
    case 0x9: return "external error";
    case 0xF: return (code >> 8) == 0xF0 ? "additional functions" : "device specific";
    default: return "unknown error code";
    }
}

}  // namespace amb::host::canopen
