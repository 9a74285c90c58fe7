// CanBus over a socketpair (the test transport) and over SocketCAN's vcan0 where the kernel has it; candump logs.
#include <gtest/gtest.h>

#include <linux/can/error.h>
#include <sys/socket.h>

#include <cstdio>
#include <string>

#include "devices/can/can_bus.hpp"
#include "devices/can/candump_log.hpp"
#include "devices/can/error_frame.hpp"

namespace {

using amb::host::can::CanBus;
using amb::host::can::CanFrame;
using amb::host::can::ReadResult;

// The same scenarios over a socketpair and over SocketCAN's vcan0 where the kernel has it (two sockets on
// one interface each see what the other writes).
class CanBusTransports : public ::testing::TestWithParam<const char *> {
protected:
    void SetUp() override {
        if (std::string(GetParam()) == "socketpair") {
            ASSERT_TRUE(CanBus::socket_pair(a, b).is_ok());
            return;
        }
        const amb::host::Status s = CanBus::open_socketcan(GetParam(), a);
        if (s.code() == amb::host::Status::Code::not_found) GTEST_SKIP() << "needs a real CAN socket: " << s.message();
        ASSERT_TRUE(s.is_ok()) << s.message();
        ASSERT_TRUE(CanBus::open_socketcan(GetParam(), b).is_ok());
        EXPECT_TRUE(a.is_socketcan());
    }
    // The next frame b (or a) reads, waiting for it as a real bus needs.
    static ReadResult next(CanBus &bus, CanFrame &got) {
        bus.wait_readable(0.2);
        return bus.read(got);
    }
    CanBus a, b;
};

TEST_P(CanBusTransports, CarryFramesBothWays) {
    CanFrame sent = amb::host::can::make_frame(0x601, {0x40, 0x41, 0x60, 0x00, 0, 0, 0, 0});
    ASSERT_TRUE(a.write(sent).is_ok());
    CanFrame got;
    ASSERT_EQ(next(b, got), ReadResult::frame);
    EXPECT_EQ(got.id, 0x601u);
    EXPECT_EQ(got.len, 8);
    EXPECT_EQ(got.data, sent.data);
    EXPECT_GT(got.time_s, 1e9);  // a wall-clock receive timestamp
    EXPECT_EQ(b.read(got), ReadResult::empty);
    CanFrame extended;
    extended.id = 0x1ABCDEF0, extended.extended = true, extended.rtr = true;
    ASSERT_TRUE(b.write(extended).is_ok());
    ASSERT_EQ(next(a, got), ReadResult::frame);
    EXPECT_TRUE(got.extended);
    EXPECT_TRUE(got.rtr);
    EXPECT_EQ(got.id, 0x1ABCDEF0u);
}

TEST_P(CanBusTransports, FiltersPassOnlyMatchingIdentifiers) {
    const amb::host::can::CanFilter only_node_1[] = {{0x581, 0x7FF}, {0x181, 0x7FF}};
    ASSERT_TRUE(b.set_filters(only_node_1, 2).is_ok());
    for (std::uint32_t id : {0x582u, 0x581u, 0x182u, 0x181u}) ASSERT_TRUE(a.write(amb::host::can::make_frame(id, {1})).is_ok());
    CanFrame got;
    ASSERT_EQ(next(b, got), ReadResult::frame);
    EXPECT_EQ(got.id, 0x581u);
    ASSERT_EQ(next(b, got), ReadResult::frame);
    EXPECT_EQ(got.id, 0x181u);
    EXPECT_EQ(next(b, got), ReadResult::empty);
    const amb::host::can::CanFilter too_many[CanBus::max_filters + 1] = {};
    EXPECT_EQ(b.set_filters(too_many, CanBus::max_filters + 1).code(), amb::host::Status::Code::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(SocketPairAndVcan, CanBusTransports, ::testing::Values("socketpair", "vcan0"),
                         [](const ::testing::TestParamInfo<const char *> &info) { return std::string(info.param); });

TEST(CanBus, ErrorFramesArriveOnlyWhenAskedFor) {
    CanBus a, b;
    ASSERT_TRUE(CanBus::socket_pair(a, b).is_ok());
    CanFrame bus_off;
    bus_off.error = true, bus_off.id = CAN_ERR_BUSOFF, bus_off.len = 8;
    ASSERT_TRUE(a.write(bus_off).is_ok());
    CanFrame got;
    EXPECT_EQ(b.read(got), ReadResult::empty);  // error mask 0 by default
    ASSERT_TRUE(b.set_error_mask(amb::host::can::error_classes_of_interest()).is_ok());
    ASSERT_TRUE(a.write(bus_off).is_ok());
    ASSERT_EQ(b.read(got), ReadResult::frame);
    EXPECT_TRUE(got.error);
    EXPECT_TRUE(amb::host::can::is_bus_off(got));
    char text[80];
    amb::host::can::describe_error_frame(got, text, sizeof text);
    EXPECT_STREQ(text, "bus off");
    CanFrame passive = bus_off;
    passive.id = CAN_ERR_CRTL;
    passive.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
    amb::host::can::describe_error_frame(passive, text, sizeof text);
    EXPECT_STREQ(text, "controller problem: TX error passive");
    EXPECT_TRUE(amb::host::can::is_bus_degraded(passive));
    EXPECT_FALSE(amb::host::can::is_bus_off(passive));
}

TEST(CanBus, MalformedDatagramsAreCountedAndDropped) {
    CanBus a, b;
    ASSERT_TRUE(CanBus::socket_pair(a, b).is_ok());
    const unsigned char short_one[5] = {1, 2, 3, 4, 5};
    ASSERT_EQ(send(a.fd(), short_one, sizeof short_one, 0), 5);
    unsigned char long_length[16] = {0x81, 0x01, 0, 0, 9};
    ASSERT_EQ(send(a.fd(), long_length, sizeof long_length, 0), 16);
    ASSERT_TRUE(a.write(amb::host::can::make_frame(0x181, {7})).is_ok());
    CanFrame got;
    EXPECT_EQ(b.read(got), ReadResult::malformed);
    EXPECT_EQ(b.read(got), ReadResult::malformed);
    ASSERT_EQ(b.read(got), ReadResult::frame);
    EXPECT_EQ(got.data[0], 7);
    EXPECT_EQ(b.malformed_count(), 2u);
}

TEST(CanBus, ClosedPeerIsReported) {
    CanBus a, b;
    ASSERT_TRUE(CanBus::socket_pair(a, b).is_ok());
    a = CanBus();
    CanFrame got;
    EXPECT_EQ(b.read(got), ReadResult::closed);
}

TEST(CandumpLog, FormatsAndParsesEveryKindOfFrame) {
    CanFrame sdo = amb::host::can::make_frame(0x601, {0x40, 0x41, 0x60, 0x00, 0, 0, 0, 0});
    sdo.time_s = 1700000000.25;
    char line[96];
    amb::host::can::format_candump_line(sdo, "can0", line, sizeof line);
    EXPECT_STREQ(line, "(1700000000.250000) can0 601#4041600000000000");
    CanFrame ext;
    ext.extended = true, ext.id = 0x12345, ext.len = 2, ext.data[0] = 0xAB, ext.data[1] = 0xCD;
    amb::host::can::format_candump_line(ext, "can1", line, sizeof line);
    EXPECT_STREQ(line, "(0.000000) can1 00012345#ABCD");
    CanFrame rtr;
    rtr.id = 0x701, rtr.rtr = true;
    amb::host::can::format_candump_line(rtr, "can0", line, sizeof line);
    EXPECT_STREQ(line, "(0.000000) can0 701#R");
    CanFrame error;
    error.error = true, error.id = CAN_ERR_BUSOFF, error.len = 8;
    amb::host::can::format_candump_line(error, "can0", line, sizeof line);
    EXPECT_STREQ(line, "(0.000000) can0 20000040#0000000000000000");
    for (const CanFrame &f : {sdo, ext, rtr, error}) {
        amb::host::can::format_candump_line(f, "can0", line, sizeof line);
        CanFrame back;
        std::string interface;
        ASSERT_TRUE(amb::host::can::parse_candump_line(line, back, &interface).is_ok()) << line;
        EXPECT_EQ(interface, "can0");
        EXPECT_EQ(back.id, f.id) << line;
        EXPECT_EQ(back.extended, f.extended) << line;
        EXPECT_EQ(back.rtr, f.rtr) << line;
        EXPECT_EQ(back.error, f.error) << line;
        EXPECT_EQ(back.len, f.len) << line;
        EXPECT_EQ(back.data, f.data) << line;
        EXPECT_NEAR(back.time_s, f.time_s, 1e-6);
    }
}

TEST(CandumpLog, BadLinesAreRefusedWithTheReason) {
    CanFrame f;
    for (const char *bad : {"601#40", "(1.0) can0 6011#40", "(1.0) can0 601#4", "(1.0) can0 601#ZZ",
                            "(x) can0 601#40", "(1.0) can0 601#000000000000000000"})
        EXPECT_FALSE(amb::host::can::parse_candump_line(bad, f).is_ok()) << bad;
}

TEST(CandumpLog, WriterAndReaderRoundTripAFile) {
    const std::string path = testing::TempDir() + "/amb_candump_test.log";
    std::FILE *file = std::fopen(path.c_str(), "w");
    ASSERT_NE(file, nullptr);
    amb::host::can::CandumpWriter writer(file, "can0");
    for (int i = 0; i < 5; ++i) {
        CanFrame f = amb::host::can::make_frame(0x181 + i, {static_cast<std::uint8_t>(i), 0x55});
        f.time_s = 100.0 + i * 0.01;
        writer.write(f);
    }
    std::fclose(file);
    std::vector<CanFrame> frames;
    ASSERT_TRUE(amb::host::can::read_candump_log(path, frames).is_ok());
    ASSERT_EQ(frames.size(), 5u);
    EXPECT_EQ(frames[4].id, 0x185u);
    EXPECT_EQ(frames[4].data[0], 4);
    EXPECT_NEAR(frames[4].time_s, 100.04, 1e-6);
    std::remove(path.c_str());
}

}  // namespace
