// robot_config.hpp: the robot description (robots/NAME/NAME.toml) as the onboard program sees it.
//
// The file's schema is documented in its own comments (robots/bert/bert.toml). The loader checks every
// key the firmware relies on and rejects a bad file with one message that names the file and the key:
//
//     bert.toml: joint[3] (shoulder_abduction).max_speed_rad_s: must be > 0, got -1
//
// Keys the firmware does not use (the simulator's, for example) are allowed and ignored.
//
// A joint is revolute unless its table says type = "prismatic". Its quantities are in the joint's unit:
// radians for a revolute joint (lower_rad, upper_rad, max_speed_rad_s, max_accel_rad_s2,
// homing_uncertainty_rad), metres for a prismatic one (lower_m, upper_m, max_speed_m_s, max_accel_m_s2,
// homing_uncertainty_m, and lead_m). JointConfig keeps the revolute names for both, as the harness's
// JointSpec does: a prismatic joint's limits.lower_rad is in metres.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "amb/host/status.hpp"

namespace amb::host {

// A closed interval of joint positions, in the joint's unit (radians or metres).
struct JointRange {
    double lower_rad = 0.0;
    double upper_rad = 0.0;
    bool contains(double angle_rad) const { return angle_rad >= lower_rad && angle_rad <= upper_rad; }
};

enum class JointType { revolute, prismatic };

// "revolute" or "prismatic", as the file spells it.
const char *joint_type_name(JointType type);

struct JointConfig {
    std::string name;
    std::string group;                  // "neck", "arm", ...
    JointType type = JointType::revolute;
    JointRange limits;                  // the range of motion; lower <= 0 <= upper
    double max_speed_rad_s = 0.0;       // this and the next two in the joint's unit (see above)
    double max_accel_rad_s2 = 0.0;
    double homing_uncertainty_rad = 0.0;  // alpha of Sec. 5.1.1: how far the power-on zero may be off
    std::int64_t encoder_counts_per_rev = 0;  // quadrature counts per motor revolution
    double gear_ratio = 0.0;            // motor revolutions per revolution of the gear's output
    double lead_m = 0.0;                // prismatic: travel per revolution of the gear's output; 0 if revolute
    int can_node_id = 0;                // CANopen node ID of the joint's EPOS, 1..127

    // The unit of the joint's positions: "rad" for a revolute joint, "m" for a prismatic one.
    const char *unit() const;

    // Sec. 5.1.1: before homing a joint may be anywhere within alpha of its true zero, so only
    // [min(lower + alpha, 0), max(upper - alpha, 0)] is certain to lie inside the real limits.
    JointRange exploratory_limits() const;
};

struct CameraConfig {
    int width = 0, height = 0;
    double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  // pixels
    double rate_hz = 0.0;
    double depth_min_m = 0.0, depth_max_m = 0.0;
    double projector_baseline_m = 0.0;
};

struct RobotConfig {
    std::string file;         // where the description was read from, as given
    int schema = 0;
    std::string name;
    std::string model;        // the MJCF of the bodies, relative to the description's folder
    std::string hand_body;
    std::string camera_body;
    CameraConfig camera;
    std::vector<JointConfig> joints;  // kinematic order
    std::size_t wrist_joint = 0;      // [robot] wrist_joint, revolute: turns the hand in front of the camera
                                      // while the hand model is built (BuildHandModelConfig::wrist_joint)
    std::string behaviours_toml;      // the [behaviours] tables as TOML text ("" when the file has none),
                                      // read by read_behaviour_settings (chain/behaviour_settings.hpp)

    // The index of the joint with this name, or -1.
    int joint_index(std::string_view joint_name) const;
};

// A joint's name goes into files other programs read (the DH table's CSV, the URDF) as it is: letters,
// digits, '_', '-' and '.' only.
bool is_joint_name(std::string_view name);

// The schema version this loader reads.
inline constexpr int robot_config_schema = 1;

// Reads and checks a robot description. On failure config is left unspecified and the status
// (invalid_argument, or io_error when the file cannot be read) says what is wrong and where. A key the
// schema does not know is refused too, with the known key it most likely meant.
Status load_robot_config(const std::string &path, RobotConfig &config);

// The same from text already in memory; file names the text in messages.
Status parse_robot_config(std::string_view text, const std::string &file, RobotConfig &config);

}  // namespace amb::host
