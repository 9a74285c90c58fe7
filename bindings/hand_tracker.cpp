// hand_tracker.cpp: Python face of firmware_host's HandTracker (Sec. 4.2.3): the hand's model built and
// tracked frame by frame from numpy depth (and colour) images.
//
// Keyword options override hand_tracker_defaults(), in SI units: phi_model_rad, d_max_m, merge_normal_angle_rad, confirm_count, confirm_merges,
// capacity, max_depth_step_m, erosion_radius_px, normal_smoothing_px, subpixel_matching, model_normals,
// coarse_stride, fine_max_distance_m, max_distance_m, max_normal_angle_rad, rect_padding_px, near_quantile,
// near_margin_m, predict_motion.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>

#include "config/robot_config.hpp"
#include "arrays.hpp"
#include "behaviour_settings.hpp"
#include "cloud.hpp"
#include "hand_tracker.hpp"
#include "layer_configs.hpp"
#include "layers.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using DepthArray = ::py::array_t<uint16_t, ::py::array::c_style>;
using RgbArray = ::py::array_t<uint8_t, ::py::array::c_style>;
using FloatArray = ::py::array_t<float, ::py::array::c_style | ::py::array::forcecast>;

host::HandTrackerConfig config_from(const amb_intrinsics &camera, double min_depth_m, double max_depth_m,
                                    const ::py::dict &options) {
    host::HandTrackerConfig c = host::hand_tracker_defaults(camera, min_depth_m, max_depth_m);
    for (const auto &item : options) {
        const std::string key = item.first.cast<std::string>();
        const ::py::handle value = item.second;
        if (key == "phi_model_rad") c.phi_model_rad = value.cast<double>();
        else if (key == "d_max_m") c.surfels.d_max_m = value.cast<double>();
        else if (key == "merge_normal_angle_rad") c.surfels.max_normal_angle_rad = value.cast<double>();
        else if (key == "confirm_count") c.surfels.confirm_count = value.cast<int>();
        else if (key == "confirm_merges") c.surfels.confirm_merges = value.cast<int>();
        else if (key == "capacity") c.surfels.capacity = value.cast<int>();
        else if (key == "max_depth_step_m") c.cloud.max_depth_step_m = value.cast<double>();
        else if (key == "erosion_radius_px") c.cloud.erosion_radius_px = value.cast<int>();
        else if (key == "normal_smoothing_px") c.cloud.normal_smoothing_px = value.cast<int>();
        else if (key == "subpixel_matching") c.icp.subpixel_matching = value.cast<bool>();
        else if (key == "model_normals") c.icp.model_normals = value.cast<bool>();
        else if (key == "coarse_stride") c.icp.coarse_stride = value.cast<int>();
        else if (key == "fine_max_distance_m") c.icp.fine_max_distance_m = value.cast<double>();
        else if (key == "max_distance_m") c.icp.max_distance_m = value.cast<double>();
        else if (key == "max_normal_angle_rad") c.icp.max_normal_angle_rad = value.cast<double>();
        else if (key == "rect_padding_px") c.rect_padding_px = value.cast<int>();
        else if (key == "near_quantile") c.near_quantile = value.cast<double>();
        else if (key == "near_margin_m") c.near_margin_m = value.cast<double>();
        else if (key == "predict_motion") c.predict_motion = value.cast<bool>();
        else amb::py::invalid_argument("HandTracker: unknown option '" + key + "'");
    }
    return c;
}

