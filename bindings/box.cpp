// box.cpp: Python face of the box module: the model, frames, fitness, tracking and its initialisation
// (Sec. 6.4.1-6.4.3). The tracker's calls release the GIL.
#include "box.hpp"

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using IntArray = ::py::array_t<int32_t, ::py::array::c_style | ::py::array::forcecast>;

void check_model(int status, const PyBoxModel &model) { check(status, amb_box_model_last_error(model.handle())); }
void check_tracker(int status, const PyBoxTracker &tracker) { check(status, amb_box_tracker_last_error(tracker.handle())); }

DoubleArray pairs_out(const double *xy, int32_t n) {
    DoubleArray a(std::vector<::py::ssize_t>{n, 2});
    std::copy(xy, xy + 2 * n, a.mutable_data());
    return a;
}

::py::dict fitness_dict(const amb_box_fitness &f) {
    ::py::dict d;
    d["box"] = f.box;
    d["edge"] = f.edge;
    d["colour"] = f.colour;
    d["edge_points_seen"] = f.edge_points_seen;
    d["interior_samples_seen"] = f.interior_samples_seen;
    d["exterior_samples_seen"] = f.exterior_samples_seen;
    return d;
}

::py::dict state_dict(const PyBoxModel &model, const amb_box_state &s) {
    ::py::dict d;
    d["T_cam_box"] = transform_out(s.T_cam_box);
    d["hinge_angles"] = vector_out(s.hinge_angles_rad, static_cast<std::size_t>(amb_box_model_hinge_count(model.handle())));
    return d;
}

amb_box_track_options track_options(const std::string &mode, int planar_hinge, double max_translation_m,
                                    double max_rotation_rad, double max_hinge_change_rad, int max_evaluations) {
    if (mode != "full" && mode != "planar") amb::py::invalid_argument("mode '" + mode + "' is neither full nor planar");
    return {mode == "full" ? AMB_BOX_TRACK_FULL : AMB_BOX_TRACK_PLANAR, planar_hinge, max_translation_m, max_rotation_rad,
            max_hinge_change_rad, max_evaluations};
}

amb_box_track_options track_options(const ::py::dict &o) {
    auto get = [&](const char *key, ::py::object fallback) { return o.contains(key) ? o[key] : fallback; };
    for (auto item : o) {
        const std::string key = item.first.cast<std::string>();
        if (key != "mode" && key != "planar_hinge" && key != "max_translation_m" && key != "max_rotation_rad" &&
            key != "max_hinge_change_rad" && key != "max_evaluations")
            amb::py::invalid_argument("track options: unknown key '" + key + "'");
    }
    return track_options(get("mode", ::py::str("full")).cast<std::string>(), get("planar_hinge", ::py::int_(-1)).cast<int>(),
                         get("max_translation_m", ::py::float_(0.01)).cast<double>(),
                         get("max_rotation_rad", ::py::float_(0.05)).cast<double>(),
                         get("max_hinge_change_rad", ::py::float_(0.1)).cast<double>(),
                         get("max_evaluations", ::py::int_(600)).cast<int>());
}

}  // namespace

PyBoxModel::PyBoxModel(int max_edge_points, int max_hinges, int max_interior_samples, double exterior_sample_distance_m)
    : model_(amb_box_model_config{max_edge_points, max_hinges, max_interior_samples, exterior_sample_distance_m},
             amb_box_model_check_config, amb_box_model_bytes_required, amb_box_model_init, "box model") {}

PyBoxFrame::PyBoxFrame(ByteImage edges, ShortImage gradient_x, ShortImage gradient_y, ByteImage hue_saturation)
    : edges_(std::move(edges)), gradient_x_(std::move(gradient_x)), gradient_y_(std::move(gradient_y)),
      hue_saturation_(std::move(hue_saturation)) {
    if (edges_.ndim() != 2) amb::py::invalid_argument("edges must be a 2-D uint8 image");
    const ::py::ssize_t h = edges_.shape(0), w = edges_.shape(1);
    for (const ShortImage *g : {&gradient_x_, &gradient_y_})
        if (g->ndim() != 2 || g->shape(0) != h || g->shape(1) != w)
            amb::py::invalid_argument("gradient_x and gradient_y must be int16 images of the edges' size");
    if (hue_saturation_.ndim() != 3 || hue_saturation_.shape(0) != h || hue_saturation_.shape(1) != w ||
        hue_saturation_.shape(2) != 2)
        amb::py::invalid_argument("hue_saturation must be a (height, width, 2) uint8 image");
    view_ = {edges_.data(), gradient_x_.data(), gradient_y_.data(), hue_saturation_.data(), static_cast<int32_t>(w),
             static_cast<int32_t>(h), static_cast<int32_t>(w)};
}

