// main.cpp: amb-host, the onboard program: global options and the table of subcommands.
#include <cstdio>
#include <cstring>
#include <iterator>

#include "amb/amb.h"
#include "commands.hpp"

namespace amb::host::app {
namespace {

constexpr Command commands[] = {
    {"config", "check FILE | memory FILE [--json]", "check a robot description (TOML) and print its joints, or the memory its chain takes", run_config},
    {"can", "decode|sim-epos|probe ...", "CAN and CANopen tools (amb-host can --help)", run_can},
    {"model", "check|export MODEL.json", "check a kinematic model; write its URDF and DH table", run_model},
#ifdef AMB_HOST_WITH_OPENNI2
    {"record", "URI OUT.oni", "record depth and colour from an OpenNI2 device into an .oni", run_record},
    {"run", "--robot FILE --can IFACE ...", "build the models: the chain of layers on the robot (amb-host run --help)",
     run_run},
#endif
};

void print_help(std::FILE *out) {
    std::fprintf(out,
                 "usage: amb-host [--help] [--version] COMMAND [ARGS...]\n"
                 "\n"
                 "The onboard program of amb: drives the robot's joints and camera for the exploratory\n"
                 "behaviours of autonomous model building.\n"
                 "\n"
                 "commands:\n");
    for (const Command &c : commands) std::fprintf(out, "  %s %-24s %s\n", c.name, c.arguments, c.summary);
    std::fprintf(out,
                 "\n"
                 "exit codes: 0 success, 1 the command failed (the error is printed), 2 a usage error\n");
}

int run(int argc, char **argv) {
    if (argc < 2) {
        print_help(stderr);
        return exit_usage;
    }
    const char *first = argv[1];
    if (!std::strcmp(first, "--help") || !std::strcmp(first, "-h") || !std::strcmp(first, "help")) {
        print_help(stdout);
        return exit_ok;
    }
    if (!std::strcmp(first, "--version")) {
        std::printf("amb-host %s (libcore %s)\n", AMB_HOST_VERSION, amb_version_string());
        return exit_ok;
    }
    for (const Command &c : commands)
        if (!std::strcmp(first, c.name)) return c.run(argc - 1, argv + 1);
    std::fprintf(stderr, "amb-host: unknown command '%s' (amb-host --help lists them)\n", first);
    return exit_usage;
}

}  // namespace
}  // namespace amb::host::app

int main(int argc, char **argv) { return amb::host::app::run(argc, argv); }
