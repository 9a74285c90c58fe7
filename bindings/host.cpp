// host.cpp: the hand-finding behaviours of firmware_host (Sec. 4.2.1-4.2.2) run from Python over a Robot
// and a Camera (python_devices.hpp), configured by a robot description's [behaviours] tables as the chain
// configures them (chain/layer_configs.hpp), with the maps behind their answers for the figures.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "config/robot_config.hpp"
#include "behaviour_settings.hpp"
#include "centre_hand.hpp"
#include "layer_configs.hpp"
#include "locate_hand_with_wave.hpp"
#include "python_devices.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using host::Status;

// The robot description and its behaviour settings with overrides (TOML text) merged over them.
struct Described {
    host::RobotConfig robot;
    host::BehaviourSettings settings;
};

Described described(const std::string &robot_file, const std::string &overrides) {
    Described d;
    raise(host::load_robot_config(robot_file, d.robot));
    raise(host::read_behaviour_settings(d.robot, overrides, d.settings));
    return d;
}

const char *outcome_name(host::HandLocationOutcome outcome) {
    switch (outcome) {
    case host::HandLocationOutcome::found: return "found";
    case host::HandLocationOutcome::ambiguous: return "ambiguous";
    default: return "not_found";
    }
}

::py::dict location_dict(const host::HandLocation &location) {
    ::py::dict d;
    d["outcome"] = outcome_name(location.outcome);
    d["reason"] = location.reason;
    d["box"] = ::py::make_tuple(location.box.x, location.box.y, location.box.width, location.box.height);
    d["centre"] = ::py::make_tuple(location.x, location.y);
    d["blocks"] = location.blocks;
    ::py::list episodes;
    for (const auto &e : location.episodes) {
        ::py::dict episode;
        // The signal the episode was correlated with (amb_wave_signal), for amb_core.WaveDetector.ncc_curve.
        episode["frequency_hz"] = e.signal.frequency_hz;
        episode["start_time_s"] = e.signal.start_time_s;
        episode["cycles"] = e.signal.cycles;
        episode["delays"] = e.signal.delays;
        episode["amplitude_rad"] = e.motion.amplitude_rad;
        episode["frames"] = e.frames;
        const std::vector<::py::ssize_t> shape{e.blocks_y, e.blocks_x};
        episode["ncc_x"] = ::py::array_t<float>(shape, e.ncc_x.data());
        episode["ncc_y"] = ::py::array_t<float>(shape, e.ncc_y.data());
        episode["labels"] = ::py::array_t<std::int32_t>(shape, e.labels.data());
        ::py::list components;
        for (const auto &c : e.components)
            components.append(::py::make_tuple(c.blocks, ::py::make_tuple(c.box.x, c.box.y, c.box.width, c.box.height)));
        episode["components"] = components;
        episodes.append(episode);
    }
    d["episodes"] = episodes;
    return d;
}

}  // namespace

void bind_host(::py::module_ &m) {
    ::py::class_<host::Camera>(m, "Camera", "A camera implemented in C++ (firmware_host/include/amb/host/camera.hpp)");

    m.def("locate_hand_with_wave", [](::py::object robot, ::py::object camera, const std::string &robot_file,
                                      const std::string &overrides) {
        RobotArgument r(robot);
        CameraArgument camera_argument(camera);
        host::Camera &c = camera_argument.camera();
        const Described d = described(robot_file, overrides);
        std::unique_ptr<host::LocateHandWithWave> locate;
        raise(host::LocateHandWithWave::create(host::locate_hand_config(d.robot, c.intrinsics(), d.settings.find_hand), locate));
        host::HandLocation location;
        raise(locate->locate(r.robot(), c, location));
        return location_dict(location);
    }, ::py::arg("robot"), ::py::arg("camera"), ::py::arg("robot_file"), ::py::arg("overrides") = "",
       "LocateHandWithWave (Sec. 4.2.1) as the robot description configures it; a dict of the outcome, box and NCC maps");

    m.def("centre_hand", [](::py::object robot, ::py::object camera, const std::string &robot_file,
                            const std::string &overrides) {
        RobotArgument r(robot);
        CameraArgument camera_argument(camera);
        host::Camera &c = camera_argument.camera();
        const Described d = described(robot_file, overrides);
        std::unique_ptr<host::CentreHand> behaviour;
        raise(host::CentreHand::create(host::centre_hand_config(d.robot, c.intrinsics(), d.settings), behaviour));
        host::CentringResult result;
        raise(behaviour->run(r.robot(), c, result));
        ::py::dict out;
        out["centred"] = result.centred;
        out["reason"] = result.reason;
        ::py::list path;
        for (const auto &location : result.locations) path.append(location_dict(location));
        out["locations"] = path;
        out["iterations"] = result.iterations.size();
        return out;
    }, ::py::arg("robot"), ::py::arg("camera"), ::py::arg("robot_file"), ::py::arg("overrides") = "",
       "CentreHand (Algorithm 1) as the robot description configures it; the dict has every location of the centring path");
}

}  // namespace amb::py
