// live_device.cpp: connect, hello, then frames until the simulator closes the socket.
#include "live_device.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "../live_protocol.hpp"

namespace amb::openni2 {
namespace {

template <typename T>
T take(const std::uint8_t *&at) {
    T value;
    std::memcpy(&value, at, sizeof value);
    at += sizeof value;
    return value;
}

}  // namespace

bool read_exactly(int fd, void *buffer, std::size_t bytes, std::string &why) {
    auto *at = static_cast<std::uint8_t *>(buffer);
    while (bytes > 0) {
        const ssize_t n = ::read(fd, at, bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return why = std::string("cannot read from the simulator: ") + std::strerror(errno), false;
        if (n == 0) return why = "the simulator closed the camera", false;
        at += n;
        bytes -= std::size_t(n);
    }
    return true;
}

LiveDevice *LiveDevice::open(const std::string &socket_path, StateListener on_state, std::string &why) {
    sockaddr_un address{};
    if (socket_path.empty() || socket_path.size() >= sizeof address.sun_path)
        return why = "the socket path is empty or longer than " + std::to_string(sizeof address.sun_path - 1), nullptr;
    address.sun_family = AF_UNIX;
    std::memcpy(address.sun_path, socket_path.c_str(), socket_path.size());
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return why = std::string("socket: ") + std::strerror(errno), nullptr;
    if (::connect(fd, reinterpret_cast<const sockaddr *>(&address), sizeof address) != 0) {
        why = socket_path + ": cannot connect: " + std::strerror(errno);
        ::close(fd);
        return nullptr;
    }
    std::uint8_t hello[kLiveHelloBytes];
    if (!read_exactly(fd, hello, sizeof hello, why) || std::memcmp(hello, kLiveHello, sizeof kLiveHello) != 0) {
        if (why.empty()) why = socket_path + ": the simulator's hello is not " + std::string(kLiveHello, 8);
        ::close(fd);
        return nullptr;
    }
    const std::uint8_t *at = hello + sizeof kLiveHello;
    FixtureCamera camera;
    camera.width = take<std::int32_t>(at);
    camera.height = take<std::int32_t>(at);
    camera.fx = take<double>(at);
    camera.fy = take<double>(at);
    camera.cx = take<double>(at);
    camera.cy = take<double>(at);
    camera.rate_hz = take<double>(at);
    if (camera.width < 2 || camera.height < 2 || camera.width > 4096 || camera.height > 4096 || !(camera.fx > 0) ||
        !(camera.fy > 0) || !(camera.rate_hz > 0) || camera.rate_hz > 1000) {
        why = socket_path + ": the simulator's camera is not a plausible one";
        ::close(fd);
        return nullptr;
    }
    return new LiveDevice(fd, camera, std::move(on_state));
}

LiveDevice::LiveDevice(int fd, const FixtureCamera &camera, StateListener on_state)
    : KinectDevice(camera), fd_(fd), on_state_(std::move(on_state)) {
    const std::size_t pixels = std::size_t(camera.width) * camera.height;
    header_.resize(kLiveFrameHeaderBytes);
    depth_mm_.resize(pixels + 1);  // the guard pixel of FixtureStream::send follows the image
    rgb_.resize(3 * pixels);
    thread_ = std::thread([this] { receive(); });
}

LiveDevice::~LiveDevice() {
    quit_ = true;
    ::shutdown(fd_, SHUT_RDWR);  // ends a read in progress
    thread_.join();
    ::close(fd_);
}

void LiveDevice::receive() {
    const FixtureCamera &k = camera();
    const std::size_t pixels = std::size_t(k.width) * k.height;
    std::string why;
    while (!quit_) {
        if (!read_exactly(fd_, header_.data(), header_.size(), why) ||
            !read_exactly(fd_, depth_mm_.data(), 2 * pixels, why) || !read_exactly(fd_, rgb_.data(), rgb_.size(), why))
            return quit_ ? void() : fail(why);
        if (std::memcmp(header_.data(), kLiveFrame, sizeof kLiveFrame) != 0)
            return fail("the simulator sent something that is not a frame");
        const std::uint8_t *at = header_.data() + sizeof kLiveFrame;
        const std::uint32_t index = take<std::uint32_t>(at);
        const std::uint64_t time_us = take<std::uint64_t>(at);
        for (std::size_t i = 0; i < pixels; ++i)
            if (depth_mm_[i] >= kFixtureMaxDepthMm) {
                char text[96];
                std::snprintf(text, sizeof text, "frame %u: %u mm, beyond the Kinect's %d mm", index,
                              unsigned(depth_mm_[i]), kFixtureMaxDepthMm);
                return fail(text);
            }
        send(depth_mm_.data(), rgb_.data(), int(index), time_us);
    }
}

void LiveDevice::fail(const std::string &why) {
    {
        std::lock_guard<std::mutex> lock(error_mutex_);
        std::snprintf(stream_error_, sizeof stream_error_, "%s", why.c_str());
    }
    on_state_(ONI_DEVICE_STATE_ERROR);
}

OniStatus LiveDevice::setProperty(int property, const void *data, int size) {
    if (property == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION) return set_registration(data, size);
    return isPropertySupported(property) ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_NOT_IMPLEMENTED;
}

OniStatus LiveDevice::getProperty(int property, void *data, int *size) {
    if (property == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION) return put(data, size, ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR);
    if (property != kFixturePropertyStreamError) return ONI_STATUS_NOT_IMPLEMENTED;
    if (*size < int(sizeof stream_error_)) return ONI_STATUS_BAD_PARAMETER;
    std::lock_guard<std::mutex> lock(error_mutex_);
    std::memcpy(data, stream_error_, sizeof stream_error_);
    *size = int(sizeof stream_error_);
    return ONI_STATUS_OK;
}

OniBool LiveDevice::isPropertySupported(int property) {
    return property == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION || property == kFixturePropertyStreamError;
}

}  // namespace amb::openni2
