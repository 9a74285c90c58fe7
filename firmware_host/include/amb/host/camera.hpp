// camera.hpp: what every behaviour knows of the head camera (a Kinect through OpenNI2, a fixture, ...).
#pragma once

#include <cstdint>

#include "amb/amb.h"
#include "amb/host/status.hpp"

namespace amb::host {

// One registered depth + colour frame. The pixels belong to the camera and stay valid until the next
// grab; depth is uint16 millimetres (0: no reading), colour RGB888, both width x height, row-major.
struct Frame {
    const std::uint16_t *depth_mm = nullptr;
    const std::uint8_t *rgb = nullptr;
    std::int32_t width = 0, height = 0;
    double time_s = 0.0;        // capture time on the camera's clock
    std::uint64_t index = 0;    // frame counter of the device; a gap means dropped frames
};

class Camera {
public:
    virtual ~Camera() = default;
    virtual amb_intrinsics intrinsics() const = 0;
    // Waits up to timeout_s for the next frame. No allocation per frame.
    virtual Status grab(Frame &frame, double timeout_s) = 0;
    // Frames the device produced that grab() never returned.
    virtual std::uint64_t dropped_frames() const = 0;
};

}  // namespace amb::host
