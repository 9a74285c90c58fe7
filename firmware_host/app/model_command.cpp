// model_command.cpp: amb-host model check|export: a kinematic model's files from its JSON.
#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "atomic_file.hpp"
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

// Whether two paths name one file (the same inode), or one path when neither exists yet.
bool same_file(const std::string &a, const std::string &b) {
    struct stat sa {}, sb {};
    if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return a == b;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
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
    // Both files are made and staged before either replaces its target, so that a failure leaves both as they were.
    if (!urdf_path.empty() && urdf_path == dh_path)
        return failed(Status::error(Status::Code::invalid_argument, "--urdf and --dh name the same file " + urdf_path));
    for (const std::string &out : {urdf_path, dh_path})
        if (!out.empty() && same_file(out, path))
            return failed(Status::error(Status::Code::invalid_argument, out + " is the model itself"));
    std::vector<std::pair<std::string, std::string>> files;
    if (!urdf_path.empty()) {
        files.emplace_back(urdf_path, "");
        if (Status s = model_urdf(model, files.back().second); !s) return failed(s);
    }
    if (!dh_path.empty()) {
        files.emplace_back(dh_path, "");
        if (Status s = dh_table_csv(model, files.back().second); !s) return failed(s);
    }
    if (Status s = write_files_atomically(files); !s) return failed(s);
    return exit_ok;
}

}  // namespace amb::host::app
