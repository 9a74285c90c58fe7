// can_bus.hpp: a CAN bus as a socket: SocketCAN (raw PF_CAN) or, for tests, one end of a socketpair.
//
// Both kinds carry one struct can_frame (16 bytes) per datagram and share every line of the read and
// write path; only opening differs. A SocketCAN bus is bound to an interface ("can0"), delivers error
// frames chosen with set_error_mask (CAN_RAW_ERR_FILTER) and stamps each received frame (SO_TIMESTAMP).
// A socketpair bus (SOCK_SEQPACKET) is what tests and the simulated EPOS nodes use where the kernel has
// no AF_CAN; its peer may write error frames or malformed datagrams on purpose.
//
// The bus never blocks: read() returns at once and wait_readable() polls with a timeout. No call
// allocates memory after open, so a control cycle can use it freely.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "devices/can/can_frame.hpp"
#include "amb/host/status.hpp"

namespace amb::host::can {

// Accepts a frame when (frame id word & mask) == (id & mask), as SocketCAN's struct can_filter.
struct CanFilter {
    std::uint32_t id = 0;
    std::uint32_t mask = 0;
};

enum class ReadResult {
    frame,       // a frame was read into the argument
    empty,       // nothing to read now
    malformed,   // a datagram that is not a can_frame (wrong size, length > 8) was read and dropped
    closed,      // the peer has gone (socketpair) or the interface is down
    failed,      // another socket error (errno in last_errno())
};

class CanBus {
public:
    static constexpr std::size_t max_filters = 16;

    CanBus() = default;
    ~CanBus();
    CanBus(CanBus &&other) noexcept;
    CanBus &operator=(CanBus &&other) noexcept;
    CanBus(const CanBus &) = delete;
    CanBus &operator=(const CanBus &) = delete;

    // A raw CAN socket bound to interface. Fails with not_found where the kernel has no AF_CAN or the
    // interface does not exist, naming which.
    static Status open_socketcan(const std::string &interface, CanBus &bus);
    // Adopts a connected SOCK_SEQPACKET socket (one end of a socketpair); the bus closes it.
    static CanBus adopt_socket(int fd);
    // Two buses joined to each other, as a bus with two nodes.
    static Status socket_pair(CanBus &a, CanBus &b);

    bool is_open() const { return fd_ >= 0; }
    bool is_socketcan() const { return socketcan_; }
    int fd() const { return fd_; }

    // Only frames matching one of filters are read (an empty list passes everything). Applied by the
    // kernel on SocketCAN and by read() on every kind.
    Status set_filters(const CanFilter *filters, std::size_t count);
    // Error classes (CAN_ERR_* bits) delivered as error frames; 0 (the default) delivers none.
    Status set_error_mask(std::uint32_t error_classes);

    // Writes one frame; fails with device_error when the send queue is full (the frame is not sent).
    Status write(const CanFrame &frame);
    // The same without a Status (no allocation on failure): true when the frame was queued.
    bool try_write(const CanFrame &frame);
    ReadResult read(CanFrame &frame);
    // Waits until a frame can be read or timeout_s passes; true when readable.
    bool wait_readable(double timeout_s) const;

    int last_errno() const { return last_errno_; }
    std::uint64_t malformed_count() const { return malformed_; }

private:
    explicit CanBus(int fd, bool socketcan) : fd_(fd), socketcan_(socketcan) {}
    bool passes_filters(const CanFrame &frame) const;
    void close();

    int fd_ = -1;
    bool socketcan_ = false;
    std::uint32_t error_mask_ = 0;
    CanFilter filters_[max_filters];
    std::size_t filter_count_ = 0;
    int last_errno_ = 0;
    std::uint64_t malformed_ = 0;
};

}  // namespace amb::host::can
