// chain.cpp: the layers in order, each reused (--resume) or run, with its record written after it.
#include "chain.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include <sys/resource.h>

#include "layer_configs.hpp"
#include "layers.hpp"

namespace amb::host {
namespace {

// The camera as the layers see it: every grab first asks the monitor whether to stop, and every second of
// frames reports what the layer is doing.
class MonitoredCamera : public Camera {
public:
    MonitoredCamera(Camera &inner, ChainMonitor &monitor, double rate_hz)
        : inner_(inner), monitor_(monitor), report_every_(std::max(1, static_cast<int>(rate_hz))) {}

    amb_intrinsics intrinsics() const override { return inner_.intrinsics(); }
    std::uint64_t dropped_frames() const override { return inner_.dropped_frames(); }
    Status grab(Frame &frame, double timeout_s) override {
        if (monitor_.stop_requested()) return Status::error(Status::Code::fault, "stopped on request");
        const Status s = inner_.grab(frame, timeout_s);
        if (s && ++frames_ % report_every_ == 0)
            monitor_.progress(layer_, step_ + ", frame " + std::to_string(frames_));
        return s;
    }

    void start_layer(const std::string &layer) {
        layer_ = layer;
        step_.clear();
        frames_ = 0;
    }
    void set_step(const std::string &step) {
        step_ = step;
        monitor_.progress(layer_, step);
    }
    long frames() const { return frames_; }

private:
    Camera &inner_;
    ChainMonitor &monitor_;
    int report_every_;
    std::string layer_, step_;
    long frames_ = 0;
};

// What every layer's result depends on of the robot description besides its own table.
std::string robot_text(const RobotConfig &robot) {
    std::ostringstream out;
    out.precision(17);
    const CameraConfig &k = robot.camera;
    out << robot.name << ' ' << k.width << ' ' << k.height << ' ' << k.fx << ' ' << k.fy << ' ' << k.cx << ' '
        << k.cy << ' ' << k.rate_hz << ' ' << k.depth_min_m << ' ' << k.depth_max_m << ' ' << robot.wrist_joint << '\n';
    for (const JointConfig &j : robot.joints)
        out << j.name << ' ' << j.group << ' ' << joint_type_name(j.type) << ' ' << j.limits.lower_rad << ' '
            << j.limits.upper_rad << ' ' << j.max_speed_rad_s << ' ' << j.homing_uncertainty_rad << '\n';
    return out.str();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The process's peak resident set so far (Linux gives ru_maxrss in KiB), 0 when it cannot be read.
std::uint64_t peak_resident_bytes() {
    rusage usage{};
    return getrusage(RUSAGE_SELF, &usage) == 0 ? static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u : 0u;
}

// Moves every joint to readings (a finished layer's end, before the next layer runs after --resume).
Status return_to(Robot &robot, const RobotConfig &config, const std::vector<double> &readings) {
    if (readings.size() != robot.joint_count())
        return Status::error(Status::Code::invalid_argument, "the record's readings are not one per joint");
    const std::vector<JointRange> limits = exploratory_limits(config);
    for (std::size_t j = 0; j < readings.size(); ++j)
        if (!limits[j].contains(readings[j]))
            return Status::error(Status::Code::out_of_limits,
                                 "the record puts " + config.joints[j].name + " outside its exploratory limits");
    const std::vector<double> speeds = max_speeds(config);
    if (Status s = robot.command_positions(readings.data(), speeds.data()); !s) return s;
    return robot.wait_until_settled(120.0);
}

const LayerRecord *earlier_record(const ModelsFolder &folder, const std::string &layer) {
    for (const LayerRecord &r : folder.earlier_records())
        if (r.layer == layer) return &r;
    return nullptr;
}

}  // namespace

Status read_readings(Robot &robot, std::vector<double> &readings) {
    readings.assign(robot.joint_count(), 0.0);
    double time_s = 0;
    return robot.read_positions(readings.data(), &time_s);
}

std::unique_ptr<Layer> make_layer(const std::string &name) {
    if (name == "find_hand") return make_find_hand_layer();
    if (name == "centre") return make_centre_layer();
    if (name == "hand_model") return make_hand_model_layer();
    if (name == "kinematics") return make_kinematics_layer();
    return nullptr;
}

Status run_chain(Robot &robot, Camera &camera, const RobotConfig &robot_config, const std::string &folder_path,
                 const ChainOptions &options, ChainMonitor &monitor, ChainResult &result) {
    result = ChainResult{};
    if (robot.joint_count() != robot_config.joints.size())
        return Status::error(Status::Code::invalid_argument,
                             "the robot has " + std::to_string(robot.joint_count()) + " joints, its description " +
                                 std::to_string(robot_config.joints.size()));
    BehaviourSettings settings;
    if (Status s = read_behaviour_settings(robot_config, options.overrides_toml, settings); !s) return s;
    const std::vector<std::string> &all = behaviour_tables();
    for (const std::string &name : options.layers)
        if (std::find(all.begin(), all.end(), name) == all.end())
            return Status::error(Status::Code::invalid_argument,
                                 "no layer named '" + name + "' (find_hand, centre, hand_model, kinematics)");
    auto selected = [&](const std::string &name) {
        return options.layers.empty() || std::find(options.layers.begin(), options.layers.end(), name) != options.layers.end();
    };
    ModelsFolder folder;
    if (Status s = folder.open(folder_path, options.resume); !s) return s;

    MonitoredCamera monitored(camera, monitor, robot_config.camera.rate_hz);
    ChainProducts products;
    LayerContext context{robot, monitored, robot_config, settings, folder, products,
                         [&](const std::string &step) { monitored.set_step(step); }};
    std::string inputs_so_far = robot_text(robot_config);
    std::vector<double> at_readings;  // where the last reused layer left the joints
    bool rerunning = false;
    for (const std::string &name : all) {
        std::unique_ptr<Layer> layer = make_layer(name);
        LayerRecord record;
        record.layer = name;
        record.inputs = digest(inputs_so_far + settings_text(settings, name));
        monitored.start_layer(name);
        const LayerRecord *earlier = earlier_record(folder, name);
        if (!rerunning && options.resume && earlier && earlier->ok && earlier->inputs == record.inputs &&
            folder.intact(*earlier)) {
            if (Status loaded = layer->load(context, *earlier); loaded) {
                record = *earlier;
                record.reused = true;
                result.records.push_back(record);
                at_readings = record.readings;
                for (const auto &[file, hash] : record.outputs) inputs_so_far += name + "/" + file + " " + hash + "\n";
                monitor.progress(name, "reused from the earlier run");
                continue;
            } else {
                monitor.progress(name, "cannot be reused: " + loaded.message());
            }
        }
        rerunning = true;
        if (!selected(name)) continue;
        if (const std::string missing = layer->missing_input(products); !missing.empty())
            return Status::error(Status::Code::invalid_argument,
                                 name + " needs " + missing + ": run that layer before it, or resume a folder where it finished");
        if (!at_readings.empty()) {
            monitored.set_step("returning to where the earlier run left the joints");
            if (Status s = return_to(robot, robot_config, at_readings); !s) return s;
            at_readings.clear();
        }
        double robot_start = 0, robot_end = 0;
        std::vector<double> readings(robot.joint_count());
        robot.read_positions(readings.data(), &robot_start);
        const auto wall_start = std::chrono::steady_clock::now();
        monitor.progress(name, "started");
        Status ran = layer->run(context, record);
        // Every layer ends at rest, so that the next (or a resumed run) starts from known readings.
        if (ran) ran = robot.wait_until_settled(60.0);
        robot.read_positions(readings.data(), &robot_end);
        record.readings = readings;
        record.robot_start_s = robot_start;
        record.robot_time_s = robot_end - robot_start;
        record.wall_time_s = seconds_since(wall_start);
        record.peak_rss_bytes = peak_resident_bytes();
        record.figures["frames"] = monitored.frames();
        record.ok = ran.is_ok();
        if (!ran) record.reason = ran.message();
        result.records.push_back(record);
        if (Status s = folder.write_records(result.records); !s) return s;
        char times[96];
        std::snprintf(times, sizeof times, " (robot %.1f s, wall %.1f s)", record.robot_time_s, record.wall_time_s);
        monitor.progress(name, (record.ok ? "done: " : "failed: ") + record.reason + times);
        if (!record.ok) {
            result.failed_layer = name;
            result.reason = record.reason;
            return Status::ok();
        }
        for (const auto &[file, hash] : record.outputs) inputs_so_far += name + "/" + file + " " + hash + "\n";
    }
    if (Status s = folder.write_records(result.records); !s) return s;
    result.ok = true;
    return Status::ok();
}

}  // namespace amb::host
