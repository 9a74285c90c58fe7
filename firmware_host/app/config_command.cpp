// config_command.cpp: amb-host config check FILE, a robot description checked and summarised, with its
// [behaviours] tables as the chain reads them (amb-host run needs them; the CAN tools do not); amb-host
// config memory FILE, the memory of every libcore component the chain's layers make for that robot.
#include <cstdio>
#include <cstring>
#include <algorithm>

#include "config/joint_units.hpp"
#include "config/robot_config.hpp"
#include "behaviour_settings.hpp"
#include "commands.hpp"
#include "layer_configs.hpp"

namespace amb::host::app {
namespace {

constexpr const char *usage = "usage: amb-host config check FILE\n       amb-host config memory FILE [--json]\n";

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

struct LayerMemory {
    const char *layer;
    std::vector<ComponentMemory> components;
};

// The chain's layers' behaviours made exactly as the layers make them (layer_configs.hpp), at the camera of
// the description (a real camera reports its own intrinsics, which a Kinect gives as the description's).
// Identification starts from the middle of every joint's exploratory range: the start decides no size.
Status layers_memory(const RobotConfig &robot, const BehaviourSettings &settings, std::vector<LayerMemory> &layers) {
    const CameraConfig &k = robot.camera;
    const amb_intrinsics camera{k.fx, k.fy, k.cx, k.cy, k.width, k.height};
    std::unique_ptr<LocateHandWithWave> locate;
    if (Status s = LocateHandWithWave::create(locate_hand_config(robot, camera, settings.find_hand), locate); !s) return s;
    std::unique_ptr<CentreHand> centre;
    if (Status s = CentreHand::create(centre_hand_config(robot, camera, settings), centre); !s) return s;
    std::unique_ptr<HandTracker> tracker;
    if (Status s = HandTracker::make(hand_tracker_config(robot, camera, settings.hand_model), tracker); !s) return s;
    std::vector<double> middles;
    for (const JointRange &range : exploratory_limits(robot)) middles.push_back(0.5 * (range.lower_rad + range.upper_rad));
    std::unique_ptr<IdentifyKinematics> identify;
    if (Status s = IdentifyKinematics::make(identify_kinematics_config(robot, settings.kinematics), middles, identify); !s)
        return s;
    layers = {{"find_hand", locate->memory()}, {"centre", centre->memory()}, {"hand_model", tracker->memory()},
              {"kinematics", identify->memory()}};
    return Status::ok();
}

std::size_t layer_bytes(const LayerMemory &layer) {
    std::size_t bytes = 0;
    for (const ComponentMemory &c : layer.components) bytes += c.bytes;
    return bytes;
}

void print_memory(const RobotConfig &robot, const std::vector<LayerMemory> &layers, bool json) {
    std::size_t total = 0, largest = 0;
    for (const LayerMemory &layer : layers) total += layer_bytes(layer), largest = std::max(largest, layer_bytes(layer));
    if (json) {
        std::printf("{\"robot\": \"%s\", \"width\": %d, \"height\": %d, \"layers\": [", robot.name.c_str(),
                    robot.camera.width, robot.camera.height);
        for (std::size_t l = 0; l < layers.size(); ++l) {
            std::printf("%s{\"layer\": \"%s\", \"bytes\": %zu, \"components\": [", l ? ", " : "", layers[l].layer,
                        layer_bytes(layers[l]));
            for (std::size_t c = 0; c < layers[l].components.size(); ++c)
                std::printf("%s{\"component\": \"%s\", \"bytes_required\": %zu}", c ? ", " : "",
                            layers[l].components[c].component.c_str(), layers[l].components[c].bytes);
            std::printf("]}");
        }
        std::printf("], \"arena_bytes_total\": %zu, \"arena_bytes_largest_layer\": %zu}\n", total, largest);
        return;
    }
    std::printf("%s: libcore memory of the chain's layers at %dx%d\n", robot.file.c_str(), robot.camera.width,
                robot.camera.height);
    for (const LayerMemory &layer : layers) {
        std::printf("%-11s %12zu bytes\n", layer.layer, layer_bytes(layer));
        for (const ComponentMemory &c : layer.components)
            std::printf("  %-20s %12zu bytes\n", c.component.c_str(), c.bytes);
    }
    // A layer's behaviours live while it runs: the largest layer is what a run holds at once.
    std::printf("all layers %12zu bytes; the largest layer %zu bytes\n", total, largest);
}

}  // namespace

int run_config(int argc, char **argv) {
    if (argc == 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
        std::fputs(usage, stdout);
        return exit_ok;
    }
    const bool check = argc == 3 && !std::strcmp(argv[1], "check");
    const bool memory = (argc == 3 || (argc == 4 && !std::strcmp(argv[3], "--json"))) && !std::strcmp(argv[1], "memory");
    if (!check && !memory) {
        std::fputs(usage, stderr);
        return exit_usage;
    }
    RobotConfig config;
    const Status status = load_robot_config(argv[2], config);
    if (!status) {
        std::fprintf(stderr, "amb-host: %s\n", status.message().c_str());
        return exit_failure;
    }
    if (memory) {
        BehaviourSettings settings;
        std::vector<LayerMemory> layers;
        Status s = config.behaviours_toml.empty()
                       ? Status::error(Status::Code::invalid_argument, config.file + ": no [behaviours] tables")
                       : read_behaviour_settings(config, "", settings);
        if (s) s = layers_memory(config, settings, layers);
        if (!s) {
            std::fprintf(stderr, "amb-host: %s\n", s.message().c_str());
            return exit_failure;
        }
        print_memory(config, layers, argc == 4);
        return exit_ok;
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
