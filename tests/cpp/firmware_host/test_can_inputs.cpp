// Bad CAN input files, each refused in one line that says what is wrong: pcapng blocks whose lengths wrap
// or overflow, candump lines with times, identifiers and remote requests candump never writes, and frames
// whose length byte claims more than a frame holds.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "devices/can/candump_log.hpp"
#include "devices/can/pcapng_reader.hpp"
#include "devices/canopen/301/frame_decoder.hpp"

namespace {

using amb::host::Status;
using amb::host::can::CanFrame;

void put32(std::string &bytes, std::uint32_t v) { bytes.append(reinterpret_cast<const char *>(&v), 4); }

// A section header and one SocketCAN interface (little-endian), then the blocks given.
std::string pcapng_with(const std::vector<std::uint32_t> &words) {
    std::string b;
    for (std::uint32_t w : {0x0A0D0D0Au, 28u, 0x1A2B3C4Du, 0x00000001u, 0xFFFFFFFFu, 0xFFFFFFFFu, 28u}) put32(b, w);
    for (std::uint32_t w : {1u, 20u, 227u, 0u, 20u}) put32(b, w);
    for (std::uint32_t w : words) put32(b, w);
    return b;
}

std::string pcapng_error(const std::string &bytes) {
    std::vector<CanFrame> frames;
    const Status s = amb::host::can::parse_pcapng_can(bytes, "bad.pcapng", frames);
    return s ? "" : s.message();
}

std::string candump_error(const std::string &line) {
    CanFrame frame;
    const Status s = amb::host::can::parse_candump_line(line, frame);
    return s ? "" : s.message();
}

TEST(PcapngReader, BlocksWhoseLengthsWrapAreRefused) {
    // A simple packet block of 12 bytes: its packet length (block length - 16) would wrap.
    EXPECT_NE(pcapng_error(pcapng_with({3u, 12u, 12u})).find("simple packet block too short"), std::string::npos);
    // An enhanced packet claiming 0xFFFFFFFF captured bytes: 28 + captured + 4 would overflow.
    const std::string overflow = pcapng_error(pcapng_with({6u, 32u, 0u, 0u, 0u, 0xFFFFFFFFu, 16u, 32u}));
    EXPECT_NE(overflow.find("captured length runs past the block"), std::string::npos) << overflow;
    // A good one still reads.
    std::vector<CanFrame> frames;
    const std::string good = pcapng_with({6u, 48u, 0u, 0u, 1000u, 16u, 16u, 0x81010000u, 0x00000002u, 0x0000BEEFu, 0u, 48u});
    ASSERT_TRUE(amb::host::can::parse_pcapng_can(good, "good.pcapng", frames));
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].len, 2);
}

TEST(CandumpLog, TimesAreSecondsAndAFraction) {
    EXPECT_EQ(candump_error("(1700000000.250000) can0 601#40"), "");
    for (const char *time : {"nan", "inf", "0x1p3", "-1.000000", "1e3", "12", ".5", "1.5.5"}) {
        const std::string e = candump_error(std::string("(") + time + ") can0 601#40");
        EXPECT_NE(e.find("time of seconds.fraction expected"), std::string::npos) << time << ": " << e;
    }
}

TEST(CandumpLog, ATimeBeyondAnyCaptureIsRefusedAndNeverWritten) {
    const std::string e = candump_error("(17000000000000000000.000000) can0 601#40");
    EXPECT_NE(e.find("time out of range"), std::string::npos) << e;
    CanFrame frame = amb::host::can::make_frame(0x601, {0x40});
    frame.time_s = 1.7e19;
    char line[64];
    amb::host::can::format_candump_line(frame, "can0", line, sizeof line);
    EXPECT_EQ(std::string(line), "(0.000000) can0 601#40");
}

TEST(FrameDecoder, ALengthBeyondEightBytesDescribesTheEightAFrameHolds) {
    CanFrame frame = amb::host::can::make_frame(0x181, {1, 2, 3, 4, 5, 6, 7, 8});
    frame.len = 200;
    char text[160];
    amb::host::canopen::describe_frame(frame, text, sizeof text);
    EXPECT_NE(std::string(text).find("data 01 02 03 04 05 06 07 08"), std::string::npos) << text;
}

TEST(CandumpLog, IdentifiersAndRemoteRequestsAreCandumpsOwn) {
    EXPECT_NE(candump_error("(1.000000) can0 FFF#00").find("standard identifier above 0x7FF"), std::string::npos);
    EXPECT_NE(candump_error("(1.000000) can0 FFFFFFFF#00").find("identifier beyond 29 bits"), std::string::npos);
    EXPECT_NE(candump_error("(1.000000) can0 123#R4000").find("remote request"), std::string::npos);
    EXPECT_NE(candump_error("(1.000000) can0 123#R9").find("remote request"), std::string::npos);
    CanFrame frame;
    ASSERT_TRUE(amb::host::can::parse_candump_line("(1.000000) can0 123#R4", frame));
    EXPECT_TRUE(frame.rtr);
    EXPECT_EQ(frame.len, 4);
    char line[96];
    amb::host::can::format_candump_line(frame, "can0", line, sizeof line);
    EXPECT_STREQ(line, "(1.000000) can0 123#R4");
    ASSERT_TRUE(amb::host::can::parse_candump_line("(1.000000) can0 1FFFFFFF#", frame));
    EXPECT_TRUE(frame.extended);
    EXPECT_EQ(frame.id, 0x1FFFFFFFu);
}

TEST(CandumpLog, AnErrorQuotesAShortPartOfALongLine) {
    const std::string e = candump_error("(1.000000) can0 123#" + std::string(16 << 20, 'Z'));
    EXPECT_NE(e.find("data"), std::string::npos);
    EXPECT_LT(e.size(), 200u);
}

TEST(CandumpLog, ALogIsARegularFileWhoseTimesDoNotGoBack) {
    std::vector<CanFrame> frames;
    const Status folder = amb::host::can::read_candump_log(".", frames);
    EXPECT_NE(folder.message().find("not a regular file"), std::string::npos) << folder.message();
    const std::string path = ::testing::TempDir() + "backwards.log";
    std::FILE *f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("(2.000000) can0 080#\n(1.000000) can0 080#\n", f);
    std::fclose(f);
    const Status backwards = amb::host::can::read_candump_log(path, frames);
    EXPECT_NE(backwards.message().find(":2: time goes backwards"), std::string::npos) << backwards.message();
    std::remove(path.c_str());
}

}  // namespace
