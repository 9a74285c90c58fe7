// model_command.cpp: amb-host model check|export: a kinematic model's files from its JSON.
#include <cstdio>
#include <cstring>
#include <string>

#include "app/commands.hpp"
#include "dh_table.hpp"
#include "model_json.hpp"
#include "urdf.hpp"

namespace amb::host::app {

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: amb-host model check MODEL.json\n"
                 "       amb-host model export MODEL.json [--urdf OUT.urdf] [--dh OUT.csv]\n");
    return exit_usage;
}

int failed(const Status &status) {
    std::fprintf(stderr, "amb-host model: %s\n", status.message().c_str());
    return exit_failure;
}

}  // namespace

int run_model(int argc, char **argv) {
    if (argc < 3) return usage();
    const std::string action = argv[1], path = argv[2];
    if (action != "check" && action != "export") return usage();
    std::string urdf_path, dh_path;
    for (int i = 3; i < argc; ++i) {
        if (i + 1 < argc && !std::strcmp(argv[i], "--urdf") && action == "export") {
            urdf_path = argv[++i];
        } else if (i + 1 < argc && !std::strcmp(argv[i], "--dh") && action == "export") {
            dh_path = argv[++i];
        } else {
            return usage();
        }
    }
    if (action == "export" && urdf_path.empty() && dh_path.empty()) return usage();
    KinematicModel model;
    if (Status s = read_model_json(path, model); !s) return failed(s);
    if (action == "check") {
        std::printf("%s: %s, %zu joints from the camera to the hand\n", path.c_str(), model.robot.c_str(),
                    model.joints.size());
        for (const ModelJoint &j : model.joints)
            std::printf("  %-20s %-9s reading %d  direction (%+.4f %+.4f %+.4f)  point (%+.4f %+.4f %+.4f) m\n",
                        j.name.c_str(), j.joint.type == AMB_JOINT_PRISMATIC ? "prismatic" : "revolute",
                        j.joint.robot_joint, j.joint.direction[0], j.joint.direction[1], j.joint.direction[2],
                        j.joint.point[0], j.joint.point[1], j.joint.point[2]);
        return exit_ok;
    }
    if (!urdf_path.empty())
        if (Status s = write_urdf(model, urdf_path); !s) return failed(s);
    if (!dh_path.empty())
        if (Status s = write_dh_table(model, dh_path); !s) return failed(s);
    return exit_ok;
}

}  // namespace amb::host::app
