// flow.cpp: Python face of the flow module: block flow, wave detection, template tracking (Sec. 4.2.1-4.2.2).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "amb/amb.h"
#include "component.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using GreyArray = ::py::array_t<std::uint8_t, ::py::array::c_style | ::py::array::forcecast>;

amb_grey_image grey_view(const GreyArray &image) {
    if (image.ndim() != 2) amb::py::invalid_argument("a grey image must be a 2-D uint8 array");
    return {image.data(), static_cast<int32_t>(image.shape(1)), static_cast<int32_t>(image.shape(0)),
            static_cast<int32_t>(image.shape(1))};
}

amb_flow_kernel kernel_named(const std::string &name) {
    for (amb_flow_kernel k : {AMB_FLOW_KERNEL_AUTO, AMB_FLOW_KERNEL_SCALAR, AMB_FLOW_KERNEL_SSE2, AMB_FLOW_KERNEL_AVX2,
                              AMB_FLOW_KERNEL_NEON})
        if (name == amb_flow_kernel_name(k)) return k;
    amb::py::invalid_argument("kernel '" + name + "' is not one of auto, scalar, sse2, avx2, neon");
}

amb_flow_subpixel subpixel_named(const std::string &name) {
    if (name == "none") return AMB_FLOW_SUBPIXEL_NONE;
    if (name == "parabola") return AMB_FLOW_SUBPIXEL_PARABOLA;
    if (name == "equiangular") return AMB_FLOW_SUBPIXEL_EQUIANGULAR;
    amb::py::invalid_argument("subpixel '" + name + "' is not one of none, parabola, equiangular");
}

class PyBlockFlow {
public:
    PyBlockFlow(int width, int height, int radius, const std::string &kernel, const std::string &subpixel,
                int still_margin, bool normalise_brightness)
        : flow_(amb_block_flow_config{width, height, radius, kernel_named(kernel), subpixel_named(subpixel), still_margin,
                                      normalise_brightness ? 1 : 0},
                amb_block_flow_check_config, amb_block_flow_bytes_required, amb_block_flow_init, "block flow") {}

    void push(const GreyArray &frame) {
        const amb_grey_image view = grey_view(frame);
        int status;
        {
            ::py::gil_scoped_release release;
            status = amb_block_flow_push(flow_.handle, &view);
        }
        check(status, amb_block_flow_last_error(flow_.handle));
    }

    // (blocks_y, blocks_x) structured array of the latest motions, a view of the component's memory.
    ::py::array motions(::py::object self) const {
        return ::py::array_t<amb_block_motion>(
            {static_cast<::py::ssize_t>(amb_block_flow_blocks_y(flow_.handle)),
             static_cast<::py::ssize_t>(amb_block_flow_blocks_x(flow_.handle))},
            amb_block_flow_motions(flow_.handle), self);
    }

    void restart() { amb_block_flow_restart(flow_.handle); }
    bool has_motion() const { return amb_block_flow_has_motion(flow_.handle); }
    std::string kernel() const { return amb_flow_kernel_name(amb_block_flow_kernel(flow_.handle)); }
    int blocks_x() const { return amb_block_flow_blocks_x(flow_.handle); }
    int blocks_y() const { return amb_block_flow_blocks_y(flow_.handle); }
    const amb_block_flow *handle() const { return flow_.handle; }

private:
    OwnedComponent<amb_block_flow, amb_block_flow_config> flow_;
};

::py::dict component_dict(const amb_wave_component &c) {
    ::py::dict d;
    d["blocks"] = c.blocks;
    d["box"] = ::py::make_tuple(c.box.x, c.box.y, c.box.width, c.box.height);
    d["mean_ncc"] = c.mean_ncc;
    return d;
}

class PyWaveDetector {
public:
    PyWaveDetector(int blocks_x, int blocks_y, int max_frames, int max_delays, double lambda_hand, int block_size_px,
                   int smoothing_frames)
        : wave_(amb_wave_config{blocks_x, blocks_y, block_size_px, max_frames, max_delays, lambda_hand, smoothing_frames},
                amb_wave_check_config, amb_wave_bytes_required, amb_wave_init, "wave detector") {}

    void begin() { amb_wave_begin(wave_.handle); }

    void add_motion(const ::py::array_t<amb_block_motion, ::py::array::c_style> &motions, double time_s) {
        check(amb_wave_add_motion(wave_.handle, motions.data(), static_cast<int32_t>(motions.size()), time_s),
              amb_wave_last_error(wave_.handle));
    }

    // The flow's latest motions, without a copy through Python.
    void add_flow(const PyBlockFlow &flow, double time_s) {
        const int32_t count = flow.blocks_x() * flow.blocks_y();
        check(amb_wave_add_motion(wave_.handle, amb_block_flow_motions(flow.handle()), count, time_s),
              amb_wave_last_error(wave_.handle));
    }

