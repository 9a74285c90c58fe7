// bus_load.cpp: exact bit count of a classical CAN frame, stuffing included.
#include "devices/can/bus_load.hpp"

#include <cstdint>

namespace amb::host::can {

namespace {

struct Bits {
    std::uint8_t bit[160];
    int count = 0;
    void add(std::uint32_t value, int width) {
        for (int i = width - 1; i >= 0; --i) bit[count++] = (value >> i) & 1;
    }
};

std::uint16_t crc15(const Bits &b) {
    std::uint16_t crc = 0;
    for (int i = 0; i < b.count; ++i) {
        const bool next = b.bit[i] ^ ((crc >> 14) & 1);
        crc = static_cast<std::uint16_t>((crc << 1) & 0x7FFF);
        if (next) crc ^= 0x4599;
    }
    return crc;
}

}  // namespace

int frame_bits_on_wire(const CanFrame &f) {
    Bits b;
    const int len = f.rtr ? 0 : f.len;
    b.add(0, 1);  // start of frame
    if (f.extended) {
        b.add(f.id >> 18, 11);
        b.add(1, 1), b.add(1, 1);  // SRR, IDE
        b.add(f.id & 0x3FFFF, 18);
        b.add(f.rtr, 1);
        b.add(0, 2);  // r1, r0
    } else {
        b.add(f.id & 0x7FF, 11);
        b.add(f.rtr, 1);
        b.add(0, 1), b.add(0, 1);  // IDE, r0
    }
    b.add(f.len, 4);
    for (int i = 0; i < len; ++i) b.add(f.data[i], 8);
    b.add(crc15(b), 15);
    // Stuffing covers start of frame to the end of the CRC: after five equal bits comes one opposite
    // bit, which itself counts towards the next run.
    int stuffed = 0, run = 0;
    std::uint8_t last = 2;
    for (int i = 0; i < b.count; ++i) {
        if (b.bit[i] == last) ++run;
        else last = b.bit[i], run = 1;
        if (run == 5) {
            ++stuffed;
            last = static_cast<std::uint8_t>(!last);
            run = 1;
        }
    }
    // CRC delimiter, ACK slot and delimiter, 7 bits end of frame, 3 bits intermission.
    return b.count + stuffed + 1 + 2 + 7 + 3;
}

}  // namespace amb::host::can
