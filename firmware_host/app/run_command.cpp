// run_command.cpp: amb-host run: the chain of model building (chain/chain.hpp) on the robot, its joints
// EPOS drives over SocketCAN, its head camera a Kinect through OpenNI2.
//
// The program is one thread. The EposRobot's master cycle runs inside its calls; the camera waits for
// frames in slices that serve the bus (ServedCamera). The clock is the monotonic clock, or with --lockstep
// a simulator's (can/lockstep_clock.hpp: the simulated drives and camera pace the host). Progress goes to
// standard error, one line per step and one a second while frames come. SIGINT or SIGTERM stops the running layer at its next frame, quick-
// stops every joint, and keeps what the finished layers wrote. Exit codes: 0 the chain finished, 1 it
// did not (the reason is printed), 2 a usage error.

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "config/robot_config.hpp"
#include "devices/can/bus_clock.hpp"
#include "devices/can/can_bus.hpp"
#include "devices/can/lockstep_clock.hpp"
#include "chain.hpp"
#include "commands.hpp"
#include "devices/epos/epos_robot.hpp"
#include "openni2_camera.hpp"
#include "inherited_socket.hpp"
#include "served_camera.hpp"

namespace amb::host::app {
namespace {

constexpr const char *usage =
    "usage: amb-host run --robot FILE --can IFACE --camera URI --out DIR [--layers LIST] [--resume]\n"
    "                    [--set TABLE.KEY=VALUE ...] [--lockstep fd:N]\n"
    "  --robot FILE    the robot description (TOML) with its [behaviours] tables\n"
    "  --can IFACE     the SocketCAN interface of the EPOS drives (can0), or fd:N, an inherited\n"
    "                  SOCK_SEQPACKET socket carrying struct can_frame (simulated drives)\n"
    "  --camera URI    the OpenNI2 device: \"\" the first Kinect, a recording (.oni), amb-fixture:FOLDER\n"
    "  --out DIR       the models folder: every layer's files and run.jsonl\n"
    "  --layers LIST   the layers to run, comma-separated (find_hand,centre,hand_model,kinematics; all)\n"
    "  --resume        reuse the layers of DIR's run.jsonl that finished with unchanged inputs\n"
    "  --set T.K=V     a [behaviours.T] key K for this run, V in TOML (--set hand_model.turn_rad=1.2)\n"
    "  --lockstep fd:N the clock of a simulator on an inherited SOCK_SEQPACKET socket: its simulated\n"
    "                  drives and camera pace the host (a simulated robot served as devices)\n";

volatile std::sig_atomic_t stop_signal = 0;

void on_signal(int signal) { stop_signal = signal; }

class StderrMonitor : public ChainMonitor {
public:
    void progress(const std::string &layer, const std::string &message) override {
        std::fprintf(stderr, "amb-host run: [%s] %s\n", layer.c_str(), message.c_str());
    }
    bool stop_requested() override { return stop_signal != 0; }
};

std::vector<std::string> split(const std::string &text) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
        parts.push_back(text.substr(start, comma - start));
    parts.push_back(text.substr(start));
    return parts;
}

// "TABLE.KEY=VALUE" as TOML; false when it is not of that form.
bool setting_toml(const std::string &setting, std::string &toml) {
    const std::size_t dot = setting.find('.'), equals = setting.find('=');
    if (dot == std::string::npos || equals == std::string::npos || dot == 0 || equals < dot + 2 ||
        equals + 1 == setting.size())
        return false;
    toml += "[" + setting.substr(0, dot) + "]\n" + setting.substr(dot + 1, equals - dot - 1) + " = " +
            setting.substr(equals + 1) + "\n";
    return true;
}

// "fd:N" of an option: an inherited, open SOCK_SEQPACKET socket.
Status inherited_socket(const char *option, const std::string &value, int &fd) {
    const std::string what = std::string(option) + " " + value;
    if (value.rfind("fd:", 0) != 0) return Status::error(Status::Code::invalid_argument, what + ": fd:N expected");
    return app::inherited_socket(what, value.substr(3), fd);
}

// The CAN bus: a SocketCAN interface, or fd:N, a socketpair end the parent process handed over.
Status open_bus(const std::string &name, can::CanBus &bus) {
    if (name.rfind("fd:", 0) != 0) return can::CanBus::open_socketcan(name, bus);
    int fd = -1;
    if (Status s = inherited_socket("--can", name, fd); !s) return s;
    bus = can::CanBus::adopt_socket(fd);
    return Status::ok();
}

int failed(const Status &s) {
    std::fprintf(stderr, "amb-host run: %s\n", s.message().c_str());
    return exit_failure;
}

}  // namespace