    // {"matched_blocks": n, "components": [{"blocks", "box": (x, y, w, h), "mean_ncc"}, ...]}, largest first.
    ::py::dict detect(double frequency_hz, double start_time_s, double cycles, int delays) {
        const amb_wave_signal signal{frequency_hz, start_time_s, cycles, delays};
        amb_wave_detection detection{};
        int status;
        {
            ::py::gil_scoped_release release;
            status = amb_wave_detect(wave_.handle, &signal, &detection);
        }
        check(status, amb_wave_last_error(wave_.handle));
        ::py::list components;
        for (int32_t i = 0; i < detection.components; ++i) {
            amb_wave_component c{};
            amb_wave_component_at(wave_.handle, i, &c);
            components.append(component_dict(c));
        }
        ::py::dict result;
        result["matched_blocks"] = detection.matched_blocks;
        result["components"] = components;
        return result;
    }

    ::py::tuple ncc_curve(double frequency_hz, double start_time_s, double cycles, int delays, int block) {
        const amb_wave_signal signal{frequency_hz, start_time_s, cycles, delays};
        if (delays < 1) amb::py::invalid_argument("delays must be >= 1");
        const std::vector<::py::ssize_t> shape{delays};
        ::py::array_t<float> x(shape), y(shape);
        check(amb_wave_ncc_curve(wave_.handle, &signal, block, x.mutable_data(), y.mutable_data()),
              amb_wave_last_error(wave_.handle));
        return ::py::make_tuple(x, y);
    }

    template <class T>
    ::py::array grid(const T *data, ::py::object self) const {
        return ::py::array_t<T>({static_cast<::py::ssize_t>(wave_.config.blocks_y), static_cast<::py::ssize_t>(wave_.config.blocks_x)},
                                data, self);
    }
    const amb_wave *handle() const { return wave_.handle; }
    int frames() const { return amb_wave_frames(wave_.handle); }

private:
    OwnedComponent<amb_wave, amb_wave_config> wave_;
};

class PyTemplateTracker {
public:
    PyTemplateTracker(int width, int height, int max_template_pixels, int search_radius, double min_score)
        : tracker_(amb_template_tracker_config{width, height, max_template_pixels, search_radius, min_score},
                   amb_template_tracker_check_config, amb_template_tracker_bytes_required, amb_template_tracker_init, "template tracker") {}

    void set(const GreyArray &image, const std::vector<int> &box, ::py::object mask) {
        if (box.size() != 4) amb::py::invalid_argument("box must be (x, y, width, height)");
        const amb_grey_image view = grey_view(image);
        const amb_pixel_box b{box[0], box[1], box[2], box[3]};
        if (mask.is_none()) {
            check(amb_template_tracker_set(tracker_.handle, &view, b, nullptr, 0), amb_template_tracker_last_error(tracker_.handle));
            return;
        }
        const GreyArray m = mask.cast<GreyArray>();
        if (m.ndim() != 2 || m.shape(0) != box[3] || m.shape(1) != box[2])
            amb::py::invalid_argument("mask must be a (height, width) array of the box");
        check(amb_template_tracker_set(tracker_.handle, &view, b, m.data(), static_cast<int32_t>(m.shape(1))),
              amb_template_tracker_last_error(tracker_.handle));
    }

    // (x, y, score) of the template's top-left corner; CoreError AMB_E_LOST when the target is lost.
    ::py::tuple find(const GreyArray &image, int guess_x, int guess_y) {
        const amb_grey_image view = grey_view(image);
        amb_template_match match{};
        int status;
        {
            ::py::gil_scoped_release release;
            status = amb_template_tracker_find(tracker_.handle, &view, guess_x, guess_y, &match);
        }
        check(status, amb_template_tracker_last_error(tracker_.handle));
        return ::py::make_tuple(match.x, match.y, match.score);
    }

private:
    OwnedComponent<amb_template_tracker, amb_template_tracker_config> tracker_;
};

}  // namespace

