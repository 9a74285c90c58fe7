// openni2.cpp: the head camera through OpenNI2 (firmware_host/devices/openni2) as an amb_core.Camera, so that the
// behaviours run from Python see exactly what amb-host would: a Kinect, an .oni recording or a fixture served
// by the project's OpenNI2 driver ("amb-fixture:<folder>", run under with_fixture_driver.sh).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "openni2_camera.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {

void bind_openni2(::py::module_ &m) {
    ::py::class_<host::OpenNI2Camera, host::Camera>(
        m, "OpenNI2Camera",
        "a depth + colour camera through OpenNI2; playback_speed -1 hands out every frame of a recording in turn")
        .def(::py::init([](const std::string &uri, float playback_speed) {
                 host::OpenNI2CameraConfig config;
                 config.uri = uri;
                 config.playback_speed = playback_speed;
                 std::unique_ptr<host::OpenNI2Camera> camera;
                 if (const host::Status status = host::OpenNI2Camera::open(config, camera); !status)
                     raise(host::Status::error(status.code(), "OpenNI2Camera " + uri + ": " + status.message()));
                 return camera;
             }),
             ::py::arg("uri"), ::py::arg("playback_speed") = 1.0f)
        .def_property_readonly("frames_grabbed", &host::OpenNI2Camera::frames_grabbed)
        .def_property_readonly("dropped_frames", &host::OpenNI2Camera::dropped_frames);
}

}  // namespace amb::py
