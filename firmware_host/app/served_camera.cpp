// served_camera.cpp: poll the camera, serve the bus, again.
#include "served_camera.hpp"

#include <algorithm>

namespace amb::host::app {

Status ServedCamera::grab(Frame &frame, double timeout_s) {
    const double deadline = clock_.now_s() + timeout_s;
    for (;;) {
        if (robot_.halted()) return Status::error(Status::Code::device_error, "the robot halted: " + robot_.halt_reason());
        const bool on_its_way = lockstep_ && lockstep_->frames_sent() > last_index_;
        const Status polled = camera_.grab(frame, on_its_way ? frame_wait_s_ : 0.0);
        if (polled) {
            last_index_ = std::max<std::uint64_t>(last_index_, frame.index);
            return polled;
        }
        if (polled.code() != Status::Code::timeout) return polled;
        if (on_its_way)
            return Status::error(Status::Code::device_error, "frame " + std::to_string(lockstep_->frames_sent()) +
                                                                 " was sent but did not arrive within " +
                                                                 std::to_string(frame_wait_s_) + " s");
        const double now = clock_.now_s();
        if (now >= deadline)
            return Status::error(Status::Code::timeout, "no frame from the camera within " + std::to_string(timeout_s) + " s");
        robot_.run_until(std::min(now + slice_s_, deadline));
    }
}

}  // namespace amb::host::app
