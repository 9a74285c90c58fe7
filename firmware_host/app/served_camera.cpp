// served_camera.cpp: poll the camera, serve the bus, again.
#include "served_camera.hpp"

#include <algorithm>

namespace amb::host::app {

Status ServedCamera::grab(Frame &frame, double timeout_s) {
    const double deadline = clock_.now_s() + timeout_s;
    for (;;) {
        if (robot_.halted()) return Status::error(Status::Code::device_error, "the robot halted: " + robot_.halt_reason());
        const Status polled = camera_.grab(frame, 0.0);
        if (polled || polled.code() != Status::Code::timeout) return polled;
        const double now = clock_.now_s();
        if (now >= deadline)
            return Status::error(Status::Code::timeout, "no frame from the camera within " + std::to_string(timeout_s) + " s");
        robot_.run_until(std::min(now + slice_s_, deadline));
    }
}

}  // namespace amb::host::app
