// python_devices.hpp: a Robot and a Camera that Python implements (the harness's simulated robot), for the
// behaviours and the chain run from Python; a C++ one (amb_core.Robot, amb_core.Camera) passes as it is.
//
// A Python robot has joint_count(), joint_name(j), command_positions(targets, speeds) (raising on a refused
// command), read_positions() -> (positions, time_s) and wait_until_settled(timeout_s) -> bool; a Python
// camera has intrinsics() -> (fx, fy, cx, cy, width, height) and grab() -> (rgb uint8 (h, w, 3), depth uint16
// (h, w) millimetres or None, time_s, index). The behaviours run with the GIL held, since they call back
// into Python on every frame.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "amb/host/camera.hpp"
#include "amb/host/robot.hpp"

namespace amb::py {

class PythonRobot : public host::Robot {
public:
    explicit PythonRobot(pybind11::object impl) : impl_(std::move(impl)) {}
    std::size_t joint_count() const override;
    std::string joint_name(std::size_t joint) const override;
    host::Status command_positions(const double *targets, const double *speeds) override;
    host::Status read_positions(double *positions, double *time_s) override;
    host::Status wait_until_settled(double timeout_s) override;

private:
    pybind11::object impl_;
};

class PythonCamera : public host::Camera {
public:
    explicit PythonCamera(pybind11::object impl);
    amb_intrinsics intrinsics() const override { return intrinsics_; }
    host::Status grab(host::Frame &frame, double timeout_s) override;
    std::uint64_t dropped_frames() const override { return 0; }

private:
    pybind11::object impl_;
    amb_intrinsics intrinsics_{};
    pybind11::array_t<std::uint8_t> rgb_;     // keep the pixels of the latest frame alive
    pybind11::array_t<std::uint16_t> depth_;
};

// The robot a behaviour drives: one built in C++ as it is, any other object through PythonRobot.
class RobotArgument {
public:
    explicit RobotArgument(pybind11::object robot);
    host::Robot &robot() { return native_ ? *native_ : *python_; }

private:
    host::Robot *native_ = nullptr;
    std::unique_ptr<PythonRobot> python_;
};

// The camera a behaviour sees: one built in C++ (an amb_core.Camera such as OpenNI2Camera) as it is, any
// other object through PythonCamera.
class CameraArgument {
public:
    explicit CameraArgument(pybind11::object camera);
    host::Camera &camera() { return native_ ? *native_ : *python_; }

private:
    host::Camera *native_ = nullptr;
    std::unique_ptr<PythonCamera> python_;
};

}  // namespace amb::py
