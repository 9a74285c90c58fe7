// commands.hpp: the subcommands of amb-host. Each is one function in its own file, listed in main.cpp.
//
// A command runs in one thread. One that drives the joints over a real bus owns its EposRobot and serves
// it: the CANopen master cycle runs only inside EposRobot's calls (epos/epos_robot.hpp), so the command
// calls into the robot at least once per SYNC period (10 ms) and waits for anything else, such as a
// camera frame, in slices between EposRobot::run_until() calls. A command that stalls longer gets a
// safe halt with its reason at the robot's next call, never motion outside the limits.
#pragma once

namespace amb::host::app {

// Exit codes of every command.
enum ExitCode : int {
    exit_ok = 0,
    exit_failure = 1,  // the command ran and what it checked or did failed (the error is printed)
    exit_usage = 2,    // the command line is wrong
};

// argv[0] is the command's name; the arguments follow.
using CommandFunction = int (*)(int argc, char **argv);

struct Command {
    const char *name;
    const char *arguments;  // the usage line after the name
    const char *summary;
    CommandFunction run;
};

int run_config(int argc, char **argv);
int run_can(int argc, char **argv);
int run_record(int argc, char **argv);  // firmware_host/devices/openni2/record_command.cpp
int run_model(int argc, char **argv);   // firmware_host/models/model_command.cpp
int run_run(int argc, char **argv);     // run_command.cpp

}  // namespace amb::host::app
