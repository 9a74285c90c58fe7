// can_bus.cpp: one read/write path over a datagram socket of struct can_frame, SocketCAN or socketpair.
#include "devices/can/can_bus.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

namespace amb::host::can {

namespace {

bool make_non_blocking(int fd) {
    const int flags = fcntl(fd, F_GETFL, 0);
    return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

void request_timestamps(int fd) {
    const int on = 1;
    setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on);
}

double realtime_now() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

}  // namespace

CanBus::~CanBus() { close(); }

CanBus::CanBus(CanBus &&other) noexcept { *this = std::move(other); }

CanBus &CanBus::operator=(CanBus &&other) noexcept {
    if (this != &other) {
        close();
        fd_ = other.fd_;
        socketcan_ = other.socketcan_;
        error_mask_ = other.error_mask_;
        std::memcpy(filters_, other.filters_, sizeof filters_);
        filter_count_ = other.filter_count_;
        last_errno_ = other.last_errno_;
        malformed_ = other.malformed_;
        other.fd_ = -1;
    }
    return *this;
}

void CanBus::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

Status CanBus::open_socketcan(const std::string &interface, CanBus &bus) {
    const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        const int err = errno;
        if (err == EAFNOSUPPORT || err == EPROTONOSUPPORT)
            return Status::error(Status::Code::not_found,
                                 "SocketCAN is not available: this kernel has no AF_CAN (modprobe can-raw?)");
        return Status::error(Status::Code::io_error, std::string("cannot open a CAN socket: ") + std::strerror(err));
    }
    const unsigned index = if_nametoindex(interface.c_str());
    if (index == 0) {
        ::close(fd);
        return Status::error(Status::Code::not_found, "CAN interface '" + interface + "' does not exist");
    }
    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = static_cast<int>(index);
    if (bind(fd, reinterpret_cast<sockaddr *>(&address), sizeof address) != 0 || !make_non_blocking(fd)) {
        const int err = errno;
        ::close(fd);
        return Status::error(Status::Code::io_error, "cannot bind to CAN interface '" + interface + "': " +
                                                         std::strerror(err));
    }
    request_timestamps(fd);
    bus = CanBus(fd, true);
    return bus.set_error_mask(0);
}

CanBus CanBus::adopt_socket(int fd) {
    make_non_blocking(fd);
    request_timestamps(fd);
    return CanBus(fd, false);
}

Status CanBus::socket_pair(CanBus &a, CanBus &b) {
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0)
        return Status::error(Status::Code::io_error, std::string("socketpair failed: ") + std::strerror(errno));
    a = adopt_socket(fds[0]);
    b = adopt_socket(fds[1]);
    return Status::ok();
}

Status CanBus::set_filters(const CanFilter *filters, std::size_t count) {
    if (count > max_filters)
        return Status::error(Status::Code::invalid_argument,
                             "at most " + std::to_string(max_filters) + " CAN filters, got " + std::to_string(count));
    for (std::size_t i = 0; i < count; ++i) filters_[i] = filters[i];
    filter_count_ = count;
    if (socketcan_) {
        can_filter kernel[max_filters];
        for (std::size_t i = 0; i < count; ++i) kernel[i] = {filters[i].id, filters[i].mask};
        if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, count ? kernel : nullptr,
                       static_cast<socklen_t>(count * sizeof(can_filter))) != 0)
            return Status::error(Status::Code::io_error, std::string("CAN_RAW_FILTER: ") + std::strerror(errno));
    }
    return Status::ok();
}

Status CanBus::set_error_mask(std::uint32_t error_classes) {
    error_mask_ = error_classes & CAN_ERR_MASK;
    if (socketcan_ && setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &error_mask_, sizeof error_mask_) != 0)
        return Status::error(Status::Code::io_error, std::string("CAN_RAW_ERR_FILTER: ") + std::strerror(errno));
    return Status::ok();
}

bool CanBus::passes_filters(const CanFrame &frame) const {
    if (frame.error) return (frame.id & error_mask_) != 0;
    if (filter_count_ == 0) return true;
    const std::uint32_t word = id_word(frame);
    for (std::size_t i = 0; i < filter_count_; ++i)
        if ((word & filters_[i].mask) == (filters_[i].id & filters_[i].mask)) return true;
    return false;
}

bool CanBus::try_write(const CanFrame &frame) {
    can_frame raw{};
    raw.can_id = id_word(frame);
    raw.len = frame.len > 8 ? 8 : frame.len;
    std::memcpy(raw.data, frame.data.data(), raw.len);
    const ssize_t sent = send(fd_, &raw, sizeof raw, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (sent == static_cast<ssize_t>(sizeof raw)) return true;
    last_errno_ = sent < 0 ? errno : EMSGSIZE;
    return false;
}

Status CanBus::write(const CanFrame &frame) {
    if (try_write(frame)) return Status::ok();
    return Status::error(Status::Code::device_error,
                         std::string("CAN frame not sent: ") + std::strerror(last_errno_));
}

ReadResult CanBus::read(CanFrame &frame) {
    for (;;) {
        can_frame raw{};
        iovec io{&raw, sizeof raw};
        alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval))];
        msghdr message{};
        message.msg_iov = &io;
        message.msg_iovlen = 1;
        message.msg_control = control;
        message.msg_controllen = sizeof control;
        const ssize_t got = recvmsg(fd_, &message, MSG_DONTWAIT);
        if (got < 0) {
            last_errno_ = errno;
            if (errno == EAGAIN || errno == EWOULDBLOCK) return ReadResult::empty;
            if (errno == EINTR) continue;
            if (errno == ENETDOWN || errno == ECONNRESET) return ReadResult::closed;
            return ReadResult::failed;
        }
        if (got == 0) return ReadResult::closed;
        if (got != static_cast<ssize_t>(sizeof raw) || (message.msg_flags & MSG_TRUNC) || raw.len > 8) {
            ++malformed_;
            return ReadResult::malformed;
        }
        CanFrame received;
        set_id_word(received, raw.can_id);
        received.len = raw.len;
        std::memcpy(received.data.data(), raw.data, raw.len);
        received.time_s = 0.0;
        for (cmsghdr *c = CMSG_FIRSTHDR(&message); c; c = CMSG_NXTHDR(&message, c))
            if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
                timeval tv;
                std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
                received.time_s = tv.tv_sec + tv.tv_usec * 1e-6;
            }
        if (received.time_s == 0.0) received.time_s = realtime_now();
        if (!passes_filters(received)) continue;
        frame = received;
        return ReadResult::frame;
    }
}

bool CanBus::wait_readable(double timeout_s) const {
    pollfd p{fd_, POLLIN, 0};
    const int timeout_ms = timeout_s <= 0.0 ? 0 : static_cast<int>(std::ceil(timeout_s * 1000.0));
    return poll(&p, 1, timeout_ms) > 0 && (p.revents & (POLLIN | POLLHUP | POLLERR));
}

}  // namespace amb::host::can
