// The robot description loader: the real file loads; every kind of bad file is refused with a message
// naming the file and the key.
#include <gtest/gtest.h>

#include <string>

#include "amb/host/robot_config.hpp"

namespace {

using amb::host::RobotConfig;
using amb::host::Status;

const std::string bert_path = std::string(AMB_SOURCE_ROOT) + "/robots/bert/bert.toml";

// A small valid description; tests break one thing in it at a time.
const std::string good = R"(schema = 1
[robot]
name = "two"
model = "two.xml"
hand_body = "hand"
camera_body = "kinect"

[camera]
width = 640
height = 480
fx = 525.0
fy = 525.0
cx = 319.5
cy = 239.5
rate_hz = 30.0
depth_min_m = 0.4
depth_max_m = 4.0
projector_baseline_m = 0.075

[[joint]]
name = "pan"
group = "neck"
lower_rad = -1.0
upper_rad = 1.0
max_speed_rad_s = 0.6
max_accel_rad_s2 = 3.0
homing_uncertainty_rad = 0.08
encoder_counts_per_rev = 2000
gear_ratio = 100.0
can_node_id = 1

[[joint]]
name = "elbow"
group = "arm"
lower_rad = 0.0
upper_rad = 2.3
max_speed_rad_s = 0.6
max_accel_rad_s2 = 2.5
homing_uncertainty_rad = 0.08
encoder_counts_per_rev = 2000
gear_ratio = 160.0
can_node_id = 6
)";

// good with the first occurrence of from (after the first occurrence of after) replaced by to.
std::string edited(const std::string &from, const std::string &to, const std::string &after = "") {
    std::string text = good;
    const std::size_t start = after.empty() ? 0 : text.find(after);
    const std::size_t at = text.find(from, start);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return text;
}

std::string error_of(const std::string &text) {
    RobotConfig config;
    const Status status = amb::host::parse_robot_config(text, "two.toml", config);
    EXPECT_FALSE(status.is_ok());
    EXPECT_EQ(status.code(), Status::Code::invalid_argument);
    return status.message();
}

TEST(RobotConfig, LoadsTheBertDescription) {
    RobotConfig config;
    const Status status = amb::host::load_robot_config(bert_path, config);
    ASSERT_TRUE(status.is_ok()) << status.message();
    EXPECT_EQ(config.name, "bert");
    ASSERT_EQ(config.joints.size(), 9u);
    EXPECT_EQ(config.joints[0].name, "neck_pan");
    EXPECT_EQ(config.joints[3].name, "shoulder_abduction");
    EXPECT_EQ(config.joints[3].can_node_id, 4);
    EXPECT_DOUBLE_EQ(config.joints[3].limits.lower_rad, -0.3);
    EXPECT_DOUBLE_EQ(config.joints[3].gear_ratio, 160.0);
    EXPECT_EQ(config.joints[8].encoder_counts_per_rev, 2000);
    EXPECT_EQ(config.joint_index("elbow_flexion"), 5);
    EXPECT_EQ(config.joint_index("tail"), -1);
    EXPECT_EQ(config.camera.width, 640);
    EXPECT_DOUBLE_EQ(config.camera.cy, 239.5);
}

TEST(RobotConfig, ParsesEveryFieldOfTheSmallFile) {
    RobotConfig config;
    ASSERT_TRUE(amb::host::parse_robot_config(good, "two.toml", config).is_ok());
    EXPECT_EQ(config.file, "two.toml");
    EXPECT_EQ(config.model, "two.xml");
    EXPECT_EQ(config.hand_body, "hand");
    EXPECT_EQ(config.camera_body, "kinect");
    const auto &elbow = config.joints[1];
    EXPECT_EQ(elbow.group, "arm");
    EXPECT_DOUBLE_EQ(elbow.limits.upper_rad, 2.3);
    EXPECT_DOUBLE_EQ(elbow.max_speed_rad_s, 0.6);
    EXPECT_DOUBLE_EQ(elbow.max_accel_rad_s2, 2.5);
    EXPECT_DOUBLE_EQ(elbow.homing_uncertainty_rad, 0.08);
    EXPECT_EQ(elbow.can_node_id, 6);
}

