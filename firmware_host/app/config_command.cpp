// config_command.cpp: amb-host config check FILE, a robot description checked and summarised, with its
// [behaviours] tables as the chain reads them (amb-host run needs them; the CAN tools do not).
#include <cstdio>
#include <cstring>

#include "amb/host/joint_units.hpp"
#include "amb/host/robot_config.hpp"
#include "behaviour_settings.hpp"
#include "commands.hpp"

namespace amb::host::app {
namespace {

constexpr const char *usage = "usage: amb-host config check FILE\n";

std::string joined(const std::vector<std::string> &names) {
    std::string text;
    for (const std::string &name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}

void print_summary(const RobotConfig &config) {
    const CameraConfig &cam = config.camera;
    std::printf("%s: valid (schema %d)\n", config.file.c_str(), config.schema);
    std::printf("robot %s, model %s, hand body %s, camera body %s\n", config.name.c_str(), config.model.c_str(),
                config.hand_body.c_str(), config.camera_body.c_str());
    std::printf("camera %dx%d at %g Hz, fx %g fy %g cx %g cy %g, depth %g..%g m\n", cam.width, cam.height,
                cam.rate_hz, cam.fx, cam.fy, cam.cx, cam.cy, cam.depth_min_m, cam.depth_max_m);
    std::printf("wrist joint %zu (%s) turns the hand for its model\n", config.wrist_joint,
                config.joints[config.wrist_joint].name.c_str());
    // Each joint's values are in its own unit: rad for a revolute joint, m for a prismatic one.
    std::printf("%-3s %-20s %-6s %-9s %-4s %4s %17s %17s %10s %12s %11s\n", "#", "joint", "group", "type", "unit",
                "node", "limits", "exploratory", "max unit/s", "max unit/s^2", "ticks/unit");
    for (std::size_t i = 0; i < config.joints.size(); ++i) {
        const JointConfig &j = config.joints[i];
        const JointRange explore = j.exploratory_limits();
        std::printf("%-3zu %-20s %-6s %-9s %-4s %4d %8.3f %8.3f %8.3f %8.3f %10.3f %12.3f %11.1f\n", i, j.name.c_str(),
                    j.group.c_str(), joint_type_name(j.type), j.unit(), j.can_node_id, j.limits.lower_rad,
                    j.limits.upper_rad, explore.lower_rad, explore.upper_rad, j.max_speed_rad_s, j.max_accel_rad_s2,
                    JointUnits(j).ticks_per_rad());
    }
}

}  // namespace

int run_config(int argc, char **argv) {
    if (argc == 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
        std::fputs(usage, stdout);
        return exit_ok;
    }
    if (argc != 3 || std::strcmp(argv[1], "check") != 0) {
        std::fputs(usage, stderr);
        return exit_usage;
    }
    RobotConfig config;
    const Status status = load_robot_config(argv[2], config);
    if (!status) {
        std::fprintf(stderr, "amb-host: %s\n", status.message().c_str());
        return exit_failure;
    }
    print_summary(config);
    if (config.behaviours_toml.empty()) {
        std::printf("no [behaviours] tables: amb-host run cannot build models with this robot\n");
        return exit_ok;
    }
    BehaviourSettings settings;
    if (const Status s = read_behaviour_settings(config, "", settings); !s) {
        std::fprintf(stderr, "amb-host: %s\n", s.message().c_str());
        return exit_failure;
    }
    std::printf("behaviours: find_hand waves %s; centre moves %s\n", settings.find_hand.wave_joint.c_str(),
                joined(settings.centre.joints).c_str());
    return exit_ok;
}

}  // namespace amb::host::app
