// cloud.cpp: Python face of the depth-to-cloud component and the hand box (Sec. 4.2.3).
#include "cloud.hpp"

#include <pybind11/stl.h>

#include <string>

#include "arrays.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

amb_depth_image depth_view(const ::py::array_t<uint16_t, ::py::array::c_style> &depth) {
    if (depth.ndim() != 2) amb::py::invalid_argument("depth must be a 2-D uint16 array");
    return {depth.data(), static_cast<int32_t>(depth.shape(1)), static_cast<int32_t>(depth.shape(0)),
            static_cast<int32_t>(depth.shape(1))};
}

amb_cloud_box box_in(const DoubleArray &T_cam_box, const DoubleArray &half_size_m) {
    amb_cloud_box box{};
    const auto t = transform_in(T_cam_box, "T_cam_box");
    std::copy(t.begin(), t.end(), box.T_cam_box);
    const auto half = vector_in(half_size_m, 3, "half_size_m");
    std::copy(half.begin(), half.end(), box.half_size_m);
    return box;
}

}  // namespace

PyDepthCloud::PyDepthCloud(const amb_cloud_config &config)
    : cloud_(config, amb_cloud_check_config, amb_cloud_bytes_required, amb_cloud_init, "depth cloud") {}

int PyDepthCloud::from_frame(const ::py::array_t<uint16_t, ::py::array::c_style> &depth, const ::py::object &rgb,
                             const ::py::object &box) {
    const amb_depth_image image = depth_view(depth);
    ::py::array_t<uint8_t, ::py::array::c_style> colour;
    amb_rgb_image colour_view{};
    if (!rgb.is_none()) {
        colour = rgb.cast<::py::array_t<uint8_t, ::py::array::c_style>>();
        if (colour.ndim() != 3 || colour.shape(2) != 3) amb::py::invalid_argument("rgb must be a (height, width, 3) uint8 array");
        colour_view = {colour.data(), static_cast<int32_t>(colour.shape(1)), static_cast<int32_t>(colour.shape(0)),
                       static_cast<int32_t>(3 * colour.shape(1))};
    }
    amb_cloud_box box_value{};
    if (!box.is_none()) box_value = box.cast<amb_cloud_box>();
    int status;
    {
        ::py::gil_scoped_release release;
        status = amb_cloud_from_frame(cloud_.handle, &image, rgb.is_none() ? nullptr : &colour_view,
                                      box.is_none() ? nullptr : &box_value);
    }
    check(status, amb_cloud_last_error(cloud_.handle));
    return amb_cloud_size(cloud_.handle);
}

double PyDepthCloud::depth_quantile(const ::py::array_t<uint16_t, ::py::array::c_style> &depth, const amb_pixel_rect &rect,
                                    double fraction) {
    const amb_depth_image image = depth_view(depth);
    double depth_m = 0;
    check(amb_cloud_depth_quantile(cloud_.handle, &image, &rect, fraction, &depth_m), amb_cloud_last_error(cloud_.handle));
    return depth_m;
}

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

    ::py::class_<amb_pixel_rect>(m, "PixelRect", "a rectangle of pixels, bounds included")
        .def(::py::init([](int u_min, int v_min, int u_max, int v_max) { return amb_pixel_rect{u_min, v_min, u_max, v_max}; }),
             ::py::arg("u_min"), ::py::arg("v_min"), ::py::arg("u_max"), ::py::arg("v_max"))
        .def_readwrite("u_min", &amb_pixel_rect::u_min)
        .def_readwrite("v_min", &amb_pixel_rect::v_min)
        .def_readwrite("u_max", &amb_pixel_rect::u_max)
        .def_readwrite("v_max", &amb_pixel_rect::v_max);

    ::py::class_<amb_cloud_box>(m, "CloudBox", "the 3D box that keeps the hand's points (Sec. 4.2.3)")
        .def(::py::init(&box_in), ::py::arg("T_cam_box"), ::py::arg("half_size_m"))
        .def_property_readonly("T_cam_box", [](const amb_cloud_box &b) { return transform_out(b.T_cam_box); })
        .def_property_readonly("half_size_m", [](const amb_cloud_box &b) { return vector_out(b.half_size_m, 3); })
        .def("moved", [](const amb_cloud_box &b, const DoubleArray &T_cam_box) { return box_in(T_cam_box, vector_out(b.half_size_m, 3)); },
             ::py::arg("T_cam_box"), "the same box at another pose")
        .def_static("from_rect",
                    [](const amb_intrinsics &camera, const amb_pixel_rect &rect, double near_depth_m) {
                        amb_cloud_box box{};
                        check(amb_cloud_box_from_rect(&camera, &rect, near_depth_m, &box),
                              "box_from_rect: the rect must lie in the image and the depth be > 0");
                        return box;
                    },
                    ::py::arg("camera"), ::py::arg("rect"), ::py::arg("near_depth_m"),
                    "the hand's box from its 2D box: depth extent no larger than the rect's diagonal");

    ::py::class_<PyDepthCloud>(m, "DepthCloud", "a depth frame to a fixed-capacity, organised, oriented cloud")
        .def(::py::init([](int max_points, const amb_intrinsics &camera, double min_depth_m, double max_depth_m,
                           double max_depth_step_m, int erosion_radius_px, int normal_smoothing_px) {
                 return new PyDepthCloud(amb_cloud_config{max_points, camera, min_depth_m, max_depth_m, max_depth_step_m,
                                                          erosion_radius_px, normal_smoothing_px});
             }),
             ::py::arg("max_points"), ::py::arg("camera"), ::py::arg("min_depth_m") = 0.4, ::py::arg("max_depth_m") = 4.0,
             ::py::arg("max_depth_step_m") = 0.0, ::py::arg("erosion_radius_px") = 0, ::py::arg("normal_smoothing_px") = 0)
        .def("from_frame", &PyDepthCloud::from_frame, ::py::arg("depth_mm"), ::py::arg("rgb") = ::py::none(),
             ::py::arg("box") = ::py::none())
        .def("from_depth", [](PyDepthCloud &c, const ::py::array_t<uint16_t, ::py::array::c_style> &depth) {
                 return c.from_frame(depth, ::py::none(), ::py::none());
             }, ::py::arg("depth_mm"))
        .def("depth_quantile", &PyDepthCloud::depth_quantile, ::py::arg("depth_mm"), ::py::arg("rect"), ::py::arg("fraction"))
        .def_property_readonly("points", [](::py::object self) {
            const amb_cloud *c = self.cast<const PyDepthCloud &>().handle();
            return rows_view(amb_cloud_points(c), amb_cloud_size(c), 3, self);
        })
        .def_property_readonly("normals", [](::py::object self) {
            const amb_cloud *c = self.cast<const PyDepthCloud &>().handle();
            return rows_view(amb_cloud_normals(c), amb_cloud_size(c), 3, self);
        })
        .def_property_readonly("colours", [](::py::object self) {
            const amb_cloud *c = self.cast<const PyDepthCloud &>().handle();
            return rows_view(amb_cloud_colours(c), amb_cloud_size(c), 3, self);
        })
        .def_property_readonly("pixels", [](::py::object self) {
            const amb_cloud *c = self.cast<const PyDepthCloud &>().handle();
            return rows_view(amb_cloud_pixels(c), amb_cloud_size(c), 1, self);
        })
        .def_property_readonly("size", [](const PyDepthCloud &c) { return amb_cloud_size(c.handle()); })
        .def_property_readonly("memory_bytes", &PyDepthCloud::memory_bytes);
}

}  // namespace amb::py
