// fixture_stream.hpp: one sensor stream (depth or colour) of the driver's devices (kinect_device.hpp), as
// OpenNI2 sees it.
//
// A stream has the Kinect's video modes at the camera's rate (full and half resolution), reports the
// fields of view of the camera's intrinsics, can mirror, and turns full-resolution pixels into OpenNI2
// frames on the device's sending thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include <Driver/OniDriverAPI.h>

namespace amb::openni2 {

class KinectDevice;

class FixtureStream : public oni::driver::StreamBase {
public:
    FixtureStream(KinectDevice &device, OniSensorType sensor);

    OniStatus start() override;
    void stop() override;
    OniStatus setProperty(int property, const void *data, int size) override;
    OniStatus getProperty(int property, void *data, int *size) override;
    OniBool isPropertySupported(int property) override;
    int getRequiredFrameSize() override;
    OniStatus convertDepthToColorCoordinates(oni::driver::StreamBase *colour, int depth_x, int depth_y,
                                             OniDepthPixel depth_mm, int *colour_x, int *colour_y) override;

    OniSensorType sensor() const { return sensor_; }
    bool started() const { return started_.load(); }

    // Sends one frame made from full-resolution pixels (uint16 mm or RGB888). The sending thread only.
    bool send(const void *pixels, int frame_index, std::uint64_t timestamp_us);

private:
    std::uint16_t guard_pixel(const std::uint16_t *depth_mm, std::size_t pixels);

    KinectDevice &device_;
    const OniSensorType sensor_;
    OniVideoMode mode_;
    std::atomic<bool> mirrored_{false};
    std::atomic<bool> started_{false};
    std::vector<bool> depth_present_;  // guard_pixel's table of the depths in a frame
};

}  // namespace amb::openni2
