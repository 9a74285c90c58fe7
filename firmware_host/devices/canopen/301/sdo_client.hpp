// sdo_client.hpp: the client side of one SDO channel (CiA 301 Sec. 7.2.4): expedited and segmented
// upload (read) and download (write) of one object of one node at a time.
//
// A transfer is started, then driven by on_frame() for each frame from the node and process() as time
// passes. The client owns no buffer: an upload writes into the caller's buffer and a download reads from
// the caller's data, both of which must stay valid until the transfer ends. A response later than
// timeout_s aborts the transfer on the bus (abort code 0x05040000) and starts it again from the
// beginning, up to retries times; then the transfer fails with SdoResult::timed_out. An abort from the
// server ends the transfer with SdoResult::aborted and its code. Nothing here allocates.
#pragma once

#include <cstddef>
#include <cstdint>

#include "devices/can/can_bus.hpp"

namespace amb::host::canopen {

enum class SdoResult {
    idle,          // no transfer started yet
    busy,          // in progress
    done,          // finished: an upload's bytes are in the buffer (size())
    aborted,       // the server (or this client, for a protocol error) aborted; see abort_code()
    timed_out,     // no answer within the timeout after every retry
    overflow,      // the upload is larger than the caller's buffer (aborted on the bus)
    send_failed,   // a request could not be written to the bus
};

const char *sdo_result_name(SdoResult result);

struct SdoClientConfig {
    int node = 0;                // the server's node ID, 1..127
    double timeout_s = 0.05;     // per response
    int retries = 2;             // restarts after a timeout, before giving up
};

class SdoClient {
public:
    void init(can::CanBus &bus, const SdoClientConfig &config);

    // Starts reading index:sub into buffer (capacity bytes). Fails (false) when a transfer is busy.
    bool start_upload(std::uint16_t index, std::uint8_t sub, std::uint8_t *buffer, std::size_t capacity, double now_s);
    // Starts writing size bytes of data to index:sub; up to 4 bytes go expedited, more segmented.
    bool start_download(std::uint16_t index, std::uint8_t sub, const std::uint8_t *data, std::size_t size, double now_s);

    // Handles a frame if it is this channel's response (0x580 + node); true when it was.
    bool on_frame(const can::CanFrame &frame, double now_s);
    // Checks the response timeout.
    void process(double now_s);

    SdoResult result() const { return result_; }
    bool busy() const { return result_ == SdoResult::busy; }
    std::uint32_t abort_code() const { return abort_code_; }
    std::size_t size() const { return transferred_; }   // bytes uploaded so far
    std::uint16_t index() const { return index_; }
    std::uint8_t sub() const { return sub_; }
    int node() const { return config_.node; }
    int attempts() const { return attempt_; }
    // The time by which the next response is due (for a caller that sleeps).
    double deadline_s() const { return deadline_s_; }

private:
    enum class Phase { initiate, segments };
    // A transfer each way: the buffer to upload into, or the data to download.
    bool start(bool upload, std::uint16_t index, std::uint8_t sub, std::uint8_t *buffer, std::size_t capacity,
               const std::uint8_t *data, std::size_t size, double now_s);
    void begin(double now_s);
    void send_request(double now_s);
    void finish(SdoResult result);
    void abort_transfer(std::uint32_t code, SdoResult result);
    void on_upload_response(const can::CanFrame &f);
    void on_download_response(const can::CanFrame &f);

    can::CanBus *bus_ = nullptr;
    SdoClientConfig config_;
    bool upload_ = false;
    Phase phase_ = Phase::initiate;
    std::uint16_t index_ = 0;
    std::uint8_t sub_ = 0;
    std::uint8_t *buffer_ = nullptr;
    const std::uint8_t *data_ = nullptr;
    std::size_t capacity_ = 0, size_ = 0, transferred_ = 0;
    bool toggle_ = false;
    SdoResult result_ = SdoResult::idle;
    std::uint32_t abort_code_ = 0;
    int attempt_ = 0;
    double deadline_s_ = 0.0;
    can::CanFrame request_{};
};

}  // namespace amb::host::canopen
