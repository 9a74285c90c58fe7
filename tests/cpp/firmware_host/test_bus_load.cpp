// Bit times of frames on the wire: the unstuffed length plus between none and the worst-case stuff bits.
#include <gtest/gtest.h>

#include <random>

#include "devices/can/bus_load.hpp"

namespace {

using amb::host::can::CanFrame;
using amb::host::can::frame_bits_on_wire;

TEST(BusLoad, FramesTakeTheirFieldsPlusStuffBits) {
    std::mt19937 random(3);
    for (int i = 0; i < 2000; ++i) {
        CanFrame f;
        f.id = random() & 0x7FF;
        f.len = random() % 9;
        for (int k = 0; k < f.len; ++k) f.data[k] = random() & 0xFF;
        const int unstuffed = 47 + 8 * f.len;
        const int worst = unstuffed + (34 + 8 * f.len - 1) / 4;
        EXPECT_GE(frame_bits_on_wire(f), unstuffed);
        EXPECT_LE(frame_bits_on_wire(f), worst);
    }
}

TEST(BusLoad, RunsOfEqualBitsAreStuffed) {
    CanFrame zeros;  // identifier 0, eight zero bytes: long runs of dominant bits
    zeros.len = 8;
    CanFrame alternating = zeros;
    alternating.id = 0x555;
    alternating.data.fill(0x55);
    EXPECT_GT(frame_bits_on_wire(zeros), 111 + 10);
    EXPECT_LT(frame_bits_on_wire(alternating), frame_bits_on_wire(zeros));
}

}  // namespace
