// Fuzz target: a robot description (TOML) and, when it reads, its behaviours' tables with overrides: the
// input is the description, a NUL byte, then the override text (as `--set` and the evals give it).
#include "config/robot_config.hpp"
#include "chain/behaviour_settings.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::vector<std::string> input = amb::fuzz::parts(data, size, 2);
    amb::host::RobotConfig robot;
    if (!amb::host::parse_robot_config(input[0], "fuzz.toml", robot)) return 0;
    if (robot.joints.empty()) amb::fuzz::property_failed("robot_toml", "a robot of no joints read");
    if (robot.wrist_joint >= robot.joints.size()) amb::fuzz::property_failed("robot_toml", "a wrist joint beyond the joints");
    amb::host::BehaviourSettings settings;
    (void)amb::host::read_behaviour_settings(robot, input[1], settings);
    return 0;
}
