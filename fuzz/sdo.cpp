// Fuzz target: the SDO client and server (CiA 301 Sec. 7.2.4) fed frames from the input: the server any
// request, the client any response while it uploads or downloads an object, with time passing between
// frames. Neither may write past a buffer, and a transfer always ends (done, aborted, timed out or
// overflowed) once its responses stop.
#include <cstring>

#include "devices/can/can_bus.hpp"
#include "devices/canopen/301/object_dictionary.hpp"
#include "devices/canopen/301/sdo_client.hpp"
#include "devices/canopen/301/sdo_server.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace amb::host;

constexpr int kNode = 5;

struct Node {
    Node() {
        if (!can::CanBus::socket_pair(client_side, server_side)) amb::fuzz::property_failed("sdo", "no socket pair");
        server.init(od, kNode);
    }
    // A fresh dictionary: a value of each width, a read-only and a write-only entry, and a string.
    void reset() {
        od.clear();
        od.add(0x1000, 0, 4, canopen::Access::read_only, 0x00020192);
        od.add(0x6040, 0, 2, canopen::Access::read_write, 0);
        od.add(0x6060, 0, 1, canopen::Access::write_only, 0);
        std::memcpy(name, "EPOS 24/5 simulated drive", 25);
        od.add_string(0x1008, 0, canopen::Access::read_only, name, 25, sizeof name);
        od.add_string(0x2000, 0, canopen::Access::read_write, domain, 0, sizeof domain);
        server.init(od, kNode);
    }
    void drain() {
        can::CanFrame frame;
        while (server_side.read(frame) == can::ReadResult::frame) {}
        while (client_side.read(frame) == can::ReadResult::frame) {}
    }
    can::CanBus client_side, server_side;
    canopen::ObjectDictionary od;
    canopen::SdoServer server;
    std::uint8_t name[32] = {}, domain[64] = {};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    static Node node;
    node.reset();
    node.drain();
    amb::fuzz::FrameReader reader(data, size);
    // The transfer: which object, which way, and how large a buffer the caller gives.
    static constexpr std::uint16_t kObjects[] = {0x1000, 0x6040, 0x6060, 0x1008, 0x2000, 0x3000};
    const std::uint16_t index = kObjects[reader.byte() % 6];
    const bool upload = reader.byte() & 1;
    const std::size_t capacity = reader.byte() % 65;
    std::uint8_t buffer[64 + 8];
    std::memset(buffer, 0xA5, sizeof buffer);
    canopen::SdoClient client;
    client.init(node.client_side, {kNode, 0.05, 1});
    double now = 0;
    const bool started = upload ? client.start_upload(index, 0, buffer, capacity, now)
                                : client.start_download(index, 0, buffer, capacity, now);
    if (!started) amb::fuzz::property_failed("sdo", "a transfer did not start on an idle channel");
    can::CanFrame frame, response;
    while (reader.next(frame)) {
        now += (reader.byte() % 8) * 0.01;
        // Half the frames go to the server as requests, half to the client as its server's responses.
        if (frame.id & 1) {
            frame.id = 0x600 + kNode;
            if (node.server.on_request(frame, response) && response.len > 8)
                amb::fuzz::property_failed("sdo", "a server response of more than 8 bytes");
        } else {
            frame.id = 0x580 + kNode;
            client.on_frame(frame, now);
        }
        client.process(now);
        node.drain();
    }
    if (client.size() > capacity && upload) amb::fuzz::property_failed("sdo", "an upload past the caller's buffer");
    for (std::size_t i = capacity; i < sizeof buffer; ++i)
        if (buffer[i] != 0xA5) amb::fuzz::property_failed("sdo", "a write past the caller's buffer");
    // With no more responses the transfer ends: every timeout restarts it at most `retries` times.
    for (int step = 0; step < 100 && client.busy(); ++step) {
        now += 0.06;
        client.process(now);
        node.drain();
    }
    if (client.busy()) amb::fuzz::property_failed("sdo", "a transfer without responses never ends");
    return 0;
}