::py::dict config_out(const host::HandTrackerConfig &c) {
    ::py::dict d;
    d["phi_model_rad"] = c.phi_model_rad;
    d["d_max_m"] = c.surfels.d_max_m;
    d["merge_normal_angle_rad"] = c.surfels.max_normal_angle_rad;
    d["confirm_count"] = c.surfels.confirm_count;
    d["confirm_merges"] = c.surfels.confirm_merges;
    d["capacity"] = c.surfels.capacity;
    d["max_points"] = c.cloud.max_points;
    d["max_depth_step_m"] = c.cloud.max_depth_step_m;
    d["erosion_radius_px"] = c.cloud.erosion_radius_px;
    d["normal_smoothing_px"] = c.cloud.normal_smoothing_px;
    d["subpixel_matching"] = c.icp.subpixel_matching != 0;
    d["model_normals"] = c.icp.model_normals != 0;
    d["coarse_stride"] = c.icp.coarse_stride;
    d["fine_max_distance_m"] = c.icp.fine_max_distance_m;
    d["max_distance_m"] = c.icp.max_distance_m;
    d["max_iterations"] = c.icp.max_iterations;
    d["converged_rotation_rad"] = c.icp.converged_rotation_rad;
    d["converged_translation_m"] = c.icp.converged_translation_m;
    d["max_normal_angle_rad"] = c.icp.max_normal_angle_rad;
    d["rect_padding_px"] = c.rect_padding_px;
    d["near_quantile"] = c.near_quantile;
    d["near_margin_m"] = c.near_margin_m;
    d["predict_motion"] = c.predict_motion;
    return d;
}

class PyHandTracker {
public:
    PyHandTracker(const host::HandTrackerConfig &config, std::unique_ptr<host::HandTracker> tracker)
        : config_(config), tracker_(std::move(tracker)) {}
    PyHandTracker(const amb_intrinsics &camera, double min_depth_m, double max_depth_m, const ::py::dict &options)
        : config_(config_from(camera, min_depth_m, max_depth_m, options)) {
        raise(host::HandTracker::make(config_, tracker_));
    }

    void start(const DepthArray &depth, const ::py::object &rgb, const std::tuple<int, int, int, int> &rect) {
        const host::Frame frame = frame_of(depth, rgb, 0.0);
        const amb_pixel_rect r{std::get<0>(rect), std::get<1>(rect), std::get<2>(rect), std::get<3>(rect)};
        ::py::gil_scoped_release release;
        raise(tracker_->start(frame, r));
    }

    // True when the hand was tracked (the pose moved), false when lost (the pose kept).
    bool track(const DepthArray &depth, const ::py::object &rgb, double time_s) {
        const host::Frame frame = frame_of(depth, rgb, time_s);
        host::HandObservation observation;
        {
            ::py::gil_scoped_release release;
            raise(tracker_->track(frame, observation));
        }
        return observation.visible;
    }

    bool merge_if_turned() {
        bool merged = false;
        raise(tracker_->merge_if_turned(merged));
        return merged;
    }
    void merge() { raise(tracker_->merge()); }
    void mark_places() { raise(tracker_->mark_places()); }
    void observe_left_behind(const DepthArray &depth, double tolerance_m) {
        raise(tracker_->observe_left_behind(frame_of(depth, ::py::none(), 0.0), tolerance_m));
    }
    int remove_left_behind() {
        int removed = 0;
        raise(tracker_->remove_left_behind(removed));
        return removed;
    }

    host::HandTracker &tracker() { return *tracker_; }
    const host::HandTrackerConfig &config() const { return config_; }

private:
    host::Frame frame_of(const DepthArray &depth, const ::py::object &rgb, double time_s) {
        const amb_intrinsics &k = config_.cloud.camera;
        if (depth.ndim() != 2 || depth.shape(0) != k.height || depth.shape(1) != k.width)
            amb::py::invalid_argument("depth must be a (" + std::to_string(k.height) + ", " + std::to_string(k.width) + ") uint16 array");
        host::Frame frame;
        frame.depth_mm = depth.data();
        frame.width = k.width;
        frame.height = k.height;
        frame.time_s = time_s;
        if (!rgb.is_none()) {
            rgb_ = rgb.cast<RgbArray>();
            if (rgb_.ndim() != 3 || rgb_.shape(0) != k.height || rgb_.shape(1) != k.width || rgb_.shape(2) != 3)
                amb::py::invalid_argument("rgb must be a (height, width, 3) uint8 array");
            frame.rgb = rgb_.data();
        }
        return frame;
    }

    host::HandTrackerConfig config_;
    std::unique_ptr<host::HandTracker> tracker_;
    RgbArray rgb_;
};

// A view of an array of the tracker's model or cloud, owned by the Python tracker.
template <class T>
::py::array view(::py::object self, const T *data, int32_t n, int columns) {
    return rows_view(data, n, columns, self);
}

PyHandTracker &me(::py::object self) { return self.cast<PyHandTracker &>(); }

