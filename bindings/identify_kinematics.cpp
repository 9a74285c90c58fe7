// identify_kinematics.cpp: Python face of the IdentifyKinematics behaviour (Sec. 4.2.4) and the model's
// files, so that the simulator drives the onboard code frame by frame.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "amb/amb.h"
#include "arrays.hpp"
#include "behaviours/identify_kinematics.hpp"
#include "models/dh_table.hpp"
#include "models/model_json.hpp"
#include "models/urdf.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using Array = DoubleArray;
using amb::host::IdentifyKinematics;
using amb::host::IdentifyKinematicsConfig;

Array vector_out(const std::vector<double> &v) { return amb::py::vector_out(v.data(), v.size()); }

class PyIdentifyKinematics {
public:
    // joints: dicts with name, group, lower, upper, max_speed (robot order).
    PyIdentifyKinematics(const std::string &robot, const std::vector<::py::dict> &joints, const Array &initial,
                         const ::py::dict &settings) {
        IdentifyKinematicsConfig config;
        config.robot = robot;
        for (const ::py::dict &j : joints) {
            amb::host::JointConfig c;
            c.name = j["name"].cast<std::string>();
            c.group = j["group"].cast<std::string>();
            c.limits = {j["lower"].cast<double>(), j["upper"].cast<double>()};
            c.max_speed_rad_s = j["max_speed"].cast<double>();
            config.joints.push_back(c);
        }
        for (auto item : settings) {
            const std::string key = item.first.cast<std::string>();
            const ::py::handle value = item.second;
            if (key == "sweep_fraction") config.sweep_fraction = value.cast<double>();
            else if (key == "max_sweep") config.max_sweep = value.cast<double>();
            else if (key == "limit_margin") config.limit_margin = value.cast<double>();
            else if (key == "speed_fraction") config.speed_fraction = value.cast<double>();
            else if (key == "max_sweep_speed") config.max_sweep_speed = value.cast<double>();
            else if (key == "min_span_fraction") config.min_span_fraction = value.cast<double>();
            else if (key == "max_gain_error") config.max_gain_error = value.cast<double>();
            else if (key == "min_rotation_rad") config.min_rotation_rad = value.cast<double>();
            else if (key == "max_attempts") config.max_attempts = value.cast<int>();
            else if (key == "reference_frames") config.reference_frames = value.cast<int>();
            else if (key == "max_lost_frames") config.max_lost_frames = value.cast<int>();
            else if (key == "max_poses_per_sweep") config.max_poses_per_sweep = value.cast<int>();
            else amb::py::invalid_argument("IdentifyKinematics: unknown setting '" + key + "'");
        }
        std::vector<double> start(initial.data(), initial.data() + initial.size());
        raise(IdentifyKinematics::make(config, start, behaviour_));
    }

    // Returns (targets, max_speeds) when a move starts, else None.
    ::py::object observe(double time_s, ::py::object T_cam_hand, const Array &readings, bool settled, bool converged) {
        amb::host::HandObservation hand;
        hand.time_s = time_s;
        hand.visible = !T_cam_hand.is_none();
        hand.converged = hand.visible && converged;
        if (hand.visible) {
            hand.T_cam_hand = transform_in(T_cam_hand.cast<Array>(), "T_cam_hand");
        }
        const std::vector<double> q = vector_in(readings, static_cast<std::size_t>(readings.size()), "readings");
        IdentifyKinematics::Command command;
        if (!behaviour_->observe(hand, q, settled, command)) return ::py::none();
        return ::py::make_tuple(vector_out(command.targets), vector_out(command.max_speeds));
    }

    std::string progress() const {
        switch (behaviour_->progress()) {
        case IdentifyKinematics::Progress::running: return "running";
        case IdentifyKinematics::Progress::done: return "done";
        default: return "failed";
        }
    }

    std::string error() const { return behaviour_->status().message(); }

    ::py::tuple home_command() const {
        const IdentifyKinematics::Command c = behaviour_->home_command();
        return ::py::make_tuple(vector_out(c.targets), vector_out(c.max_speeds));
    }

    // One dict per identified joint (robot order of identification).
    ::py::list joints() const {
        ::py::list out;
        for (const amb::host::JointIdentification &id : behaviour_->joints()) {
            ::py::dict d;
            d["name"] = id.name;
            d["attempts"] = id.attempts;
            d["fit"] = id.fit;
            d["endpoints"] = id.endpoints;
            d["reading_span"] = id.reading_span;
            out.append(d);
        }
        return out;
    }

    std::string model_json() const { return amb::host::model_to_json(model()); }
    void write_model(const std::string &json_path, const std::string &dh_path, const std::string &urdf_path) const {
        raise(amb::host::write_model_json(model(), json_path));
        raise(amb::host::write_dh_table(model(), dh_path));
        raise(amb::host::write_urdf(model(), urdf_path));
    }

private:
    const amb::host::KinematicModel &model() const {
        if (behaviour_->progress() != IdentifyKinematics::Progress::done)
            throw BindingError(ErrorKind::fault, "IdentifyKinematics: the model is not complete (" + progress() + ")");
        return behaviour_->model();
    }
    std::unique_ptr<IdentifyKinematics> behaviour_;
};

}  // namespace

void bind_identify_kinematics(::py::module_ &m) {
    ::py::class_<PyIdentifyKinematics>(m, "IdentifyKinematics",
                                       "the behaviour that sweeps each joint and builds the kinematic model")
        .def(::py::init<const std::string &, const std::vector<::py::dict> &, const Array &, const ::py::dict &>(),
             ::py::arg("robot"), ::py::arg("joints"), ::py::arg("initial_readings"), ::py::arg("settings") = ::py::dict())
        .def("observe", &PyIdentifyKinematics::observe, ::py::arg("time_s"), ::py::arg("T_cam_hand"),
             ::py::arg("readings"), ::py::arg("settled"), ::py::arg("converged") = true,
             "one camera frame (T_cam_hand None: not tracked; converged False: tracked by an alignment that did "
             "not converge, not measured with); returns (targets, max_speeds) or None")
        .def_property_readonly("progress", &PyIdentifyKinematics::progress)
        .def_property_readonly("error", &PyIdentifyKinematics::error)
        .def("home_command", &PyIdentifyKinematics::home_command)
        .def_property_readonly("joints", &PyIdentifyKinematics::joints)
        .def("model_json", &PyIdentifyKinematics::model_json)
        .def("write_model", &PyIdentifyKinematics::write_model, ::py::arg("json_path"), ::py::arg("dh_path"),
             ::py::arg("urdf_path"), "the model's JSON, DH table (CSV) and URDF, each written atomically");
}

}  // namespace amb::py
