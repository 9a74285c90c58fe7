// emcy.hpp: emergency messages (CiA 301 Sec. 7.2.7): an error code (CiA 301 Table 21, CiA 402 and Maxon
// EPOS codes), the error register (0x1001) and five manufacturer bytes.
#pragma once

#include <cstdint>

#include "devices/can/can_frame.hpp"

namespace amb::host::canopen {

struct Emergency {
    int node = 0;
    std::uint16_t error_code = 0;   // 0x0000: error reset or no error
    std::uint8_t error_register = 0;
    std::uint8_t vendor[5] = {};
};

// Decodes an EMCY frame (0x080 + node, 8 bytes); false for any other frame.
bool decode_emergency(const can::CanFrame &frame, Emergency &emergency);
can::CanFrame emergency_frame(const Emergency &emergency);

// What an error code means, e.g. "following error" for 0x8611; the class of the code (e.g. "current")
// for codes not listed one by one.
const char *emcy_error_text(std::uint16_t error_code);

}  // namespace amb::host::canopen
