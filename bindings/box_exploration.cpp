// box_exploration.cpp: Python face of firmware_host/box (Sec. 6.4.4): outlines from top-down images, frame
// preparation, hinge proposals and placement, and the hinge test, so that the simulator drives the
// onboard code. Without OpenCV (no firmware_host/box) the module has none of this.
#include <pybind11/pybind11.h>

namespace py = pybind11;

#ifdef AMB_HOST_WITH_BOX
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "box.hpp"
#include "box_outline.hpp"
#include "frame_preparation.hpp"
#include "hinge_exploration.hpp"
#include "hinge_placement.hpp"
#include "hinge_proposals.hpp"
#include "status.hpp"

namespace amb::py {
namespace {

using RgbImage = ::py::array_t<std::uint8_t, ::py::array::c_style | ::py::array::forcecast>;

void raise_unless(const host::Status &status) {
    if (!status) amb::py::invalid_argument(status.message());
}

host::TopView top_view(const std::vector<double> &camera, double height_m) {
    if (camera.size() != 6) amb::py::invalid_argument("camera must be (fx, fy, cx, cy, width, height)");
    return {{camera[0], camera[1], camera[2], camera[3], static_cast<int32_t>(camera[4]), static_cast<int32_t>(camera[5])},
            height_m};
}

cv::Mat rgb_mat(const RgbImage &rgb) {
    if (rgb.ndim() != 3 || rgb.shape(2) != 3) amb::py::invalid_argument("the image must be (height, width, 3) RGB uint8");
    return cv::Mat(static_cast<int>(rgb.shape(0)), static_cast<int>(rgb.shape(1)), CV_8UC3, const_cast<std::uint8_t *>(rgb.data()));
}

Eigen::Vector2d point_in(const std::vector<double> &p, const char *name) {
    if (p.size() != 2) amb::py::invalid_argument(std::string(name) + " must be (x, y)");
    return {p[0], p[1]};
}

std::vector<Eigen::Vector2d> points_in(const DoubleArray &points) {
    if (points.ndim() != 2 || points.shape(1) != 2) amb::py::invalid_argument("points must be an (n, 2) array");
    std::vector<Eigen::Vector2d> out;
    for (::py::ssize_t i = 0; i < points.shape(0); ++i) out.emplace_back(points.at(i, 0), points.at(i, 1));
    return out;
}

class PyBoxOutline {
public:
    host::BoxOutline outline;

    DoubleArray points() const {
        DoubleArray a(std::vector<::py::ssize_t>{static_cast<::py::ssize_t>(outline.points.size()), 2});
        for (std::size_t i = 0; i < outline.points.size(); ++i) {
            a.mutable_at(static_cast<::py::ssize_t>(i), 0) = outline.points[i].x();
            a.mutable_at(static_cast<::py::ssize_t>(i), 1) = outline.points[i].y();
        }
        return a;
    }
    ::py::list corners() const {
        ::py::list out;
        for (const host::OutlineCorner &c : outline.corners) {
            ::py::dict d;
            d["point"] = c.point;
            d["at"] = ::py::make_tuple(c.at.x(), c.at.y());
            d["concave"] = c.concave;
            out.append(d);
        }
        return out;
    }
    ::py::array mask() const {
        ::py::array_t<std::uint8_t> a(std::vector<::py::ssize_t>{outline.mask.rows, outline.mask.cols});
        for (int r = 0; r < outline.mask.rows; ++r)
            std::copy(outline.mask.ptr<std::uint8_t>(r), outline.mask.ptr<std::uint8_t>(r) + outline.mask.cols,
                      a.mutable_data(r, 0));
        return a;
    }
};

class PyFramePreparer {
public:
    PyFramePreparer(int width, int height, double canny_low, double canny_high, double blur_sigma_px)
        : width_(width), height_(height), preparer_(width, height, {canny_low, canny_high, blur_sigma_px}) {}

    // The prepared images as a BoxFrame viewing the preparer's buffers (valid until the next prepare).
    PyBoxFrame prepare(::py::object self, const RgbImage &rgb) {
        if (rgb.ndim() != 3 || rgb.shape(0) != height_ || rgb.shape(1) != width_ || rgb.shape(2) != 3)
            amb::py::invalid_argument("the frame must be (" + std::to_string(height_) + ", " + std::to_string(width_) + ", 3) RGB");
        {
            ::py::gil_scoped_release release;
            raise_unless(preparer_.prepare(rgb.data(), 3 * width_));
        }
        const amb_box_frame f = preparer_.frame();
        const std::vector<::py::ssize_t> shape{height_, width_};
        return PyBoxFrame(ByteImage(shape, f.edges, self), ShortImage(shape, f.gradient_x, self),
                          ShortImage(shape, f.gradient_y, self),
                          ByteImage(std::vector<::py::ssize_t>{height_, width_, 2}, f.hue_saturation, self));
    }

private:
    int width_, height_;
    host::BoxFramePreparer preparer_;
};

::py::dict state_dict(const amb_box_state &s, int hinges) {
    ::py::dict d;
    d["T_cam_box"] = transform_out(s.T_cam_box);
    d["hinge_angles"] = vector_out(s.hinge_angles_rad, static_cast<std::size_t>(hinges));
    return d;
}

const char *kind_name(host::HingeVerdict::Kind kind) {
    switch (kind) {
    case host::HingeVerdict::Kind::absent: return "absent";
    case host::HingeVerdict::Kind::present: return "present";
    default: return "moved";
    }
}

class PyHingeExploration {
public:
    PyHingeExploration(PyBoxModel &model, PyBoxTracker &tracker, int width, int height, const std::vector<double> &baseline_n,
                       const host::ExplorationSettings &settings)
        : model_(model) {
        raise_unless(host::HingeExploration::make(model.handle(), tracker.handle(), width, height, baseline_n, settings, exploration_));
    }

