// openni2_camera.hpp: the head camera through OpenNI2: a Kinect, an .oni recording of one, or a fixture
// served by the project's OpenNI2 driver ("amb-fixture:<folder>", see README.md).
//
// open() starts depth (DEPTH_1_MM) and colour (RGB888) in the configured mode, registers depth to colour,
// switches mirroring off and asks the device to synchronise the two streams. grab() pairs a depth and a
// colour frame taken within half a frame period of each other and copies both into buffers allocated by
// open(), so grabbing allocates nothing of its own (OpenNI2 2.2 itself allocates a little per frame on
// release, inside its frame pool). The intrinsics follow from the colour stream's fields of view with the
// principal point at the image centre, as OpenNI2 describes a camera.
//
// Errors: no device, a mode the device lacks, a failed stream start: open() says which; grab() reports a
// read timeout (Status::timeout), the end of a recording or fixture (Status::not_found), an error state or a
// disconnect of the device (Status::device_error), naming the last frame it returned.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <OpenNI.h>

#include "amb/host/camera.hpp"

namespace amb::host {

struct OpenNI2CameraConfig {
    std::string uri;  // empty: the first device OpenNI2 finds; "x.oni": a recording; "amb-fixture:<folder>"
    std::int32_t width = 640, height = 480, fps = 30;
    // Recordings and fixtures only: 1 plays at the recorded pace (like the live camera), s > 0 at s times
    // it, -1 hands out the next frame whenever grab() waits for one, so no frame is ever dropped.
    float playback_speed = 1.0f;
};

class OpenNI2Camera final : public Camera {
public:
    static Status open(const OpenNI2CameraConfig &config, std::unique_ptr<OpenNI2Camera> &camera);
    ~OpenNI2Camera() override;
    OpenNI2Camera(const OpenNI2Camera &) = delete;
    OpenNI2Camera &operator=(const OpenNI2Camera &) = delete;

    amb_intrinsics intrinsics() const override { return intrinsics_; }
    Status grab(Frame &frame, double timeout_s) override;
    std::uint64_t dropped_frames() const override { return dropped_; }

    std::uint64_t frames_grabbed() const { return grabbed_; }
    // Time spent copying and checking frames after OpenNI2 handed them over, summed over all grabs.
    double copy_seconds() const { return copy_seconds_; }
    bool frame_sync_enabled() const { return frame_sync_; }
    // For openni::Recorder (amb-host record).
    openni::VideoStream &depth_stream() { return depth_; }
    openni::VideoStream &colour_stream() { return colour_; }

private:
    class DeviceEvents;
    OpenNI2Camera() = default;
    Status configure(const OpenNI2CameraConfig &config);
    Status configure_stream(openni::VideoStream &stream, openni::SensorType sensor, openni::PixelFormat format,
                            const char *name);
    Status device_failure() const;
    Status take(openni::VideoFrameRef &ref, openni::PixelFormat format, const char *name) const;
    void copy_pair(Frame &frame);

    OpenNI2CameraConfig config_;
    bool initialized_ = false, frame_sync_ = false;
    openni::Device device_;
    openni::VideoStream depth_, colour_;
    openni::VideoStream *streams_[2] = {&depth_, &colour_};
    openni::VideoFrameRef depth_frame_, colour_frame_;
    std::unique_ptr<DeviceEvents> events_;
    amb_intrinsics intrinsics_{};
    std::vector<std::uint16_t> depth_mm_;
    std::vector<std::uint8_t> rgb_;
    std::uint64_t grabbed_ = 0, dropped_ = 0, last_index_ = 0;
    double copy_seconds_ = 0.0;
};

}  // namespace amb::host