int run_run(int argc, char **argv) {
    std::string robot_file, can_name, out, lockstep;
    OpenNI2CameraConfig camera_config;
    bool camera_given = false;
    ChainOptions options;
    for (int i = 1; i < argc; ++i) {
        const std::string option = argv[i];
        if (option == "--help" || option == "-h") return std::fputs(usage, stdout), exit_ok;
        if (option == "--resume") {
            options.resume = true;
            continue;
        }
        if (i + 1 >= argc) return std::fprintf(stderr, "amb-host run: %s needs a value\n%s", argv[i], usage), exit_usage;
        const std::string value = argv[++i];
        if (option == "--robot") robot_file = value;
        else if (option == "--can") can_name = value;
        else if (option == "--camera") camera_config.uri = value, camera_given = true;
        else if (option == "--out") out = value;
        else if (option == "--lockstep") lockstep = value;
        else if (option == "--layers") options.layers = split(value);
        else if (option == "--set" && setting_toml(value, options.overrides_toml)) continue;
        else return std::fprintf(stderr, "amb-host run: bad option '%s %s'\n%s", option.c_str(), value.c_str(), usage), exit_usage;
    }
    if (robot_file.empty() || can_name.empty() || !camera_given || out.empty())
        return std::fprintf(stderr, "amb-host run: --robot, --can, --camera and --out are needed\n%s", usage), exit_usage;

    RobotConfig config;
    if (Status s = load_robot_config(robot_file, config); !s) return failed(s);
    BehaviourSettings settings;  // checked before any device is touched
    if (Status s = read_behaviour_settings(config, options.overrides_toml, settings); !s) return failed(s);
    can::CanBus bus;
    if (Status s = open_bus(can_name, bus); !s) return failed(s);
    can::MonotonicClock monotonic;
    can::LockstepClock simulator;
    if (!lockstep.empty()) {
        int fd = -1;
        if (Status s = inherited_socket("--lockstep", lockstep, fd); !s) return failed(s);
        if (Status s = simulator.open(fd); !s) return failed(s);
    }
    can::BusClock &clock = lockstep.empty() ? static_cast<can::BusClock &>(monotonic) : simulator;
    epos::EposRobot robot(config, bus, clock);
    std::fprintf(stderr, "amb-host run: starting the drives on %s\n", can_name.c_str());
    if (Status s = robot.start(); !s) return failed(s);
    std::unique_ptr<OpenNI2Camera> camera;
    camera_config.playback_speed = 1.0f;
    if (Status s = OpenNI2Camera::open(camera_config, camera); !s) return failed(s);
    ServedCamera served(*camera, robot, clock, lockstep.empty() ? nullptr : &simulator);

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    StderrMonitor monitor;
    ChainResult result;
    const Status ran = run_chain(robot, served, config, out, options, monitor, result);
    if (!ran || !result.ok) {
        robot.quick_stop(stop_signal ? std::string("stopped by signal ") + std::to_string(stop_signal) : "the chain stopped");
        robot.run_until(clock.now_s() + 0.1);  // the quick stop goes out on the bus
    }
    if (!simulator.error().empty()) std::fprintf(stderr, "amb-host run: %s\n", simulator.error().c_str());
    if (!ran) return failed(ran);
    for (const LayerRecord &r : result.records)
        std::printf("%-11s %-6s %s\n", r.layer.c_str(), r.reused ? "reused" : (r.ok ? "ok" : "failed"), r.reason.c_str());
    if (!result.ok) {
        std::fprintf(stderr, "amb-host run: %s failed: %s; the finished layers' files are kept in %s\n",
                     result.failed_layer.c_str(), result.reason.c_str(), out.c_str());
        return exit_failure;
    }
    std::printf("models in %s\n", out.c_str());
    return exit_ok;
}

}  // namespace amb::host::app
