// host.cpp: the hand-finding behaviours of firmware_host (Sec. 4.2.1-4.2.2) run from Python, over a Robot and
// a Camera that Python implements (the harness's simulated robot) or that C++ does (amb_core.Camera: the
// OpenNI2 camera, openni2.cpp).
//
// A Python robot has joint_count(), joint_name(j), command_positions(targets, speeds) (raising on a refused
// command), read_positions() -> (positions, time_s) and wait_until_settled(timeout_s) -> bool; a Python
// camera has intrinsics() -> (fx, fy, cx, cy, width, height) and grab() -> (rgb uint8 (h, w, 3), time_s,
// index). The behaviours run with the GIL held, since they call back into Python on every frame.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "centre_hand.hpp"
#include "locate_hand_with_wave.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using host::Status;

Status python_failure(const char *what, const ::py::error_already_set &e) {
    return Status::error(Status::Code::device_error, std::string(what) + ": " + e.what());
}

class PythonRobot : public host::Robot {
public:
    explicit PythonRobot(::py::object impl) : impl_(std::move(impl)) {}
    std::size_t joint_count() const override { return impl_.attr("joint_count")().cast<std::size_t>(); }
    std::string joint_name(std::size_t joint) const override { return impl_.attr("joint_name")(joint).cast<std::string>(); }
    Status command_positions(const double *targets, const double *speeds) override {
        const std::size_t n = joint_count();
        try {
            impl_.attr("command_positions")(std::vector<double>(targets, targets + n), std::vector<double>(speeds, speeds + n));
        } catch (const ::py::error_already_set &e) {
            return Status::error(Status::Code::out_of_limits, std::string("command refused: ") + e.what());
        }
        return Status::ok();
    }
    Status read_positions(double *positions, double *time_s) override {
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
    Status wait_until_settled(double timeout_s) override {
        try {
            if (impl_.attr("wait_until_settled")(timeout_s).cast<bool>()) return Status::ok();
        } catch (const ::py::error_already_set &e) {
            return python_failure("wait_until_settled", e);
        }
        return Status::error(Status::Code::timeout, "the joints did not settle");
    }

private:
    ::py::object impl_;
};

// The robot a behaviour drives: one built in C++ (an amb_core.Robot such as SimulatedEposRobot, epos.cpp)
// as it is, any other object through PythonRobot.
class RobotArgument {
public:
    explicit RobotArgument(::py::object robot) {
        if (::py::isinstance<host::Robot>(robot)) native_ = robot.cast<host::Robot *>();
        else python_ = std::make_unique<PythonRobot>(std::move(robot));
    }
    host::Robot &robot() { return native_ ? *native_ : *python_; }

private:
    host::Robot *native_ = nullptr;
    std::unique_ptr<PythonRobot> python_;
};

class PythonCamera : public host::Camera {
public:
    explicit PythonCamera(::py::object impl) : impl_(std::move(impl)) {
        const auto k = impl_.attr("intrinsics")().cast<std::tuple<double, double, double, double, int, int>>();
        intrinsics_ = {std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), std::get<4>(k), std::get<5>(k)};
    }
    amb_intrinsics intrinsics() const override { return intrinsics_; }
    Status grab(host::Frame &frame, double) override {
        try {
            const ::py::tuple grabbed = impl_.attr("grab")();
            rgb_ = grabbed[0].cast<::py::array_t<std::uint8_t, ::py::array::c_style | ::py::array::forcecast>>();
            if (rgb_.ndim() != 3 || rgb_.shape(0) != intrinsics_.height || rgb_.shape(1) != intrinsics_.width || rgb_.shape(2) != 3)
                return Status::error(Status::Code::device_error, "grab: rgb must be (height, width, 3) uint8");
            frame.rgb = rgb_.data();
            frame.depth_mm = nullptr;
            frame.width = intrinsics_.width;
            frame.height = intrinsics_.height;
            frame.time_s = grabbed[1].cast<double>();
            frame.index = grabbed[2].cast<std::uint64_t>();
        } catch (const ::py::error_already_set &e) {
            return python_failure("grab", e);
        }
        return Status::ok();
    }
    std::uint64_t dropped_frames() const override { return 0; }

private:
    ::py::object impl_;
    amb_intrinsics intrinsics_{};
    ::py::array_t<std::uint8_t> rgb_;  // keeps the pixels of the latest frame alive
};