    void begin(const std::vector<std::pair<int, int>> &known, std::pair<int, int> tested, const DoubleArray &T,
               const DoubleArray &angles) {
        raise_unless(exploration_->begin(known, tested, start_state(T, angles, static_cast<int>(known.size()) + 1)));
    }
    bool on_force(const std::vector<double> &force) {
        if (force.size() != 3) amb::py::invalid_argument("force must be (fx, fy, fz) newtons");
        return exploration_->on_force({force[0], force[1], force[2]});
    }
    void on_frame(const PyBoxFrame &frame) {
        host::Status status;
        {
            ::py::gil_scoped_release release;
            status = exploration_->on_frame(frame.view());
        }
        raise_unless(status);
    }
    ::py::dict state() const { return state_dict(exploration_->state(), amb_box_model_hinge_count(model_.handle())); }
    double last_fit() const { return exploration_->last_fit(); }

    ::py::dict finish() {
        host::HingeVerdict v;
        host::Status status;
        {
            ::py::gil_scoped_release release;
            status = exploration_->finish(v);
        }
        raise_unless(status);
        const int hinges = amb_box_model_hinge_count(model_.handle());
        ::py::list states;
        for (const amb_box_state &s : v.states) states.append(state_dict(s, hinges));
        ::py::dict d;
        d["kind"] = kind_name(v.kind);
        d["hinge"] = ::py::make_tuple(v.first, v.second);
        d["lowest_fit"] = v.lowest_fit;
        d["worst_excess_n"] = v.worst_excess_n;
        d["frames"] = v.frames;
        d["hinges_scored"] = v.hinges_scored;
        d["fits"] = v.fits;
        d["states"] = states;
        d["state_frames"] = v.state_frames;
        d["effort_n"] = exploration_->haptic().smoothed();
        d["baseline_n"] = exploration_->haptic().smoothed_baseline();
        return d;
    }

private:
    amb_box_state start_state(const DoubleArray &T, const DoubleArray &angles, int hinges) const {
        amb_box_state s{};
        const auto m = transform_in(T, "T_cam_box");
        std::copy(m.begin(), m.end(), s.T_cam_box);
        const std::vector<double> a = vector_in(angles, static_cast<std::size_t>(hinges), "hinge_angles");
        std::copy(a.begin(), a.end(), s.hinge_angles_rad);
        return s;
    }