TEST(RobotConfig, ExploratoryLimitsFollowSection511) {
    RobotConfig config;
    ASSERT_TRUE(amb::host::parse_robot_config(good, "two.toml", config).is_ok());
    // [min(lower + alpha, 0), max(upper - alpha, 0)]
    const auto pan = config.joints[0].exploratory_limits();
    EXPECT_DOUBLE_EQ(pan.lower_rad, -1.0 + 0.08);
    EXPECT_DOUBLE_EQ(pan.upper_rad, 1.0 - 0.08);
    const auto elbow = config.joints[1].exploratory_limits();
    EXPECT_DOUBLE_EQ(elbow.lower_rad, 0.0);  // min(0 + 0.08, 0)
    EXPECT_DOUBLE_EQ(elbow.upper_rad, 2.3 - 0.08);
    // A joint whose alpha exceeds its range may not move at all before homing.
    amb::host::JointConfig tight = config.joints[0];
    tight.homing_uncertainty_rad = 1.5;
    EXPECT_DOUBLE_EQ(tight.exploratory_limits().lower_rad, 0.0);
    EXPECT_DOUBLE_EQ(tight.exploratory_limits().upper_rad, 0.0);
}

TEST(RobotConfig, UnreadableFileIsAnIoErrorNamingIt) {
    RobotConfig config;
    const Status status = amb::host::load_robot_config("/nonexistent/robot.toml", config);
    EXPECT_EQ(status.code(), Status::Code::io_error);
    EXPECT_NE(status.message().find("/nonexistent/robot.toml"), std::string::npos) << status.message();
}

TEST(RobotConfig, SyntaxErrorNamesFileAndLine) {
    const std::string message = error_of(edited("fy = 525.0", "fy = = 525.0"));
    EXPECT_EQ(message.rfind("two.toml:12:", 0), 0u) << message;
    EXPECT_NE(message.find("not valid TOML"), std::string::npos) << message;
}

TEST(RobotConfig, MissingKeysAreNamed) {
    EXPECT_EQ(error_of(edited("schema = 1\n", "")), "two.toml: schema: missing");
    EXPECT_EQ(error_of(edited("hand_body = \"hand\"\n", "")), "two.toml: robot.hand_body: missing");
    EXPECT_EQ(error_of(edited("fx = 525.0\n", "")), "two.toml: camera.fx: missing");
    EXPECT_EQ(error_of(edited("gear_ratio = 160.0\n", "")), "two.toml: joint[1] (elbow).gear_ratio: missing");
    EXPECT_EQ(error_of(edited("name = \"elbow\"\n", "")), "two.toml: joint[1].name: missing");
    EXPECT_EQ(error_of(edited("[camera]", "[kamera]")), "two.toml: camera: missing");
    EXPECT_EQ(error_of(good.substr(0, good.find("[[joint]]"))),
              "two.toml: joint: missing (at least one [[joint]] table)");
}

TEST(RobotConfig, WrongTypesAreNamed) {
    EXPECT_EQ(error_of(edited("width = 640", "width = 640.0")),
              "two.toml: camera.width: must be an integer, got a float");
    EXPECT_EQ(error_of(edited("max_speed_rad_s = 0.6", "max_speed_rad_s = \"fast\"", "elbow")),
              "two.toml: joint[1] (elbow).max_speed_rad_s: must be a number, got a string");
    EXPECT_EQ(error_of(edited("name = \"two\"", "name = 2")), "two.toml: robot.name: must be a string, got an integer");
    EXPECT_EQ(error_of(edited("[robot]", "robot = 3\n[robo]")), "two.toml: robot: must be a table, got an integer");
    EXPECT_EQ(error_of(edited("can_node_id = 1", "can_node_id = true")),
              "two.toml: joint[0] (pan).can_node_id: must be an integer, got a boolean");
}

