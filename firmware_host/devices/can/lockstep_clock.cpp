// lockstep_clock.cpp: one request, one reply, per wait.
#include "devices/can/lockstep_clock.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace amb::host::can {
namespace {

// Far beyond any run: every deadline has passed.
constexpr double kTimeGone = 1e12;

}  // namespace

Status LockstepClock::open(int fd) {
    int type = 0;
    socklen_t length = sizeof type;
    if (::getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &length) != 0 || type != SOCK_SEQPACKET)
        return Status::error(Status::Code::invalid_argument, "the lock-step clock needs an open SOCK_SEQPACKET socket");
    fd_ = fd;
    if (!exchange(0.0)) return Status::error(Status::Code::device_error, "the lock-step clock: " + error_);
    return Status::ok();
}

LockstepClock::~LockstepClock() {
    if (fd_ >= 0) ::close(fd_);
}

void LockstepClock::wait_until(const CanBus &bus, double until_s) {
    if (!error_.empty() || bus.wait_readable(0.0)) return;
    exchange(until_s);
}

bool LockstepClock::exchange(double until_s) {
    const double request = std::max(until_s, now_s_);
    ssize_t n;
    do n = ::send(fd_, &request, sizeof request, MSG_NOSIGNAL);
    while (n < 0 && errno == EINTR);
    if (n != ssize_t(sizeof request)) {
        error_ = std::string("the simulator's clock is gone: ") + (n < 0 ? std::strerror(errno) : "short send");
        now_s_ = kTimeGone;
        return false;
    }
    unsigned char reply[sizeof(double) + sizeof(std::uint64_t)];
    do n = ::recv(fd_, reply, sizeof reply, 0);
    while (n < 0 && errno == EINTR);
    double now = 0.0;
    std::uint64_t frames = 0;
    if (n == ssize_t(sizeof reply)) {
        std::memcpy(&now, reply, sizeof now);
        std::memcpy(&frames, reply + sizeof now, sizeof frames);
    }
    if (n != ssize_t(sizeof reply) || !std::isfinite(now) || now < now_s_ || frames < frames_sent_) {
        error_ = n == 0 ? "the simulator's clock is gone (the socket closed)"
                        : "the simulator's clock answered nonsense (time going back, or not 16 bytes)";
        now_s_ = kTimeGone;
        return false;
    }
    now_s_ = now;
    frames_sent_ = frames;
    return true;
}

}  // namespace amb::host::can