    PyBoxModel &model_;
    std::unique_ptr<host::HingeExploration> exploration_;
};

}  // namespace

void bind_box_exploration(::py::module_ &m) {
    ::py::class_<PyBoxOutline>(m, "BoxOutline", "a box's outline from a top-down image (Sec. 6.4.4)")
        .def_property_readonly("points", &PyBoxOutline::points, "edge points (n, 2), metres, clockwise from above")
        .def_property_readonly("corners", &PyBoxOutline::corners, "[{point, at, concave}]")
        .def_property_readonly("mask", &PyBoxOutline::mask)
        .def(
            "propose_hinges",
            [](const PyBoxOutline &self, const RgbImage &rgb, const std::vector<double> &camera, double height_m) {
                const std::vector<host::HingeProposal> found =
                    host::propose_hinges(self.outline, rgb_mat(rgb), top_view(camera, height_m), host::ProposalSettings{});
                ::py::list out;
                for (const host::HingeProposal &p : found)
                    out.append(::py::make_tuple(p.first, p.second,
                                                p.cue == host::HingeProposal::Cue::concave_corner ? "concave_corner" : "internal_edge"));
                return out;
            },
            ::py::arg("rgb"), ::py::arg("camera"), ::py::arg("height_m"),
            "automatic hinge proposals [(first, second, cue)] from concave corners and creases");

    m.def(
        "box_outline_from_top_view",
        [](const RgbImage &rgb, const std::vector<double> &camera, double height_m, double background_distance,
           double min_area_m2, double spacing_m, double corner_tolerance_m) {
            PyBoxOutline out;
            raise_unless(host::outline_from_top_view(rgb_mat(rgb), top_view(camera, height_m),
                                                     {background_distance, min_area_m2, spacing_m, corner_tolerance_m},
                                                     out.outline));
            return out;
        },
        ::py::arg("rgb"), ::py::arg("camera"), ::py::arg("height_m"), ::py::arg("background_distance") = 60.0,
        ::py::arg("min_area_m2") = 0.002, ::py::arg("spacing_m") = 0.003, ::py::arg("corner_tolerance_m") = 0.004,
        "the outline of the one box on a plain background; ValueError names what is wrong");

    ::py::class_<PyFramePreparer>(m, "BoxFramePreparer", "Sobel, Canny and hue-saturation into reused buffers")
        .def(::py::init<int, int, double, double, double>(), ::py::arg("width"), ::py::arg("height"),
             ::py::arg("canny_low") = 50.0, ::py::arg("canny_high") = 120.0, ::py::arg("blur_sigma_px") = 1.0)
        .def(
            "prepare", [](::py::object self, const RgbImage &rgb) { return self.cast<PyFramePreparer &>().prepare(self, rgb); },
            ::py::arg("rgb"), "a BoxFrame of the images (they change with the next prepare)");

    m.def(
        "pose_for_hinge",
        [](const std::vector<double> &a, const std::vector<double> &b, const std::vector<double> &ideal_a,
           const std::vector<double> &ideal_b) {
            const host::PlanarPose p = host::pose_for_hinge(point_in(a, "a"), point_in(b, "b"), point_in(ideal_a, "ideal_a"),
                                                            point_in(ideal_b, "ideal_b"));
            return ::py::make_tuple(p.x, p.y, p.yaw_rad);
        },
        ::py::arg("a"), ::py::arg("b"), ::py::arg("ideal_a"), ::py::arg("ideal_b"),
        "(x, y, yaw) of the box on the table that puts the hinge a -> b on the ideal line (Fig. 6.6)");
    m.def(
        "start_for_held_larger_side",
        [](const DoubleArray &points, int first, int second) {
            return host::start_for_held_larger_side(points_in(points), first, second);
        },
        ::py::arg("points"), ::py::arg("first"), ::py::arg("second"),
        "the edge point to renumber the outline from so that the larger side of the hinge is the root");
    m.def("renumbered_hinge", &host::renumbered_hinge, ::py::arg("first"), ::py::arg("second"), ::py::arg("start"),
          ::py::arg("count"));

    ::py::class_<PyHingeExploration>(m, "HingeExploration", "one haptic + visual hinge test (Sec. 6.4.4.2-6.4.4.4)")
        .def(::py::init([](PyBoxModel &model, PyBoxTracker &tracker, int width, int height, const std::vector<double> &baseline_n,
                           double zeta_h_n, int window, double zeta_v, int visual_window, bool always_refine,
                           double max_translation_m, double max_rotation_rad, double max_hinge_change_rad, int max_evaluations,
                           int max_frames, int record_every, int refine_max_step) {
                 host::ExplorationSettings s;
                 s.haptic = {window, zeta_h_n};
                 s.zeta_v = zeta_v;
                 s.visual_window = visual_window;
                 s.always_refine = always_refine;
                 s.planar = {AMB_BOX_TRACK_PLANAR, -1, max_translation_m, max_rotation_rad, max_hinge_change_rad, max_evaluations};
                 s.max_frames = max_frames;
                 s.record_every = record_every;
                 s.refine_max_step = refine_max_step;
                 return new PyHingeExploration(model, tracker, width, height, baseline_n, s);
             }),
             ::py::arg("model"), ::py::arg("tracker"), ::py::arg("width"), ::py::arg("height"), ::py::arg("baseline_n"),
             ::py::arg("zeta_h_n") = 4.0, ::py::arg("window") = 50, ::py::arg("zeta_v") = 0.45, ::py::arg("visual_window") = 3,
             ::py::arg("always_refine") = false, ::py::arg("max_translation_m") = 0.004, ::py::arg("max_rotation_rad") = 0.03,
             ::py::arg("max_hinge_change_rad") = 0.1, ::py::arg("max_evaluations") = 300, ::py::arg("max_frames") = 60,
             ::py::arg("record_every") = 1, ::py::arg("refine_max_step") = 16, ::py::keep_alive<1, 2>(), ::py::keep_alive<1, 3>())
        .def("begin", &PyHingeExploration::begin, ::py::arg("known_hinges"), ::py::arg("tested"), ::py::arg("T_cam_box"),
             ::py::arg("hinge_angles"), "the model's hinges become known + tested; the start state has angles for all")
        .def("on_force", &PyHingeExploration::on_force, ::py::arg("force_n"), "True: stop the motion, no hinge")
        .def("on_frame", &PyHingeExploration::on_frame, ::py::arg("frame"))
        .def_property_readonly("state", &PyHingeExploration::state)
        .def_property_readonly("last_fit", &PyHingeExploration::last_fit)
        .def("finish", &PyHingeExploration::finish,
             "{kind: absent | present | moved, hinge, lowest_fit, worst_excess_n, frames, hinges_scored, fits, states, "
             "state_frames (the motion's frame of each state), "
             "effort_n, baseline_n}");
}

}  // namespace amb::py

#else

namespace amb::py {
void bind_box_exploration(::py::module_ &) {}
}  // namespace amb::py

#endif