void bind_flow(::py::module_ &m) {
    PYBIND11_NUMPY_DTYPE(amb_block_motion, dx, dy, search_dx, search_dy, sad);
    m.def("flow_kernel_available", [](const std::string &name) { return amb_flow_kernel_available(kernel_named(name)) != 0; },
          ::py::arg("kernel"), "whether the block-flow kernel (auto, scalar, sse2, avx2, neon) runs on this CPU");

    m.def("grey_from_rgb", [](::py::array_t<std::uint8_t, ::py::array::c_style | ::py::array::forcecast> rgb) {
        if (rgb.ndim() != 3 || rgb.shape(2) != 3) amb::py::invalid_argument("rgb must be a (height, width, 3) uint8 array");
        const auto height = rgb.shape(0), width = rgb.shape(1);
        ::py::array_t<std::uint8_t> grey({height, width});
        check(amb_grey_from_rgb(rgb.data(), static_cast<int32_t>(width), static_cast<int32_t>(height),
                                static_cast<int32_t>(3 * width), grey.mutable_data(), static_cast<int32_t>(width)),
              "amb_grey_from_rgb");
        return grey;
    }, ::py::arg("rgb"), "BT.601 luma of an RGB888 image");

    ::py::class_<PyBlockFlow>(m, "BlockFlow", "block-matching optical flow of 8x8 blocks by SAD full search")
        .def(::py::init<int, int, int, const std::string &, const std::string &, int, bool>(), ::py::arg("width"),
             ::py::arg("height"), ::py::arg("radius") = 8, ::py::arg("kernel") = "auto", ::py::arg("subpixel") = "none",
             ::py::arg("still_margin") = 0, ::py::arg("normalise_brightness") = false)
        .def("push", &PyBlockFlow::push, ::py::arg("frame"), "the next grey frame; motion from the second on")
        .def("restart", &PyBlockFlow::restart)
        .def_property_readonly("has_motion", &PyBlockFlow::has_motion)
        .def_property_readonly("kernel", &PyBlockFlow::kernel)
        .def_property_readonly("blocks_x", &PyBlockFlow::blocks_x)
        .def_property_readonly("blocks_y", &PyBlockFlow::blocks_y)
        .def_property_readonly("motions", [](::py::object self) { return self.cast<const PyBlockFlow &>().motions(self); },
                               "(blocks_y, blocks_x) records dx, dy, search_dx, search_dy, sad; a view");

    ::py::class_<PyWaveDetector>(m, "WaveDetector", "NCC of block motion with the delayed wave (Eq. 4.1-4.5)")
        .def(::py::init<int, int, int, int, double, int, int>(), ::py::arg("blocks_x"), ::py::arg("blocks_y"),
             ::py::arg("max_frames"), ::py::arg("max_delays") = 64, ::py::arg("lambda_hand") = 0.52,
             ::py::arg("block_size_px") = AMB_FLOW_BLOCK_SIZE, ::py::arg("smoothing_frames") = 0)
        .def("begin", &PyWaveDetector::begin)
        .def("add_motion", &PyWaveDetector::add_motion, ::py::arg("motions"), ::py::arg("time_s"))
        .def("add_flow", &PyWaveDetector::add_flow, ::py::arg("flow"), ::py::arg("time_s"))
        .def("detect", &PyWaveDetector::detect, ::py::arg("frequency_hz"), ::py::arg("start_time_s"), ::py::arg("cycles"),
             ::py::arg("delays"))
        .def("ncc_curve", &PyWaveDetector::ncc_curve, ::py::arg("frequency_hz"), ::py::arg("start_time_s"),
             ::py::arg("cycles"), ::py::arg("delays"), ::py::arg("block"))
        .def_property_readonly("frames", &PyWaveDetector::frames)
        .def_property_readonly("ncc_x", [](::py::object self) {
            const auto &w = self.cast<const PyWaveDetector &>();
            return w.grid(amb_wave_ncc_x(w.handle()), self);
        })
        .def_property_readonly("ncc_y", [](::py::object self) {
            const auto &w = self.cast<const PyWaveDetector &>();
            return w.grid(amb_wave_ncc_y(w.handle()), self);
        })
        .def_property_readonly("best_delay_x", [](::py::object self) {
            const auto &w = self.cast<const PyWaveDetector &>();
            return w.grid(amb_wave_best_delay_x(w.handle()), self);
        })
        .def_property_readonly("best_delay_y", [](::py::object self) {
            const auto &w = self.cast<const PyWaveDetector &>();
            return w.grid(amb_wave_best_delay_y(w.handle()), self);
        })
        .def_property_readonly("labels", [](::py::object self) {
            const auto &w = self.cast<const PyWaveDetector &>();
            return w.grid(amb_wave_labels(w.handle()), self);
        });

    ::py::class_<PyTemplateTracker>(m, "TemplateTracker", "zero-mean NCC template search (Sec. 4.2.2)")
        .def(::py::init<int, int, int, int, double>(), ::py::arg("width"), ::py::arg("height"),
             ::py::arg("max_template_pixels"), ::py::arg("search_radius"), ::py::arg("min_score") = 0.5)
        .def("set", &PyTemplateTracker::set, ::py::arg("image"), ::py::arg("box"), ::py::arg("mask") = ::py::none())
        .def("find", &PyTemplateTracker::find, ::py::arg("image"), ::py::arg("guess_x"), ::py::arg("guess_y"));
}

}  // namespace amb::py