TEST(RobotConfig, IntegersAreAcceptedWhereNumbersAreExpected) {
    RobotConfig config;
    ASSERT_TRUE(amb::host::parse_robot_config(edited("gear_ratio = 100.0", "gear_ratio = 100"), "two.toml", config)
                    .is_ok());
    EXPECT_DOUBLE_EQ(config.joints[0].gear_ratio, 100.0);
}

TEST(RobotConfig, OutOfRangeValuesAreNamedWithTheValue) {
    EXPECT_EQ(error_of(edited("max_speed_rad_s = 0.6", "max_speed_rad_s = -1", "elbow")),
              "two.toml: joint[1] (elbow).max_speed_rad_s: must be > 0, got -1");
    EXPECT_EQ(error_of(edited("schema = 1", "schema = 2")),
              "two.toml: schema: must be 1 (the version this program reads), got 2");
    EXPECT_EQ(error_of(edited("can_node_id = 6", "can_node_id = 128")),
              "two.toml: joint[1] (elbow).can_node_id: must be in 1..127, got 128");
    EXPECT_EQ(error_of(edited("lower_rad = -1.0", "lower_rad = 0.2")),
              "two.toml: joint[0] (pan).lower_rad: must be <= 0 (the zero pose lies in the range), got 0.2");
    EXPECT_EQ(error_of(edited("upper_rad = 2.3", "upper_rad = 0.0")),
              "two.toml: joint[1] (elbow).upper_rad: must be > lower_rad, got 0");
    EXPECT_EQ(error_of(edited("homing_uncertainty_rad = 0.08", "homing_uncertainty_rad = -0.01")),
              "two.toml: joint[0] (pan).homing_uncertainty_rad: must be >= 0, got -0.01");
    EXPECT_EQ(error_of(edited("encoder_counts_per_rev = 2000", "encoder_counts_per_rev = 0")),
              "two.toml: joint[0] (pan).encoder_counts_per_rev: must be in 1..16777216, got 0");
    EXPECT_EQ(error_of(edited("gear_ratio = 100.0", "gear_ratio = nan")),
              "two.toml: joint[0] (pan).gear_ratio: must be finite, got nan");
    EXPECT_EQ(error_of(edited("cx = 319.5", "cx = 640.0")), "two.toml: camera.cx: must be inside the image width, got 640");
    EXPECT_EQ(error_of(edited("depth_max_m = 4.0", "depth_max_m = 0.3")),
              "two.toml: camera.depth_max_m: must be > depth_min_m, got 0.3");
    EXPECT_EQ(error_of(edited("name = \"pan\"", "name = \"\"")), "two.toml: joint[0].name: must not be empty");
}

TEST(RobotConfig, PositionRangeMustFitTheInt32Ticks) {
    EXPECT_EQ(error_of(edited("gear_ratio = 100.0", "gear_ratio = 1e7")),
              "two.toml: joint[0] (pan).gear_ratio: with encoder_counts_per_rev gives more ticks than an int32 "
              "position holds");
}

TEST(RobotConfig, DuplicateNamesAndNodeIdsAreRefused) {
    EXPECT_EQ(error_of(edited("name = \"elbow\"", "name = \"pan\"")), "two.toml: joint[1] (pan).name: duplicate joint name");
    EXPECT_EQ(error_of(edited("can_node_id = 6", "can_node_id = 1")),
              "two.toml: joint[1] (elbow).can_node_id: duplicate CAN node ID 1");
}

TEST(RobotConfig, JointMustBeAnArrayOfTables) {
    const std::string text = "joint = [1, 2]\n" + good.substr(0, good.find("[[joint]]"));
    EXPECT_EQ(error_of(text), "two.toml: joint: must be an array of tables ([[joint]]), got an array");
}

TEST(RobotConfig, UnknownKeysAreIgnored) {
    RobotConfig config;
    EXPECT_TRUE(amb::host::parse_robot_config(edited("[camera]", "[simulator]\nseed = 4\n\n[camera]"), "two.toml", config)
                    .is_ok());
}

}  // namespace