PyBoxTracker::PyBoxTracker(const amb_box_tracker_config &config)
    : tracker_(config, amb_box_tracker_check_config, amb_box_tracker_bytes_required, amb_box_tracker_init, "box tracker") {}

amb_box_state state_in(const PyBoxModel &model, const DoubleArray &T_cam_box, const DoubleArray &hinge_angles) {
    amb_box_state s{};
    const auto T = transform_in(T_cam_box, "T_cam_box");
    std::copy(T.begin(), T.end(), s.T_cam_box);
    const std::size_t hinges = static_cast<std::size_t>(amb_box_model_hinge_count(model.handle()));
    const std::vector<double> angles = vector_in(hinge_angles, hinges, "hinge_angles");
    std::copy(angles.begin(), angles.end(), s.hinge_angles_rad);
    return s;
}

void bind_box(::py::module_ &m) {
    ::py::class_<PyBoxModel>(m, "BoxModel", "the articulated model of a flat-pack box (Sec. 6.4.1)")
        .def(::py::init<int, int, int, double>(), ::py::arg("max_edge_points") = 1024, ::py::arg("max_hinges") = 16,
             ::py::arg("max_interior_samples") = 400, ::py::arg("exterior_sample_distance_m") = 0.01)
        .def_property_readonly("memory_bytes", &PyBoxModel::memory_bytes, "its libcore memory (bytes_required)")
        .def(
            "set_outline",
            [](PyBoxModel &self, const DoubleArray &points) {
                if (points.ndim() != 2 || points.shape(1) != 2) amb::py::invalid_argument("points must be an (n, 2) array");
                double centre[2];
                check_model(amb_box_model_set_outline(self.handle(), points.data(), static_cast<int32_t>(points.shape(0)), centre),
                            self);
                return vector_out(centre, 2);
            },
            ::py::arg("points"),
            "the outline (metres, clockwise seen from above); returns the mean that was subtracted; removes the hinges")
        .def(
            "set_hinges",
            [](PyBoxModel &self, const IntArray &pairs) {
                if (pairs.size() != 0 && (pairs.ndim() != 2 || pairs.shape(1) != 2))
                    amb::py::invalid_argument("hinges must be an (m, 2) array of edge-point indices");
                check_model(amb_box_model_set_hinges(self.handle(), pairs.data(), static_cast<int32_t>(pairs.size() / 2)), self);
            },
            ::py::arg("pairs"))
        .def_property_readonly("edge_points",
                               [](const PyBoxModel &self) {
                                   return pairs_out(amb_box_model_edge_points(self.handle()),
                                                    amb_box_model_edge_point_count(self.handle()));
                               })
        .def_property_readonly("edge_normals",
                               [](const PyBoxModel &self) {
                                   return pairs_out(amb_box_model_edge_normals(self.handle()),
                                                    amb_box_model_edge_point_count(self.handle()));
                               })
        .def_property_readonly("edge_point_faces",
                               [](const PyBoxModel &self) {
                                   const int32_t n = amb_box_model_edge_point_count(self.handle());
                                   const int32_t *f = amb_box_model_edge_point_faces(self.handle());
                                   return std::vector<int32_t>(f, f + n);
                               })
        .def_property_readonly("hinges",
                               [](const PyBoxModel &self) {
                                   const int32_t n = amb_box_model_hinge_count(self.handle());
                                   const int32_t *h = amb_box_model_hinges(self.handle());
                                   std::vector<std::pair<int32_t, int32_t>> out;
                                   for (int32_t i = 0; i < n; ++i) out.emplace_back(h[2 * i], h[2 * i + 1]);
                                   return out;
                               })
        .def_property_readonly("hinge_count", [](const PyBoxModel &self) { return amb_box_model_hinge_count(self.handle()); })
        .def_property_readonly("interior_sample_count",
                               [](const PyBoxModel &self) { return amb_box_model_interior_sample_count(self.handle()); })
        .def(
            "face_transforms",
            [](const PyBoxModel &self, const DoubleArray &angles) {
                const int32_t hinges = amb_box_model_hinge_count(self.handle());
                const std::vector<double> a = vector_in(angles, static_cast<std::size_t>(hinges), "hinge_angles");
                DoubleArray out(std::vector<::py::ssize_t>{hinges + 1, 4, 4});
                check_model(amb_box_model_face_transforms(self.handle(), a.data(), out.mutable_data()), self);
                return out;
            },
            ::py::arg("hinge_angles"), "T_box_face of every face, (hinge_count + 1, 4, 4)");

    ::py::class_<PyBoxFrame>(m, "BoxFrame", "the edge map, gradient and hue-saturation images of one frame")
        .def(::py::init<ByteImage, ShortImage, ShortImage, ByteImage>(), ::py::arg("edges"), ::py::arg("gradient_x"),
             ::py::arg("gradient_y"), ::py::arg("hue_saturation"));

    ::py::class_<PyBoxTracker>(m, "BoxTracker", "the edge + colour box tracker (Sec. 6.4.2-6.4.3)")
        .def(::py::init([](const std::vector<double> &camera, int hue_bins, int saturation_bins, double search_distance_m,
                           bool subpixel_edges, double lambda, double eta, int max_evaluations, int pyramid_levels,
                           int max_candidates) {
                 if (camera.size() != 6) amb::py::invalid_argument("camera must be (fx, fy, cx, cy, width, height)");
                 amb_box_tracker_config c{};
                 c.camera = {camera[0], camera[1], camera[2], camera[3], static_cast<int32_t>(camera[4]),
                             static_cast<int32_t>(camera[5])};
                 c.hue_bins = hue_bins;
                 c.saturation_bins = saturation_bins;
                 c.search_distance_m = search_distance_m;
                 c.subpixel_edges = subpixel_edges ? 1 : 0;
                 c.lambda = lambda;
                 c.eta = eta;
                 c.max_evaluations = max_evaluations;
                 c.pyramid_levels = pyramid_levels;
                 c.max_candidates = max_candidates;
                 return new PyBoxTracker(c);
             }),
             ::py::arg("camera"), ::py::arg("hue_bins") = 16, ::py::arg("saturation_bins") = 16,
             ::py::arg("search_distance_m") = 0.025, ::py::arg("subpixel_edges") = true, ::py::arg("lam") = 0.3,
             ::py::arg("eta") = 1.5, ::py::arg("max_evaluations") = 2000, ::py::arg("pyramid_levels") = 3,
             ::py::arg("max_candidates") = 10)
        .def_property_readonly("memory_bytes", &PyBoxTracker::memory_bytes, "its libcore memory (bytes_required)")
        .def("clear_colour", [](PyBoxTracker &self) { amb_box_tracker_clear_colour(self.handle()); })
        .def(
            "learn_colour",
            [](PyBoxTracker &self, const PyBoxModel &model, const PyBoxFrame &frame, const DoubleArray &T,
               const DoubleArray &angles) {
                const amb_box_state s = state_in(model, T, angles);
                check_tracker(amb_box_tracker_learn_colour(self.handle(), model.handle(), &frame.view(), &s), self);
            },
            ::py::arg("model"), ::py::arg("frame"), ::py::arg("T_cam_box"), ::py::arg("hinge_angles"),
            "adds the colours inside the model at a known state to the box's histogram")
        .def_property_readonly("colour_histogram",
                               [](const PyBoxTracker &self) {
                                   const amb_box_tracker_config &c = self.config();
                                   DoubleArray h(std::vector<::py::ssize_t>{c.hue_bins, c.saturation_bins});
                                   const double *counts = amb_box_tracker_colour_histogram(self.handle());
                                   std::copy(counts, counts + c.hue_bins * c.saturation_bins, h.mutable_data());
                                   return h;
                               },
                               "the box's hue-saturation histogram B (hue major)")
        .def(
            "fitness",
            [](PyBoxTracker &self, const PyBoxModel &model, const PyBoxFrame &frame, const DoubleArray &T,
               const DoubleArray &angles) {
                const amb_box_state s = state_in(model, T, angles);
                amb_box_fitness f{};
                int status;
                {
                    ::py::gil_scoped_release release;
                    status = amb_box_tracker_fitness(self.handle(), model.handle(), &frame.view(), &s, &f);
                }
                check_tracker(status, self);
                return fitness_dict(f);
            },
            ::py::arg("model"), ::py::arg("frame"), ::py::arg("T_cam_box"), ::py::arg("hinge_angles"),
            "boxfit (Eq. 6.5) with its edge and colour parts")
        .def(
            "track",
            [](PyBoxTracker &self, const PyBoxModel &model, const PyBoxFrame &frame, const DoubleArray &T,
               const DoubleArray &angles, const std::string &mode, int planar_hinge, double max_translation_m,
               double max_rotation_rad, double max_hinge_change_rad, int max_evaluations) {
                amb_box_state s = state_in(model, T, angles);
                const amb_box_track_options o = track_options(mode, planar_hinge, max_translation_m, max_rotation_rad,
                                                              max_hinge_change_rad, max_evaluations);
                amb_box_track_result r{};
                int status;
                {
                    ::py::gil_scoped_release release;
                    status = amb_box_tracker_track(self.handle(), model.handle(), &frame.view(), &s, &o, &r);
                }
                check_tracker(status, self);
                ::py::dict d = state_dict(model, s);
                d["fitness"] = fitness_dict(r.fitness);
                d["evaluations"] = r.evaluations;
                return d;
            },
            ::py::arg("model"), ::py::arg("frame"), ::py::arg("T_cam_box"), ::py::arg("hinge_angles"),
            ::py::arg("mode") = "full", ::py::arg("planar_hinge") = -1, ::py::arg("max_translation_m") = 0.01,
            ::py::arg("max_rotation_rad") = 0.05, ::py::arg("max_hinge_change_rad") = 0.1, ::py::arg("max_evaluations") = 600,
            "one frame of tracking (Eq. 6.10-6.14): the new T_cam_box, hinge_angles, fitness and evaluations")
        .def(
            "motion_fitness",
            [](PyBoxTracker &self, const PyBoxModel &model, const PyBoxFrame &frame, const DoubleArray &T,
               const DoubleArray &angles, const DoubleArray &x, const ::py::dict &options) {
                const amb_box_state s = state_in(model, T, angles);
                const amb_box_track_options o = track_options(options);
                if (x.ndim() != 1) amb::py::invalid_argument("x must be a 1-D array");
                amb_box_fitness f{};
                int status;
                {
                    ::py::gil_scoped_release release;
                    status = amb_box_tracker_motion_fitness(self.handle(), model.handle(), &frame.view(), &s, &o, x.data(),
                                                            static_cast<int32_t>(x.shape(0)), &f);
                }
                check_tracker(status, self);
                return fitness_dict(f);
            },
            ::py::arg("model"), ::py::arg("frame"), ::py::arg("T_cam_box"), ::py::arg("hinge_angles"), ::py::arg("x"),
            ::py::arg("options") = ::py::dict(),
            "the fitness a tracking step with search parameters x reaches (the step's objective; options as refine)")
        .def(
            "initialise",
            [](PyBoxTracker &self, const PyBoxModel &model, const PyBoxFrame &frame, const DoubleArray &T,
               const DoubleArray &angles, double half_range_xy_m, double half_range_z_m, double half_range_rotation_rad,
               double min_fitness, int max_search_evaluations, const ::py::dict &refine) -> ::py::object {
                amb_box_state s = state_in(model, T, angles);
                const amb_box_search_options search{half_range_xy_m, half_range_z_m, half_range_rotation_rad, min_fitness,
                                                    max_search_evaluations};
                const amb_box_track_options o = track_options(refine);
                amb_box_track_result r{};
                int status;
                {
                    ::py::gil_scoped_release release;
                    status = amb_box_tracker_initialise(self.handle(), model.handle(), &frame.view(), &s, &search, &o, &r);
                }
                if (status == AMB_E_LOST) return ::py::none();
                check_tracker(status, self);
                ::py::dict d = state_dict(model, s);
                d["fitness"] = fitness_dict(r.fitness);
                d["evaluations"] = r.evaluations;
                return std::move(d);
            },
            ::py::arg("model"), ::py::arg("frame"), ::py::arg("T_cam_box"), ::py::arg("hinge_angles"),
            ::py::arg("half_range_xy_m"), ::py::arg("half_range_z_m"), ::py::arg("half_range_rotation_rad"),
            ::py::arg("min_fitness") = 0.3, ::py::arg("max_search_evaluations") = 200000,
            ::py::arg("refine") = ::py::dict(),
            "the pyramid search of Sec. 6.4.3 from a guess, then one round of tracking (refine: track options); None "
            "when nothing reaches min_fitness")
        .def(
            "edge_matches",
            [](PyBoxTracker &self, const PyBoxModel &model, const PyBoxFrame &frame, const DoubleArray &T,
               const DoubleArray &angles) {
                const amb_box_state s = state_in(model, T, angles);
                const int32_t n = amb_box_model_edge_point_count(model.handle());
                std::vector<amb_box_edge_match> matches(static_cast<std::size_t>(n));
                check_tracker(amb_box_tracker_edge_matches(self.handle(), model.handle(), &frame.view(), &s, matches.data(), n),
                              self);
                DoubleArray points(std::vector<::py::ssize_t>{n, 2}), normals(std::vector<::py::ssize_t>{n, 2}),
                    edgels(std::vector<::py::ssize_t>{n, 2});
                const std::vector<::py::ssize_t> shape{n};
                DoubleArray search(shape), distance(shape), score(shape);
                ::py::array_t<bool> visible(shape), found(shape);
                for (int32_t i = 0; i < n; ++i) {
                    const amb_box_edge_match &e = matches[static_cast<std::size_t>(i)];
                    points.mutable_at(i, 0) = e.u;
                    points.mutable_at(i, 1) = e.v;
                    normals.mutable_at(i, 0) = e.normal_u;
                    normals.mutable_at(i, 1) = e.normal_v;
                    edgels.mutable_at(i, 0) = e.found ? e.edgel_u : NAN;
                    edgels.mutable_at(i, 1) = e.found ? e.edgel_v : NAN;
                    search.mutable_at(i) = e.search_px;
                    distance.mutable_at(i) = e.found ? e.distance_px : NAN;
                    score.mutable_at(i) = e.score;
                    visible.mutable_at(i) = e.visible != 0;
                    found.mutable_at(i) = e.found != 0;
                }
                ::py::dict d;
                d["points"] = points;
                d["normals"] = normals;
                d["edgels"] = edgels;
                d["search_px"] = search;
                d["distance_px"] = distance;
                d["score"] = score;
                d["visible"] = visible;
                d["found"] = found;
                return d;
            },
            ::py::arg("model"), ::py::arg("frame"), ::py::arg("T_cam_box"), ::py::arg("hinge_angles"),
            "what Eq. 6.6 matched for every edge point (Fig. 6.4)")
        .def(
            "colour_samples",
            [](PyBoxTracker &self, const PyBoxModel &model, const DoubleArray &T, const DoubleArray &angles) {
                const amb_box_state s = state_in(model, T, angles);
                const int32_t ni = amb_box_model_interior_sample_count(model.handle());
                const int32_t ne = amb_box_model_edge_point_count(model.handle());
                std::vector<double> inside(2 * static_cast<std::size_t>(ni)), outside(2 * static_cast<std::size_t>(ne));
                int32_t got_in = 0, got_out = 0;
                check_tracker(amb_box_tracker_colour_samples(self.handle(), model.handle(), &s, inside.data(), ni, &got_in,
                                                             outside.data(), ne, &got_out),
                              self);
                return ::py::make_tuple(pairs_out(inside.data(), got_in), pairs_out(outside.data(), got_out));
            },
            ::py::arg("model"), ::py::arg("T_cam_box"), ::py::arg("hinge_angles"),
            "the projected interior and exterior colour samples inside the image (Fig. 6.5)");
}

}  // namespace amb::py
