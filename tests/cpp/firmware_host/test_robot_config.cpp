// The robot description loader: the real file loads; every kind of bad file is refused with a message
// naming the file and the key.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "config/joint_units.hpp"
#include "config/robot_config.hpp"
#include "two_joint_robot.hpp"

namespace {

using amb::host::JointType;
using amb::host::RobotConfig;
using amb::host::Status;

std::string robot_path(const std::string &robot) {
    return std::string(AMB_SOURCE_ROOT) + "/robots/" + robot + "/" + robot + ".toml";
}

// A small valid description; tests break one thing in it at a time.
const std::string good = two_joint_robot;

// text with the first occurrence of from (after the first occurrence of after) replaced by to.
std::string replaced(std::string text, const std::string &from, const std::string &to, const std::string &after) {
    const std::size_t start = after.empty() ? 0 : text.find(after);
    const std::size_t at = text.find(from, start);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

std::string edited(const std::string &from, const std::string &to, const std::string &after = "") {
    return replaced(good, from, to, after);
}

// good with its first joint (pan) replaced by a prismatic one, in metres.
const std::string lift_joint = R"(name = "lift"
group = "arm"
type = "prismatic"
lower_m = -0.1
upper_m = 0.3
max_speed_m_s = 0.05
max_accel_m_s2 = 0.2
homing_uncertainty_m = 0.002
encoder_counts_per_rev = 2000
gear_ratio = 10.0
lead_m = 0.004
can_node_id = 1

)";

std::string with_lift() {
    const std::size_t begin = good.find("name = \"pan\"");
    const std::size_t end = good.find("[[joint]]", begin);
    return good.substr(0, begin) + lift_joint + good.substr(end);
}

std::string lift_edited(const std::string &from, const std::string &to) { return replaced(with_lift(), from, to, ""); }

std::string error_of(const std::string &text) {
    RobotConfig config;
    const Status status = amb::host::parse_robot_config(text, "two.toml", config);
    EXPECT_FALSE(status.is_ok());
    EXPECT_EQ(status.code(), Status::Code::invalid_argument);
    return status.message();
}

TEST(RobotConfig, LoadsTheBertDescription) {
    RobotConfig config;
    const Status status = amb::host::load_robot_config(robot_path("bert"), config);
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
    EXPECT_EQ(config.wrist_joint, static_cast<std::size_t>(config.joint_index("wrist_pronation")));
    for (const auto &joint : config.joints) {
        EXPECT_EQ(joint.type, JointType::revolute) << joint.name;
        EXPECT_STREQ(joint.unit(), "rad");
        EXPECT_EQ(joint.lead_m, 0.0);
    }
    EXPECT_EQ(config.camera.width, 640);
    EXPECT_DOUBLE_EQ(config.camera.cy, 239.5);
}

TEST(RobotConfig, LoadsTheRailDescriptionWithItsPrismaticJointInMetres) {
    RobotConfig config;
    const Status status = amb::host::load_robot_config(robot_path("bert_rail"), config);
    ASSERT_TRUE(status.is_ok()) << status.message();
    ASSERT_EQ(config.joints.size(), 8u);
    const auto &rail = config.joints[0];
    EXPECT_EQ(rail.name, "shoulder_rail");
    EXPECT_EQ(rail.type, JointType::prismatic);
    EXPECT_STREQ(rail.unit(), "m");
    EXPECT_DOUBLE_EQ(rail.limits.lower_rad, -0.2);
    EXPECT_DOUBLE_EQ(rail.limits.upper_rad, 0.2);
    EXPECT_DOUBLE_EQ(rail.max_speed_rad_s, 0.1);
    EXPECT_DOUBLE_EQ(rail.max_accel_rad_s2, 0.5);
    EXPECT_DOUBLE_EQ(rail.homing_uncertainty_rad, 0.005);
    EXPECT_DOUBLE_EQ(rail.lead_m, 0.005);
    EXPECT_DOUBLE_EQ(rail.gear_ratio, 10.0);
    EXPECT_EQ(rail.can_node_id, 10);
    // 2000 counts x 10 motor revolutions per 5 mm of travel.
    EXPECT_DOUBLE_EQ(amb::host::JointUnits(rail).ticks_per_rad(), 2000 * 10.0 / 0.005);
    for (std::size_t j = 1; j < config.joints.size(); ++j) {
        EXPECT_EQ(config.joints[j].type, JointType::revolute) << config.joints[j].name;
        EXPECT_STREQ(config.joints[j].unit(), "rad");
    }
    EXPECT_EQ(config.joints[config.wrist_joint].name, "wrist_pronation");
}

TEST(RobotConfig, EveryRobotInTheRepositoryLoadsWithItsWristJoint) {
    const std::pair<const char *, const char *> robots[] = {
        {"bert", "wrist_pronation"}, {"bert_rail", "wrist_pronation"}, {"ur5", "wrist_3_joint"}};
    for (const auto &[robot, wrist] : robots) {
        RobotConfig config;
        const Status status = amb::host::load_robot_config(robot_path(robot), config);
        ASSERT_TRUE(status.is_ok()) << status.message();
        EXPECT_EQ(config.name, robot);
        ASSERT_LT(config.wrist_joint, config.joints.size()) << robot;
        EXPECT_EQ(config.joints[config.wrist_joint].name, wrist) << robot;
    }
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
    EXPECT_EQ(message.rfind("two.toml:13:", 0), 0u) << message;
    EXPECT_NE(message.find("not valid TOML"), std::string::npos) << message;
}

TEST(RobotConfig, MissingKeysAreNamed) {
    EXPECT_EQ(error_of(edited("schema = 1\n", "")), "two.toml: schema: missing");
    EXPECT_EQ(error_of(edited("hand_body = \"hand\"\n", "")), "two.toml: robot.hand_body: missing");
    EXPECT_EQ(error_of(edited("fx = 525.0\n", "")), "two.toml: camera.fx: missing");
    EXPECT_EQ(error_of(edited("gear_ratio = 160.0\n", "")), "two.toml: joint[1] (elbow).gear_ratio: missing");
    EXPECT_EQ(error_of(edited("name = \"elbow\"\n", "")), "two.toml: joint[1].name: missing");
    EXPECT_EQ(error_of(edited("[camera]", "[kamera]")), "two.toml: kamera: unknown key (did you mean camera?)");
    const std::size_t robot = good.find("[robot]"), camera = good.find("[camera]");
    EXPECT_EQ(error_of(good.substr(0, robot) + good.substr(camera)), "two.toml: robot: missing");
    EXPECT_EQ(error_of(good.substr(0, good.find("[[joint]]"))),
              "two.toml: joint: missing (at least one [[joint]] table)");
}

TEST(RobotConfig, WrongTypesAreNamed) {
    EXPECT_EQ(error_of(edited("width = 640", "width = 640.0")),
              "two.toml: camera.width: must be an integer, got a float");
    EXPECT_EQ(error_of(edited("max_speed_rad_s = 0.6", "max_speed_rad_s = \"fast\"", "name = \"elbow\"")),
              "two.toml: joint[1] (elbow).max_speed_rad_s: must be a number, got a string");
    EXPECT_EQ(error_of(edited("name = \"two\"", "name = 2")), "two.toml: robot.name: must be a string, got an integer");
    const std::size_t robot = good.find("[robot]"), camera = good.find("[camera]");
    EXPECT_EQ(error_of(good.substr(0, robot) + "robot = 3\n" + good.substr(camera)),
              "two.toml: robot: must be a table, got an integer");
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
    EXPECT_EQ(error_of(edited("max_speed_rad_s = 0.6", "max_speed_rad_s = -1", "name = \"elbow\"")),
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
              "two.toml: joint[0] (pan).homing_uncertainty_rad: must be >= 0 and less than the farther limit, got -0.01");
    EXPECT_EQ(error_of(edited("homing_uncertainty_rad = 0.08", "homing_uncertainty_rad = 5.0")),
              "two.toml: joint[0] (pan).homing_uncertainty_rad: must be >= 0 and less than the farther limit, got 5")
        << "an uncertainty that leaves no exploratory range (Sec. 5.1.1)";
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

TEST(RobotConfig, UnknownKeysAreRefusedWithTheKeyMeant) {
    EXPECT_EQ(error_of(edited("fx = ", "fxx = ")), "two.toml: camera.fxx: unknown key (did you mean fx?)");
    EXPECT_EQ(error_of(edited("gear_ratio = 100.0", "gear_ratio = 100.0\ngear_ration = 3")),
              "two.toml: joint[0] (pan).gear_ration: unknown key (did you mean gear_ratio?)");
    EXPECT_EQ(error_of(edited("[camera]", "[simulator]\nseed = 4\n\n[camera]")), "two.toml: simulator: unknown key");
    EXPECT_EQ(error_of(edited("wrist_joint = ", "wrist_join = ")),
              "two.toml: robot.wrist_join: unknown key (did you mean wrist_joint?)");
}

TEST(RobotConfig, JointNamesAreOfWhatTheModelFilesCanHold) {
    for (const char *name : {"a b", "a,b", "a\\nb"})
        EXPECT_EQ(error_of(edited("name = \"pan\"", std::string("name = \"") + name + "\"")),
                  "two.toml: joint[0].name: letters, digits, '_', '-' and '.' only")
            << name;
}

TEST(RobotConfig, ParsesAPrismaticJointInMetres) {
    RobotConfig config;
    const Status status = amb::host::parse_robot_config(with_lift(), "two.toml", config);
    ASSERT_TRUE(status.is_ok()) << status.message();
    const auto &lift = config.joints[0];
    EXPECT_EQ(lift.type, JointType::prismatic);
    EXPECT_DOUBLE_EQ(lift.limits.lower_rad, -0.1);
    EXPECT_DOUBLE_EQ(lift.limits.upper_rad, 0.3);
    EXPECT_DOUBLE_EQ(lift.max_speed_rad_s, 0.05);
    EXPECT_DOUBLE_EQ(lift.max_accel_rad_s2, 0.2);
    EXPECT_DOUBLE_EQ(lift.homing_uncertainty_rad, 0.002);
    EXPECT_DOUBLE_EQ(lift.lead_m, 0.004);
    // Sec. 5.1.1 in metres: [min(-0.1 + 0.002, 0), max(0.3 - 0.002, 0)].
    EXPECT_DOUBLE_EQ(lift.exploratory_limits().lower_rad, -0.1 + 0.002);
    EXPECT_DOUBLE_EQ(lift.exploratory_limits().upper_rad, 0.3 - 0.002);
    EXPECT_EQ(config.joints[1].type, JointType::revolute);
}

TEST(RobotConfig, AnExplicitRevoluteTypeIsAccepted) {
    RobotConfig config;
    ASSERT_TRUE(amb::host::parse_robot_config(edited("group = \"arm\"", "group = \"arm\"\ntype = \"revolute\""),
                                              "two.toml", config)
                    .is_ok());
    EXPECT_EQ(config.joints[1].type, JointType::revolute);
}

TEST(RobotConfig, JointTypeErrorsAreNamed) {
    EXPECT_EQ(error_of(lift_edited("type = \"prismatic\"", "type = \"linear\"")),
              "two.toml: joint[0] (lift).type: must be \"revolute\" or \"prismatic\", got \"linear\"");
    EXPECT_EQ(error_of(lift_edited("type = \"prismatic\"", "type = 1")),
              "two.toml: joint[0] (lift).type: must be a string, got an integer");
}

TEST(RobotConfig, KeysInTheOtherTypesUnitAreRefused) {
    EXPECT_EQ(error_of(lift_edited("lower_m = -0.1", "lower_rad = -0.1")),
              "two.toml: joint[0] (lift).lower_rad: a prismatic joint's values are in metres: use lower_m");
    EXPECT_EQ(error_of(lift_edited("max_speed_m_s = 0.05", "max_speed_m_s = 0.05\nmax_speed_rad_s = 0.05")),
              "two.toml: joint[0] (lift).max_speed_rad_s: a prismatic joint's values are in metres: use max_speed_m_s");
    EXPECT_EQ(error_of(edited("homing_uncertainty_rad = 0.08", "homing_uncertainty_m = 0.08", "name = \"elbow\"")),
              "two.toml: joint[1] (elbow).homing_uncertainty_m: a revolute joint's values are in radians: use "
              "homing_uncertainty_rad");
}

TEST(RobotConfig, PrismaticKeysAreCheckedUnderTheirOwnNames) {
    EXPECT_EQ(error_of(lift_edited("upper_m = 0.3\n", "")), "two.toml: joint[0] (lift).upper_m: missing");
    EXPECT_EQ(error_of(lift_edited("lower_m = -0.1", "lower_m = 0.3")),
              "two.toml: joint[0] (lift).lower_m: must be <= 0 (the zero pose lies in the range), got 0.3");
    EXPECT_EQ(error_of(replaced(lift_edited("lower_m = -0.1", "lower_m = 0.0"), "upper_m = 0.3", "upper_m = 0", "")),
              "two.toml: joint[0] (lift).upper_m: must be > lower_m, got 0");
    EXPECT_EQ(error_of(lift_edited("max_accel_m_s2 = 0.2", "max_accel_m_s2 = -0.2")),
              "two.toml: joint[0] (lift).max_accel_m_s2: must be > 0, got -0.2");
}

TEST(RobotConfig, LeadScrewErrorsAreNamed) {
    EXPECT_EQ(error_of(lift_edited("lead_m = 0.004\n", "")), "two.toml: joint[0] (lift).lead_m: missing");
    EXPECT_EQ(error_of(lift_edited("lead_m = 0.004", "lead_m = 0.0")),
              "two.toml: joint[0] (lift).lead_m: must be > 0, got 0");
    EXPECT_EQ(error_of(edited("can_node_id = 6", "lead_m = 0.004\ncan_node_id = 6")),
              "two.toml: joint[1] (elbow).lead_m: only a prismatic joint has a lead screw");
    // 0.3 m over a 0.1 um lead is 6e10 ticks.
    EXPECT_EQ(error_of(lift_edited("lead_m = 0.004", "lead_m = 1e-7")),
              "two.toml: joint[0] (lift).gear_ratio: with encoder_counts_per_rev gives more ticks than an int32 "
              "position holds");
}

TEST(RobotConfig, TheWristJointIsFoundByName) {
    RobotConfig config;
    ASSERT_TRUE(amb::host::parse_robot_config(good, "two.toml", config).is_ok());
    EXPECT_EQ(config.wrist_joint, 1u);
    ASSERT_TRUE(amb::host::parse_robot_config(edited("wrist_joint = \"elbow\"", "wrist_joint = \"pan\""), "two.toml",
                                              config)
                    .is_ok());
    EXPECT_EQ(config.wrist_joint, 0u);
}

TEST(RobotConfig, WristJointErrorsAreNamed) {
    EXPECT_EQ(error_of(edited("wrist_joint = \"elbow\"\n", "")), "two.toml: robot.wrist_joint: missing");
    EXPECT_EQ(error_of(edited("wrist_joint = \"elbow\"", "wrist_joint = \"tail\"")),
              "two.toml: robot.wrist_joint: 'tail' is not a joint of the file");
    EXPECT_EQ(error_of(edited("wrist_joint = \"elbow\"", "wrist_joint = 6")),
              "two.toml: robot.wrist_joint: must be a string, got an integer");
    EXPECT_EQ(error_of(lift_edited("wrist_joint = \"elbow\"", "wrist_joint = \"lift\"")),
              "two.toml: robot.wrist_joint: 'lift' is prismatic: the wrist joint turns the hand");
}

}  // namespace