DoubleArray eigen_transform_out(const Eigen::Matrix4d &T) {
    double m[16];
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> row_major(m);
    row_major = T;
    return transform_out(m);
}

}  // namespace

void bind_hand_tracker(::py::module_ &m) {
    m.def("hand_tracker_defaults", [](const amb_intrinsics &camera, double min_depth_m, double max_depth_m) {
        return config_out(host::hand_tracker_defaults(camera, min_depth_m, max_depth_m));
    }, ::py::arg("camera"), ::py::arg("min_depth_m") = 0.4, ::py::arg("max_depth_m") = 4.0,
          "the HandTracker's default options (measured best by amb eval hand-model and tracking)");

    ::py::class_<PyHandTracker>(m, "HandTracker", "firmware_host's hand model and tracker (Sec. 4.2.3)")
        .def(::py::init([](const amb_intrinsics &camera, double min_depth_m, double max_depth_m, const ::py::kwargs &options) {
                 return new PyHandTracker(camera, min_depth_m, max_depth_m, options);
             }),
             ::py::arg("camera"), ::py::arg("min_depth_m") = 0.4, ::py::arg("max_depth_m") = 4.0)
        .def_static("from_models", [](const std::string &robot_file, const std::string &folder_path,
                                      const std::string &overrides) {
            host::RobotConfig robot;
            raise(host::load_robot_config(robot_file, robot));
            host::BehaviourSettings settings;
            raise(host::read_behaviour_settings(robot, overrides, settings));
            host::ModelsFolder folder;
            raise(folder.open(folder_path, true));
            host::LayerRecord record;
            raise(folder.finished("hand_model", record));
            const host::CameraConfig &k = robot.camera;
            const amb_intrinsics camera{k.fx, k.fy, k.cx, k.cy, k.width, k.height};
            const host::HandTrackerConfig config = host::hand_tracker_config(robot, camera, settings.hand_model);
            std::unique_ptr<host::HandTracker> tracker;
            raise(host::load_hand_tracker(folder, record, config, tracker));
            return new PyHandTracker(config, std::move(tracker));
        }, ::py::arg("robot_file"), ::py::arg("folder"), ::py::arg("overrides") = "",
           "the hand model a chain's hand_model layer left in its models folder, tracking on from where it ended "
           "(the robot description's settings, with overrides as amb run takes them, and its camera)")
        .def("start", &PyHandTracker::start, ::py::arg("depth_mm"), ::py::arg("rgb"), ::py::arg("hand_rect"),
             "the 3D box from the hand's 2D box (u_min, v_min, u_max, v_max) and the model from this frame")
        .def("track", &PyHandTracker::track, ::py::arg("depth_mm"), ::py::arg("rgb") = ::py::none(),
             ::py::arg("time_s") = 0.0, "aligns the model with the frame; False when the hand is lost")
        .def("merge_if_turned", &PyHandTracker::merge_if_turned, "merges once the model turned by phi_model")
        .def("merge", &PyHandTracker::merge, "merges the last aligned frame now")
        .def("mark_places", &PyHandTracker::mark_places,
             "each surfel's place becomes where the current pose puts it (it was where it was seen when made)")
        .def("observe_left_behind", &PyHandTracker::observe_left_behind, ::py::arg("depth_mm"), ::py::arg("tolerance_m") = 0.003,
             "counts the frame just tracked as showing, per surfel, that it stayed at its place or followed the hand")
        .def("remove_left_behind", &PyHandTracker::remove_left_behind,
             "removes the surfels the observed frames showed staying behind, clears the counts; returns how many")
        .def_property("T_cam_model", [](PyHandTracker &t) { return eigen_transform_out(t.tracker().T_cam_model()); },
                      [](PyHandTracker &t, const DoubleArray &T) {
                          const auto m = transform_in(T, "T_cam_model");
                          t.tracker().set_pose(Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m.data()));
                      })
        .def_property_readonly("T_cam_hand", [](PyHandTracker &t) {
            return eigen_transform_out(t.tracker().T_cam_model() * t.tracker().T_model_hand());
        }, "the hand frame (the first view's centroid, its camera's axes) in the camera: what the behaviours see")
        .def_property_readonly("T_model_hand", [](PyHandTracker &t) { return eigen_transform_out(t.tracker().T_model_hand()); })
        .def_property_readonly("options", [](const PyHandTracker &t) { return config_out(t.config()); })
        .def_property_readonly("merges", [](PyHandTracker &t) { return t.tracker().merges(); })
        .def_property_readonly("largest_cloud", [](PyHandTracker &t) { return t.tracker().largest_cloud(); },
                               "the most points one frame's cloud has held (of options' max_points)")
        .def_property_readonly("last_alignment", [](PyHandTracker &t) {
            const amb_icp_result &r = t.tracker().last_alignment();
            ::py::dict d;
            d["residual_m"] = r.residual_m, d["inliers"] = r.inliers, d["visible"] = r.visible;
            d["iterations"] = r.iterations, d["converged"] = r.converged != 0, d["lost"] = r.lost != 0;
            return d;
        })
        .def_property_readonly("box", [](PyHandTracker &t) { return t.tracker().box(); })
        .def_property_readonly("surfels", [](PyHandTracker &t) { return amb_surfel_model_count(t.tracker().model()); })
        .def_property_readonly("positions", [](::py::object self) {
            const amb_surfel_model *s = me(self).tracker().model();
            return view(self, amb_surfel_model_positions(s), amb_surfel_model_count(s), 3);
        })
        .def_property_readonly("normals", [](::py::object self) {
            const amb_surfel_model *s = me(self).tracker().model();
            return view(self, amb_surfel_model_normals(s), amb_surfel_model_count(s), 3);
        })
        .def_property_readonly("radii", [](::py::object self) {
            const amb_surfel_model *s = me(self).tracker().model();
            return view(self, amb_surfel_model_radii(s), amb_surfel_model_count(s), 1);
        })
        .def_property_readonly("colours", [](::py::object self) {
            const amb_surfel_model *s = me(self).tracker().model();
            return view(self, amb_surfel_model_colours(s), amb_surfel_model_count(s), 3);
        })
        .def_property_readonly("confirmations", [](::py::object self) {
            const amb_surfel_model *s = me(self).tracker().model();
            return view(self, amb_surfel_model_confirmations(s), amb_surfel_model_count(s), 1);
        })
        .def_property_readonly("cloud_points", [](::py::object self) {
            const amb_cloud *c = me(self).tracker().cloud();
            return view(self, amb_cloud_points(c), amb_cloud_size(c), 3);
        })
        .def_property_readonly("cloud_normals", [](::py::object self) {
            const amb_cloud *c = me(self).tracker().cloud();
            return view(self, amb_cloud_normals(c), amb_cloud_size(c), 3);
        })
        .def_property_readonly("cloud_pixels", [](::py::object self) {
            const amb_cloud *c = me(self).tracker().cloud();
            return view(self, amb_cloud_pixels(c), amb_cloud_size(c), 1);
        })
        .def("set_model", [](PyHandTracker &t, const FloatArray &positions, const FloatArray &normals, const FloatArray &radii,
                             const ::py::array_t<uint8_t, ::py::array::c_style | ::py::array::forcecast> &colours,
                             const ::py::array_t<int32_t, ::py::array::c_style | ::py::array::forcecast> &confirmations) {
            const ::py::ssize_t n = radii.size();
            if (positions.size() != 3 * n || normals.size() != 3 * n || colours.size() != 3 * n || confirmations.size() != n)
                amb::py::invalid_argument("set_model: positions, normals, colours (n, 3) and radii, confirmations (n)");
            amb_surfel_model *s = t.tracker().model();
            check(amb_surfel_model_set(s, static_cast<int32_t>(n), positions.data(), normals.data(), radii.data(),
                                       colours.data(), confirmations.data()),
                  amb_surfel_model_last_error(s));
        }, ::py::arg("positions"), ::py::arg("normals"), ::py::arg("radii"), ::py::arg("colours"), ::py::arg("confirmations"),
           "replaces the model (e.g. one read from a file, or a subset)")
        .def_property_readonly("memory_bytes", [](PyHandTracker &t) {
            const auto &c = t.config();
            return amb_cloud_bytes_required(&c.cloud) + amb_icp_bytes_required(&c.icp) + amb_surfel_model_bytes_required(&c.surfels);
        });
}

}  // namespace amb::py