// The camera a behaviour sees: one built in C++ (an amb_core.Camera such as OpenNI2Camera) as it is, any
// other object through PythonCamera.
class CameraArgument {
public:
    explicit CameraArgument(::py::object camera) {
        if (::py::isinstance<host::Camera>(camera)) native_ = camera.cast<host::Camera *>();
        else python_ = std::make_unique<PythonCamera>(std::move(camera));
    }
    host::Camera &camera() { return native_ ? *native_ : *python_; }

private:
    host::Camera *native_ = nullptr;
    std::unique_ptr<PythonCamera> python_;
};

void check(const Status &status) {
    if (!status) throw std::runtime_error(status.message());
}

// The configuration from keyword values: the robot's limits and speeds, the wave, the centring joints.
host::LocateHandConfig locate_config(host::Camera &camera, const ::py::dict &c) {
    host::LocateHandConfig config;
    config.episode.camera = camera.intrinsics();
    config.episode.camera_rate_hz = c["camera_rate_hz"].cast<double>();
    for (const auto &range : c["limits"].cast<std::vector<std::pair<double, double>>>())
        config.episode.limits.push_back({range.first, range.second});
    config.episode.max_speeds_rad_s = c["max_speeds_rad_s"].cast<std::vector<double>>();
    config.episode.search_radius_px = c["search_radius_px"].cast<int>();
    config.episode.subpixel = c["subpixel"].cast<bool>() ? AMB_FLOW_SUBPIXEL_EQUIANGULAR : AMB_FLOW_SUBPIXEL_NONE;
    config.episode.still_margin = c["still_margin"].cast<int>();
    config.episode.lambda_hand = c["lambda_hand"].cast<double>();
    config.episode.normalise_brightness = c["normalise_brightness"].cast<bool>();
    config.episode.smoothing_frames = c["smoothing_frames"].cast<int>();
    config.wave.joint = c["wave_joint"].cast<std::size_t>();
    config.wave.amplitude_rad = c["amplitude_rad"].cast<double>();
    config.wave.frequency_hz = c["frequency_hz"].cast<double>();
    config.wave.cycles = c["cycles"].cast<double>();
    config.wave.hold_s = c["hold_s"].cast<double>();
    config.wave.settle_s = c["settle_s"].cast<double>();
    config.second_frequency_hz = c["second_frequency_hz"].cast<double>();
    config.second_amplitude_rad = c["second_amplitude_rad"].cast<double>();
    return config;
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

    m.def("locate_hand_with_wave", [](::py::object robot, ::py::object camera, const ::py::dict &config) {
        RobotArgument r(robot);
        CameraArgument camera_argument(camera);
        host::Camera &c = camera_argument.camera();
        std::unique_ptr<host::LocateHandWithWave> locate;
        check(host::LocateHandWithWave::create(locate_config(c, config), locate));
        host::HandLocation location;
        check(locate->locate(r.robot(), c, location));
        return location_dict(location);
    }, ::py::arg("robot"), ::py::arg("camera"), ::py::arg("config"),
       "LocateHandWithWave (Sec. 4.2.1) over a Python robot and camera; a dict of the outcome, box and NCC maps");

    m.def("centre_hand", [](::py::object robot, ::py::object camera, const ::py::dict &config) {
        RobotArgument r(robot);
        CameraArgument camera_argument(camera);
        host::Camera &c = camera_argument.camera();
        host::CentreHandConfig centre;
        centre.locate = locate_config(c, config);
        centre.jacobian.camera = c.intrinsics();
        centre.jacobian.joints = config["centring_joints"].cast<std::vector<std::size_t>>();
        centre.jacobian.limits = centre.locate.episode.limits;
        centre.jacobian.max_speeds_rad_s = centre.locate.episode.max_speeds_rad_s;
        centre.jacobian.step_rad = config["exploratory_step_rad"].cast<double>();
        centre.gain = config["gain"].cast<double>();
        centre.epsilon_hand_px = config["epsilon_hand_px"].cast<double>();
        centre.max_iterations = config["max_iterations"].cast<int>();
        std::unique_ptr<host::CentreHand> behaviour;
        check(host::CentreHand::create(centre, behaviour));
        host::CentringResult result;
        check(behaviour->run(r.robot(), c, result));
        ::py::dict d;
        d["centred"] = result.centred;
        d["reason"] = result.reason;
        ::py::list path;
        for (const auto &location : result.locations) path.append(location_dict(location));
        d["locations"] = path;
        d["iterations"] = result.iterations.size();
        return d;
    }, ::py::arg("robot"), ::py::arg("camera"), ::py::arg("config"),
       "CentreHand (Algorithm 1) over a Python robot and camera; the dict has every location of the centring path");
}

}  // namespace amb::py
