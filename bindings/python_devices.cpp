// python_devices.cpp: the calls into Python, each failure a Status naming the call.
#include "python_devices.hpp"

#include <pybind11/stl.h>

#include <vector>

namespace py = pybind11;

namespace amb::py {
namespace {

using host::Status;

// The Python exception as one line: its type and message, without the traceback.
std::string exception_text(const ::py::error_already_set &e) {
    return ::py::str(e.type().attr("__name__")).cast<std::string>() + ": " + ::py::str(e.value()).cast<std::string>();
}

Status python_failure(const char *what, const ::py::error_already_set &e) {
    return Status::error(Status::Code::device_error, std::string(what) + ": " + exception_text(e));
}

}  // namespace

std::size_t PythonRobot::joint_count() const { return impl_.attr("joint_count")().cast<std::size_t>(); }

std::string PythonRobot::joint_name(std::size_t joint) const {
    return impl_.attr("joint_name")(joint).cast<std::string>();
}

Status PythonRobot::command_positions(const double *targets, const double *speeds) {
    const std::size_t n = joint_count();
    try {
        impl_.attr("command_positions")(std::vector<double>(targets, targets + n), std::vector<double>(speeds, speeds + n));
    } catch (const ::py::error_already_set &e) {
        return Status::error(Status::Code::out_of_limits, "command refused: " + exception_text(e));
    }
    return Status::ok();
}

Status PythonRobot::read_positions(double *positions, double *time_s) {
    try {
        const ::py::tuple read = impl_.attr("read_positions")();
        const auto values = read[0].cast<std::vector<double>>();
        std::copy(values.begin(), values.end(), positions);
        *time_s = read[1].cast<double>();
    } catch (const ::py::error_already_set &e) {
        return python_failure("read_positions", e);
    }
    return Status::ok();
}

Status PythonRobot::wait_until_settled(double timeout_s) {
    try {
        if (impl_.attr("wait_until_settled")(timeout_s).cast<bool>()) return Status::ok();
    } catch (const ::py::error_already_set &e) {
        return python_failure("wait_until_settled", e);
    }
    return Status::error(Status::Code::timeout, "the joints did not settle");
}

PythonCamera::PythonCamera(::py::object impl) : impl_(std::move(impl)) {
    const auto k = impl_.attr("intrinsics")().cast<std::tuple<double, double, double, double, int, int>>();
    intrinsics_ = {std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), std::get<4>(k), std::get<5>(k)};
}

Status PythonCamera::grab(host::Frame &frame, double) {
    using Rgb = ::py::array_t<std::uint8_t, ::py::array::c_style | ::py::array::forcecast>;
    using Depth = ::py::array_t<std::uint16_t, ::py::array::c_style | ::py::array::forcecast>;
    const int w = intrinsics_.width, h = intrinsics_.height;
    try {
        const ::py::tuple grabbed = impl_.attr("grab")();
        if (grabbed.size() != 4) return Status::error(Status::Code::device_error, "grab: must return (rgb, depth, time_s, index)");
        rgb_ = grabbed[0].cast<Rgb>();
        if (rgb_.ndim() != 3 || rgb_.shape(0) != h || rgb_.shape(1) != w || rgb_.shape(2) != 3)
            return Status::error(Status::Code::device_error, "grab: rgb must be (height, width, 3) uint8");
        frame.depth_mm = nullptr;
        if (!grabbed[1].is_none()) {
            depth_ = grabbed[1].cast<Depth>();
            if (depth_.ndim() != 2 || depth_.shape(0) != h || depth_.shape(1) != w)
                return Status::error(Status::Code::device_error, "grab: depth must be (height, width) uint16");
            frame.depth_mm = depth_.data();
        }
        frame.rgb = rgb_.data();
        frame.width = w;
        frame.height = h;
        frame.time_s = grabbed[2].cast<double>();
        frame.index = grabbed[3].cast<std::uint64_t>();
    } catch (const ::py::error_already_set &e) {
        return python_failure("grab", e);
    }
    return Status::ok();
}

RobotArgument::RobotArgument(::py::object robot) {
    if (::py::isinstance<host::Robot>(robot)) native_ = robot.cast<host::Robot *>();
    else python_ = std::make_unique<PythonRobot>(std::move(robot));
}

CameraArgument::CameraArgument(::py::object camera) {
    if (::py::isinstance<host::Camera>(camera)) native_ = camera.cast<host::Camera *>();
    else python_ = std::make_unique<PythonCamera>(std::move(camera));
}

}  // namespace amb::py
