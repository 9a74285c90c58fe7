// live_device.hpp: a live device of the project's OpenNI2 driver, a Kinect whose frames a simulator sends
// over a socket as it renders them (live_protocol.hpp).
//
// A receiving thread reads frame after frame into buffers sized at open and sends each to the streams that
// run (a frame that comes while none runs is dropped, as a camera's is). The simulator closing the socket,
// or sending something that is not a frame, stops the device with ONI_DEVICE_STATE_ERROR and the reason in
// kFixturePropertyStreamError.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../fixture_uri.hpp"
#include "kinect_device.hpp"

namespace amb::openni2 {

class LiveDevice : public KinectDevice {
public:
    using StateListener = std::function<void(OniDeviceState)>;

    // Connects to the simulator's socket and reads its hello; null with why on failure.
    static LiveDevice *open(const std::string &socket_path, StateListener on_state, std::string &why);
    ~LiveDevice() override;

    OniStatus setProperty(int property, const void *data, int size) override;
    OniStatus getProperty(int property, void *data, int *size) override;
    OniBool isPropertySupported(int property) override;
    int frame_count() const override { return -1; }

private:
    LiveDevice(int fd, const FixtureCamera &camera, StateListener on_state);
    void receive();
    void fail(const std::string &why);

    int fd_;
    StateListener on_state_;
    std::vector<std::uint8_t> header_;
    std::vector<std::uint16_t> depth_mm_;
    std::vector<std::uint8_t> rgb_;
    std::mutex error_mutex_;
    char stream_error_[kFixtureErrorBytes] = {};
    std::atomic<bool> quit_{false};
    std::thread thread_;
};

// Reads exactly bytes from fd (false at its end or an error, with why).
bool read_exactly(int fd, void *buffer, std::size_t bytes, std::string &why);

}  // namespace amb::openni2
