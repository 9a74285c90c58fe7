// SDO client against SDO server over the socketpair: expedited and segmented both ways, aborts with
// their meaning, timeouts with retry and abort after the last one.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "devices/can/can_bus.hpp"
#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/object_dictionary.hpp"
#include "devices/canopen/301/sdo_abort.hpp"
#include "devices/canopen/301/sdo_client.hpp"
#include "devices/canopen/301/sdo_server.hpp"

namespace {

using namespace amb::host;
using canopen::SdoResult;

struct Channel {
    Channel() {
        EXPECT_TRUE(can::CanBus::socket_pair(master, node).is_ok());
        od.add(0x1000, 0, 4, canopen::Access::read_only, 0x00020192);
        od.add(0x6040, 0, 2, canopen::Access::read_write, 0);
        od.add(0x6041, 0, 2, canopen::Access::read_only, 0x0140);
        std::memcpy(name, "EPOS 24/5 simulated drive", 25);
        od.add_string(0x1008, 0, canopen::Access::read_only, name, 25, sizeof name);
        od.add_string(0x2000, 0, canopen::Access::read_write, domain, 0, sizeof domain);
        server.init(od, 5);
        client.init(master, {5, 0.05, 2});
    }
    // Runs the exchange: the server answers each request unless drop says otherwise.
    void run(double &now, int drop_first_requests = 0, bool silent = false) {
        for (int step = 0; step < 1000 && client.busy(); ++step) {
            can::CanFrame q, r;
            while (node.read(q) == can::ReadResult::frame) {
                ++requests;
                if (silent || drop_first_requests-- > 0) continue;
                if (server.on_request(q, r)) {
                    ASSERT_TRUE(node.write(r).is_ok());
                }
            }
            while (master.read(r) == can::ReadResult::frame) client.on_frame(r, now);
            client.process(now);
            now += 0.001;
        }
    }
    can::CanBus master, node;
    canopen::ObjectDictionary od;
    canopen::SdoServer server;
    canopen::SdoClient client;
    std::uint8_t name[32] = {};
    std::uint8_t domain[64] = {};
    int requests = 0;
};

TEST(Sdo, ExpeditedUploadAndDownload) {
    Channel c;
    double now = 0;
    std::uint8_t value[4] = {};
    ASSERT_TRUE(c.client.start_upload(0x1000, 0, value, sizeof value, now));
    c.run(now);
    ASSERT_EQ(c.client.result(), SdoResult::done);
    EXPECT_EQ(c.client.size(), 4u);
    EXPECT_EQ(canopen::get_u32(value), 0x00020192u);
    const std::uint8_t fault_reset[2] = {0x80, 0x00};
    ASSERT_TRUE(c.client.start_download(0x6040, 0, fault_reset, 2, now));
    c.run(now);
    ASSERT_EQ(c.client.result(), SdoResult::done);
    EXPECT_EQ(c.od.get(0x6040, 0), 0x0080u);
}

TEST(Sdo, SegmentedUploadAndDownload) {
    Channel c;
    double now = 0;
    std::uint8_t text[64] = {};
    ASSERT_TRUE(c.client.start_upload(0x1008, 0, text, sizeof text, now));
    c.run(now);
    ASSERT_EQ(c.client.result(), SdoResult::done);
    EXPECT_EQ(std::string(reinterpret_cast<char *>(text), c.client.size()), "EPOS 24/5 simulated drive");
    EXPECT_EQ(c.requests, 1 + 4);  // initiate + ceil(25 / 7) segments
    const char payload[] = "twenty bytes of data";
    ASSERT_TRUE(c.client.start_download(0x2000, 0, reinterpret_cast<const std::uint8_t *>(payload), 20, now));
    c.run(now);
    ASSERT_EQ(c.client.result(), SdoResult::done);
    const canopen::OdEntry *domain = c.od.find(0x2000, 0);
    ASSERT_EQ(domain->string_size, 20u);
    EXPECT_EQ(std::memcmp(domain->string, payload, 20), 0);
}

TEST(Sdo, AbortsCarryTheServersCodeAndItsMeaning) {
    Channel c;
    double now = 0;
    std::uint8_t value[4] = {};
    ASSERT_TRUE(c.client.start_upload(0x7777, 0, value, sizeof value, now));
    c.run(now);
    ASSERT_EQ(c.client.result(), SdoResult::aborted);
    EXPECT_EQ(c.client.abort_code(), canopen::sdo_abort_no_object);
    EXPECT_STREQ(canopen::sdo_abort_text(c.client.abort_code()), "object does not exist in the object dictionary");
    const std::uint8_t word[2] = {1, 0};
    ASSERT_TRUE(c.client.start_download(0x6041, 0, word, 2, now));
    c.run(now);
    EXPECT_EQ(c.client.abort_code(), canopen::sdo_abort_read_only);
    ASSERT_TRUE(c.client.start_upload(0x1000, 3, value, sizeof value, now));
    c.run(now);
    EXPECT_EQ(c.client.abort_code(), canopen::sdo_abort_no_subindex);
    const std::uint8_t three[3] = {1, 2, 3};
    ASSERT_TRUE(c.client.start_download(0x6040, 0, three, 3, now));
    c.run(now);
    EXPECT_EQ(c.client.abort_code(), canopen::sdo_abort_length_high);
}

TEST(Sdo, UploadLargerThanTheBufferIsAbortedNotOverrun) {
    Channel c;
    double now = 0;
    std::uint8_t small[8] = {};
    ASSERT_TRUE(c.client.start_upload(0x1008, 0, small, sizeof small, now));
    c.run(now);
    EXPECT_EQ(c.client.result(), SdoResult::overflow);
}

TEST(Sdo, ALostRequestIsRetriedAfterTheTimeout) {
    Channel c;
    double now = 0;
    std::uint8_t value[4] = {};
    ASSERT_TRUE(c.client.start_upload(0x6041, 0, value, sizeof value, now));
    c.run(now, 1);
    ASSERT_EQ(c.client.result(), SdoResult::done);
    EXPECT_EQ(c.client.attempts(), 2);
    EXPECT_EQ(canopen::get_u16(value), 0x0140);
    EXPECT_GE(now, 0.05);
}

TEST(Sdo, NoAnswerEndsInTimeoutAndAnAbortOnTheBus) {
    Channel c;
    double now = 0;
    std::uint8_t value[4] = {};
    ASSERT_TRUE(c.client.start_upload(0x6041, 0, value, sizeof value, now));
    c.run(now, 0, true);
    can::CanFrame last_abort;
    while (c.node.read(last_abort) == can::ReadResult::frame) ++c.requests;
    EXPECT_EQ(last_abort.data[0], 0x80);
    EXPECT_EQ(canopen::get_u32(last_abort.data.data() + 4), canopen::sdo_abort_timeout);
    EXPECT_EQ(c.client.result(), SdoResult::timed_out);
    EXPECT_EQ(c.client.attempts(), 3);  // first try + 2 retries
    EXPECT_NEAR(now, 3 * 0.05, 0.005);
    // Each timed-out attempt was aborted on the bus with 0x05040000: 3 requests + 3 aborts.
    EXPECT_EQ(c.requests, 6);
}

TEST(Sdo, ToggleErrorAbortsTheTransfer) {
    Channel c;
    double now = 0;
    std::uint8_t text[64];
    ASSERT_TRUE(c.client.start_upload(0x1008, 0, text, sizeof text, now));
    can::CanFrame q, r;
    ASSERT_EQ(c.node.read(q), can::ReadResult::frame);
    ASSERT_TRUE(c.server.on_request(q, r));
    ASSERT_TRUE(c.node.write(r).is_ok());
    ASSERT_EQ(c.master.read(r), can::ReadResult::frame);
    c.client.on_frame(r, now);
    ASSERT_EQ(c.node.read(q), can::ReadResult::frame);  // first segment request, toggle 0
    ASSERT_TRUE(c.server.on_request(q, r));
    r.data[0] ^= 0x10;  // a segment with the wrong toggle bit
    c.client.on_frame(r, now);
    EXPECT_EQ(c.client.result(), SdoResult::aborted);
    EXPECT_EQ(c.client.abort_code(), canopen::sdo_abort_toggle);
}

}  // namespace
