// cloud.cpp: Python face of the depth-to-cloud component (Sec. 4.2.3).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "aligned_memory.hpp"
#include "amb/amb.h"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

class PyDepthCloud {
public:
    PyDepthCloud(int max_points, const amb_intrinsics &camera, double min_depth_m, double max_depth_m)
        : config_{max_points, camera, min_depth_m, max_depth_m},
          memory_(checked_bytes(config_)) {
        check(amb_cloud_init(memory_.data(), memory_.size(), &config_, &cloud_), "amb_cloud_init");
    }

    // depth: uint16 (height, width) millimetres; returns the number of points.
    int from_depth(::py::array_t<uint16_t, ::py::array::c_style> depth) {
        if (depth.ndim() != 2) throw ::py::value_error("depth must be a 2-D uint16 array");
        amb_depth_image image{depth.data(), static_cast<int32_t>(depth.shape(1)),
                              static_cast<int32_t>(depth.shape(0)), static_cast<int32_t>(depth.shape(1))};
        int status;
        {
            ::py::gil_scoped_release release;
            status = amb_cloud_from_depth(cloud_, &image);
        }
        check(status, amb_cloud_last_error(cloud_));
        return amb_cloud_size(cloud_);
    }

    // The points of the last frame, (n, 3) float32, a view of the component's memory (no copy).
    ::py::array points(::py::object self) const {
        return ::py::array_t<float>({static_cast<::py::ssize_t>(amb_cloud_size(cloud_)), ::py::ssize_t{3}},
                                    amb_cloud_points(cloud_), self);
    }

    ::py::array pixels(::py::object self) const {
        return ::py::array_t<int32_t>({static_cast<::py::ssize_t>(amb_cloud_size(cloud_))}, amb_cloud_pixels(cloud_),
                                      self);
    }

    std::size_t memory_bytes() const { return memory_.size(); }

private:
    static std::size_t checked_bytes(const amb_cloud_config &config) {
        char why[AMB_ERROR_TEXT_BYTES];
        check(amb_cloud_check_config(&config, why, sizeof why), why);
        return amb_cloud_bytes_required(&config);
    }

    amb_cloud_config config_;
    AlignedMemory memory_;
    amb_cloud *cloud_ = nullptr;
};

}  // namespace

void bind_cloud(::py::module_ &m) {
    ::py::class_<amb_intrinsics>(m, "Intrinsics", "pinhole intrinsics in pixels")
        .def(::py::init([](double fx, double fy, double cx, double cy, int width, int height) {
                 return amb_intrinsics{fx, fy, cx, cy, width, height};
             }),
             ::py::arg("fx"), ::py::arg("fy"), ::py::arg("cx"), ::py::arg("cy"), ::py::arg("width"),
             ::py::arg("height"))
        .def_readwrite("fx", &amb_intrinsics::fx)
        .def_readwrite("fy", &amb_intrinsics::fy)
        .def_readwrite("cx", &amb_intrinsics::cx)
        .def_readwrite("cy", &amb_intrinsics::cy)
        .def_readwrite("width", &amb_intrinsics::width)
        .def_readwrite("height", &amb_intrinsics::height);

    ::py::class_<PyDepthCloud>(m, "DepthCloud", "back-projection of a depth image into a fixed-capacity cloud")
        .def(::py::init<int, const amb_intrinsics &, double, double>(), ::py::arg("max_points"),
             ::py::arg("camera"), ::py::arg("min_depth_m") = 0.4, ::py::arg("max_depth_m") = 4.0)
        .def("from_depth", &PyDepthCloud::from_depth, ::py::arg("depth_mm"))
        .def_property_readonly("points", [](::py::object self) { return self.cast<const PyDepthCloud &>().points(self); })
        .def_property_readonly("pixels", [](::py::object self) { return self.cast<const PyDepthCloud &>().pixels(self); })
        .def_property_readonly("memory_bytes", &PyDepthCloud::memory_bytes);
}

}  // namespace amb::py
