// The [behaviours] tables: defaults, the file's values, overrides, and one message per bad key.
#include <gtest/gtest.h>

#include <string>

#include "behaviour_settings.hpp"
#include "two_joint_robot.hpp"

namespace {

using amb::host::BehaviourSettings;
using amb::host::RobotConfig;

RobotConfig robot_with(const std::string &behaviours) {
    RobotConfig config;
    const amb::host::Status s = amb::host::parse_robot_config(two_joint_robot + behaviours, "two.toml", config);
    EXPECT_TRUE(s) << s.message();
    return config;
}

const std::string minimal = R"(
[behaviours.find_hand]
wave_joint = "elbow"
[behaviours.centre]
joints = ["pan"]
)";

std::string error_of(const std::string &behaviours, const std::string &overrides = "") {
    BehaviourSettings settings;
    const amb::host::Status s = amb::host::read_behaviour_settings(robot_with(behaviours), overrides, settings);
    return s ? "" : s.message();
}

TEST(BehaviourSettings, KeysLeftOutHaveTheThesisDefaults) {
    BehaviourSettings settings;
    ASSERT_TRUE(amb::host::read_behaviour_settings(robot_with(minimal), "", settings));
    EXPECT_EQ(settings.find_hand.wave_joint, "elbow");
    EXPECT_DOUBLE_EQ(settings.find_hand.lambda_hand, 0.52);       // Sec. 4.2.1
    EXPECT_DOUBLE_EQ(settings.hand_model.phi_model_deg, 5.0);     // Sec. 4.2.3.2
    EXPECT_DOUBLE_EQ(settings.hand_model.d_max_m, 0.01);          // Sec. 4.2.3.2
    EXPECT_DOUBLE_EQ(settings.hand_model.merge_normal_angle_deg, 0.0);  // Sec. 4.2.3.2 averages whatever the normal
    EXPECT_EQ(settings.centre.joints, std::vector<std::string>{"pan"});
}

TEST(BehaviourSettings, OverridesReplaceTheFilesValuesKeyByKey) {
    BehaviourSettings settings;
    ASSERT_TRUE(amb::host::read_behaviour_settings(robot_with(minimal + "[behaviours.hand_model]\nturn_rad = 1.0\n"
                                                                        "d_max_m = 0.02\n"),
                                                   "[hand_model]\nturn_rad = 1.2\n", settings));
    EXPECT_DOUBLE_EQ(settings.hand_model.turn_rad, 1.2);
    EXPECT_DOUBLE_EQ(settings.hand_model.d_max_m, 0.02);
    EXPECT_EQ(settings.find_hand.wave_joint, "elbow");
}

TEST(BehaviourSettings, SettingsTextHoldsEveryKeyAndChangesWithAValue) {
    BehaviourSettings a, b;
    ASSERT_TRUE(amb::host::read_behaviour_settings(robot_with(minimal), "", a));
    ASSERT_TRUE(amb::host::read_behaviour_settings(robot_with(minimal), "[hand_model]\nd_max_m = 0.02\n", b));
    const std::string text = amb::host::settings_text(a, "hand_model");
    EXPECT_NE(text.find("phi_model_deg = 5.0\n"), std::string::npos) << text;
    EXPECT_NE(text, amb::host::settings_text(b, "hand_model"));
    EXPECT_EQ(amb::host::settings_text(a, "find_hand"), amb::host::settings_text(b, "find_hand"));
}

TEST(BehaviourSettings, EveryBadKeyIsOneMessageNamingTheFileAndTheKey) {
    EXPECT_EQ(error_of(""), "two.toml: behaviours.find_hand.wave_joint: missing");
    EXPECT_EQ(error_of(minimal + "[behaviours.hand_model]\nturn_rad = -1\n"),
              "two.toml: behaviours.hand_model.turn_rad: must be in (0.0, 3.1415926535897931], got -1.0");
    EXPECT_EQ(error_of(minimal + "[behaviours.hand_model]\nturn_rad = \"far\"\n"),
              "two.toml: behaviours.hand_model.turn_rad: must be a number, got a string");
    EXPECT_EQ(error_of(minimal + "[behaviours.hand_model]\nturns = 2\n").rfind(
                  "two.toml: behaviours.hand_model.turns: not a key of this table (turn_rad, ", 0),
              0u);
    EXPECT_EQ(error_of(minimal + "[behaviours.boxes]\nx = 1\n"),
              "two.toml: behaviours.boxes: not a layer's table (find_hand, centre, hand_model, kinematics)");
    EXPECT_EQ(error_of("[behaviours.find_hand]\nwave_joint = \"tail\"\n[behaviours.centre]\njoints = [\"pan\"]\n"),
              "two.toml: behaviours.find_hand.wave_joint: 'tail' is not a joint of the file");
    EXPECT_EQ(error_of("[behaviours.find_hand]\nwave_joint = \"elbow\"\n[behaviours.centre]\njoints = []\n"),
              "two.toml: behaviours.centre.joints: must be a non-empty array of joint names");
    EXPECT_EQ(error_of(minimal, "[centre]\nmax_iterations = 2.5\n"),
              "two.toml: behaviours.centre.max_iterations: must be an integer, got a float");
    EXPECT_EQ(error_of(minimal, "[kinematics]\nmax_attempts = 0\n"),
              "two.toml: behaviours.kinematics.max_attempts: must be >= 1, got 0");
    EXPECT_EQ(error_of(minimal, "[kinematics\n").rfind("the overrides:1: not valid TOML", 0), 0u);
}

}  // namespace
