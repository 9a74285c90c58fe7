// The real EPOS capture (shared data): our pcapng reader and decoder on all 149 frames, and our SDO
// client answered by the node's captured responses. The full comparison with Wireshark's dissection
// text is in tests/python/firmware_host/test_canopen_capture.py.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "devices/can/can_bus.hpp"
#include "devices/can/pcapng_reader.hpp"
#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/frame_decoder.hpp"
#include "devices/canopen/301/sdo_client.hpp"

namespace {

using amb::host::can::CanFrame;

std::string capture_path() {
    const char *shared = std::getenv("AMB_SHARED_DATA");
    const std::string root = shared ? shared : std::string(AMB_SOURCE_ROOT) + "/../shared/data";
    return root + "/epos_capture/canopen_ok.pcapng";
}

std::vector<CanFrame> load_capture() {
    std::vector<CanFrame> frames;
    const std::string path = capture_path();
    struct stat info;
    if (stat(path.c_str(), &info) != 0) return frames;
    const amb::host::Status s = amb::host::can::read_pcapng_can(path, frames);
    EXPECT_TRUE(s.is_ok()) << s.message();
    return frames;
}

#define SKIP_WITHOUT_CAPTURE(frames) \
    if ((frames).empty()) GTEST_SKIP() << "the shared capture " << capture_path() << " is absent; set AMB_SHARED_DATA"

TEST(EposCapture, ReadsAll149Frames) {
    const std::vector<CanFrame> frames = load_capture();
    SKIP_WITHOUT_CAPTURE(frames);
    ASSERT_EQ(frames.size(), 149u);
    EXPECT_EQ(frames[0].id, 0x601u);
    EXPECT_EQ(frames[126].id, 0x67Du);  // Wireshark frame 127
    EXPECT_NEAR(frames[129].time_s - frames[0].time_s, 9.537062, 1e-6);  // frame 130's relative time
    for (const CanFrame &f : frames) {
        EXPECT_FALSE(f.extended);
        EXPECT_EQ(f.len, 8);
    }
}

TEST(EposCapture, DecodesTheStatuswordResponse) {
    const std::vector<CanFrame> frames = load_capture();
    SKIP_WITHOUT_CAPTURE(frames);
    const amb::host::canopen::DecodedFrame d = amb::host::canopen::decode_frame(frames[130]);  // frame 131
    EXPECT_EQ(d.kind, amb::host::canopen::FrameKind::sdo_tx);
    EXPECT_STREQ(d.command, "Initiate upload response");
    EXPECT_EQ(d.index, 0x6041);
    EXPECT_EQ(d.sub, 0);
    EXPECT_TRUE(d.expedited);
    EXPECT_EQ(d.data_bytes, 2);
    EXPECT_EQ(d.value, 0x0140u);
    const amb::host::canopen::DecodedFrame fault_reset = amb::host::canopen::decode_frame(frames[137]);  // frame 138
    EXPECT_STREQ(fault_reset.command, "Initiate download request");
    EXPECT_EQ(fault_reset.index, 0x6040);
    EXPECT_EQ(fault_reset.value, 0x0080u);
}

TEST(EposCapture, SdoClientReadsTheStatuswordFromTheCapturedNode) {
    const std::vector<CanFrame> frames = load_capture();
    SKIP_WITHOUT_CAPTURE(frames);
    amb::host::can::CanBus master, node;
    ASSERT_TRUE(amb::host::can::CanBus::socket_pair(master, node).is_ok());
    amb::host::canopen::SdoClient client;
    client.init(master, {1, 0.05, 0});
    std::uint8_t value[4] = {};
    ASSERT_TRUE(client.start_upload(0x6041, 0, value, sizeof value, 0.0));
    // The node side answers with what node 1 answered in the capture: the request must be the one
    // captured (frame 130), the answer is frame 131.
    CanFrame request;
    ASSERT_EQ(node.read(request), amb::host::can::ReadResult::frame);
    EXPECT_EQ(request.id, frames[129].id);
    EXPECT_EQ(request.data, frames[129].data);
    ASSERT_TRUE(node.write(frames[130]).is_ok());
    CanFrame response;
    ASSERT_EQ(master.read(response), amb::host::can::ReadResult::frame);
    EXPECT_TRUE(client.on_frame(response, 0.001));
    ASSERT_EQ(client.result(), amb::host::canopen::SdoResult::done);
    ASSERT_EQ(client.size(), 2u);
    EXPECT_EQ(amb::host::canopen::get_u16(value), 0x0140);
}

}  // namespace
