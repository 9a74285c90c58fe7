// robot_config.cpp: reads a robot description with toml++ and checks every key the firmware uses.
#include "config/robot_config.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "config/joint_units.hpp"
#include "toml_value_kind.hpp"

namespace amb::host {

const char *joint_type_name(JointType type) { return type == JointType::prismatic ? "prismatic" : "revolute"; }

const char *JointConfig::unit() const { return type == JointType::prismatic ? "m" : "rad"; }

JointRange JointConfig::exploratory_limits() const {
    // Sec. 5.1.1: the exploratory joint space [min(theta_low + alpha, 0), max(theta_high - alpha, 0)].
    return {std::min(limits.lower_rad + homing_uncertainty_rad, 0.0),
            std::max(limits.upper_rad - homing_uncertainty_rad, 0.0)};
}

bool is_joint_name(std::string_view name) {
    if (name.empty()) return false;
    for (const char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
    return true;
}

int RobotConfig::joint_index(std::string_view joint_name) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == joint_name) return static_cast<int>(i);
    return -1;
}

namespace {

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

// Reads keys of one table, remembering the first error as "<file>: <where>.<key>: <what is wrong>".
class KeyReader {
public:
    KeyReader(const std::string &file, Status &first_error) : file_(file), error_(first_error) {}

    bool failed() const { return !error_.is_ok(); }

    void fail(const std::string &key_path, const std::string &what) {
        if (!failed()) error_ = Status::error(Status::Code::invalid_argument, file_ + ": " + key_path + ": " + what);
    }

    const toml::table *table(const toml::table &parent, const std::string &key) {
        const toml::node *node = find(parent, "", key);
        if (!node) return nullptr;
        if (!node->is_table()) return wrong_type(key, "a table", *node), nullptr;
        return node->as_table();
    }

    void string(const toml::table &t, const std::string &where, const std::string &key, std::string &out) {
        const toml::node *node = find(t, where, key);
        if (!node) return;
        if (!node->is_string()) return wrong_type(path(where, key), "a string", *node);
        out = node->as_string()->get();
        if (out.empty()) fail(path(where, key), "must not be empty");
    }

    // A float (an integer is accepted too) that is finite and satisfies valid (described by rule).
    void number(const toml::table &t, const std::string &where, const std::string &key, double &out,
                const std::function<bool(double)> &valid, const char *rule) {
        const toml::node *node = find(t, where, key);
        if (!node) return;
        if (!node->is_number()) return wrong_type(path(where, key), "a number", *node);
        out = node->value<double>().value_or(std::nan(""));
        if (!std::isfinite(out)) return fail(path(where, key), "must be finite, got " + number_text(out));
        if (!valid(out)) fail(path(where, key), std::string("must be ") + rule + ", got " + number_text(out));
    }

    void integer(const toml::table &t, const std::string &where, const std::string &key, std::int64_t &out,
                 std::int64_t lowest, std::int64_t highest) {
        const toml::node *node = find(t, where, key);
        if (!node) return;
        if (!node->is_integer()) return wrong_type(path(where, key), "an integer", *node);
        out = node->as_integer()->get();
        if (out < lowest || out > highest)
            fail(path(where, key), "must be in " + std::to_string(lowest) + ".." + std::to_string(highest) +
                                       ", got " + std::to_string(out));
    }

    // Refuses a key of t that is not among known, naming the known key it most likely meant.
    void only_keys(const toml::table &t, const std::string &where, std::initializer_list<const char *> known) {
        for (const auto &[key, node] : t) {
            (void)node;
            const std::string name(key.str());
            if (failed()) return;
            if (std::find_if(known.begin(), known.end(), [&](const char *k) { return name == k; }) != known.end())
                continue;
            const char *nearest = nullptr;
            std::size_t best = 0;
            for (const char *k : known) {
                const std::size_t d = edit_distance(name, k);
                if (!nearest || d < best) nearest = k, best = d;
            }
            // A suggestion only for a slip (a third of the name's letters at most), not for any key at all.
            const bool slip = nearest && 3 * best <= std::max<std::size_t>(name.size(), 3);
            fail(path(where, name), slip ? std::string("unknown key (did you mean ") + nearest + "?)" : "unknown key");
        }
    }

private:
    // Levenshtein's distance: the fewest letters inserted, removed or replaced to turn a into b.
    static std::size_t edit_distance(const std::string &a, const std::string &b) {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                const std::size_t above = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
                diagonal = above;
            }
        }
        return row[b.size()];
    }

    static std::string path(const std::string &where, const std::string &key) {
        return where.empty() ? key : where + "." + key;
    }

    const toml::node *find(const toml::table &t, const std::string &where, const std::string &key) {
        if (failed()) return nullptr;
        const toml::node *node = t.get(key);
        if (!node) fail(path(where, key), "missing");
        return node;
    }

    void wrong_type(const std::string &key_path, const char *wanted, const toml::node &node) {
        fail(key_path, std::string("must be ") + wanted + ", got " + toml_value_kind(node));
    }

    const std::string &file_;
    Status &error_;
};

bool positive(double v) { return v > 0.0; }
bool non_negative(double v) { return v >= 0.0; }
bool at_most_zero(double v) { return v <= 0.0; }

// The [robot] table; wrist_name gets the wrist joint's name, found among the joints once they are read.
void read_robot(KeyReader &r, const toml::table &root, RobotConfig &config, std::string &wrist_name) {
    const toml::table *robot = r.table(root, "robot");
    if (!robot) return;
    // Unknown keys first: a misspelt key is named as such, not as the right one missing.
    r.only_keys(*robot, "robot", {"name", "model", "hand_body", "camera_body", "wrist_joint"});
    r.string(*robot, "robot", "name", config.name);
    r.string(*robot, "robot", "model", config.model);
    r.string(*robot, "robot", "hand_body", config.hand_body);
    r.string(*robot, "robot", "camera_body", config.camera_body);
    r.string(*robot, "robot", "wrist_joint", wrist_name);
}

void find_wrist_joint(KeyReader &r, const std::string &wrist_name, RobotConfig &config) {
    if (r.failed()) return;
    const int index = config.joint_index(wrist_name);
    if (index < 0) return r.fail("robot.wrist_joint", "'" + wrist_name + "' is not a joint of the file");
    if (config.joints[index].type != JointType::revolute)
        return r.fail("robot.wrist_joint", "'" + wrist_name + "' is prismatic: the wrist joint turns the hand");
    config.wrist_joint = static_cast<std::size_t>(index);
}

void read_camera(KeyReader &r, const toml::table &root, CameraConfig &camera) {
    const toml::table *t = r.table(root, "camera");
    if (!t) return;
    r.only_keys(*t, "camera", {"width", "height", "fx", "fy", "cx", "cy", "rate_hz", "depth_min_m", "depth_max_m",
                               "projector_baseline_m"});
    std::int64_t width = 0, height = 0;
    r.integer(*t, "camera", "width", width, 1, 1 << 16);
    r.integer(*t, "camera", "height", height, 1, 1 << 16);
    camera.width = static_cast<int>(width);
    camera.height = static_cast<int>(height);
    r.number(*t, "camera", "fx", camera.fx, positive, "> 0");
    r.number(*t, "camera", "fy", camera.fy, positive, "> 0");
    const double w = camera.width, h = camera.height;
    r.number(*t, "camera", "cx", camera.cx, [w](double v) { return v >= 0.0 && v < w; }, "inside the image width");
    r.number(*t, "camera", "cy", camera.cy, [h](double v) { return v >= 0.0 && v < h; }, "inside the image height");
    r.number(*t, "camera", "rate_hz", camera.rate_hz, positive, "> 0");
    r.number(*t, "camera", "depth_min_m", camera.depth_min_m, positive, "> 0");
    const double near = camera.depth_min_m;
    r.number(*t, "camera", "depth_max_m", camera.depth_max_m, [near](double v) { return v > near; },
             "> depth_min_m");
    r.number(*t, "camera", "projector_baseline_m", camera.projector_baseline_m, positive, "> 0");
}

// The file's keys of a joint's limits, speed, acceleration and homing uncertainty in its type's unit.
struct UnitKeys {
    const char *lower, *upper, *max_speed, *max_accel, *homing_uncertainty;
    const char *unit_name;
    std::array<const char *, 5> all() const { return {lower, upper, max_speed, max_accel, homing_uncertainty}; }
};

const UnitKeys &unit_keys(JointType type) {
    static const UnitKeys revolute{"lower_rad", "upper_rad", "max_speed_rad_s", "max_accel_rad_s2",
                                   "homing_uncertainty_rad", "radians"};
    static const UnitKeys prismatic{"lower_m", "upper_m", "max_speed_m_s", "max_accel_m_s2", "homing_uncertainty_m",
                                    "metres"};
    return type == JointType::prismatic ? prismatic : revolute;
}

// The optional type key: revolute when absent.
JointType read_joint_type(KeyReader &r, const toml::table &t, const std::string &where) {
    if (!t.contains("type")) return JointType::revolute;
    std::string text;
    r.string(t, where, "type", text);
    if (text == joint_type_name(JointType::prismatic)) return JointType::prismatic;
    if (!r.failed() && text != joint_type_name(JointType::revolute))
        r.fail(where + ".type", "must be \"revolute\" or \"prismatic\", got \"" + text + "\"");
    return JointType::revolute;
}

// A key in the other type's unit (lower_rad on a prismatic joint, say) is an error naming it.
void refuse_other_units(KeyReader &r, const toml::table &t, const std::string &where, JointType type) {
    const UnitKeys &own = unit_keys(type);
    const UnitKeys &other = unit_keys(type == JointType::prismatic ? JointType::revolute : JointType::prismatic);
    const auto own_keys = own.all(), other_keys = other.all();
    for (std::size_t k = 0; k < other_keys.size(); ++k)
        if (t.contains(other_keys[k]))
            return r.fail(where + "." + other_keys[k], std::string("a ") + joint_type_name(type) +
                                                           " joint's values are in " + own.unit_name + ": use " +
                                                           own_keys[k]);
}

void read_joint(KeyReader &r, const toml::table &t, std::size_t index, JointConfig &joint) {
    std::string where = "joint[" + std::to_string(index) + "]";
    r.string(t, where, "name", joint.name);
    if (r.failed()) return;
    if (!is_joint_name(joint.name)) return r.fail(where + ".name", "letters, digits, '_', '-' and '.' only");
    where += " (" + joint.name + ")";
    // Both units' keys are known here: refuse_other_units says what a key in the wrong unit should be.
    const UnitKeys &revolute = unit_keys(JointType::revolute), &prismatic = unit_keys(JointType::prismatic);
    r.only_keys(t, where, {"name", "group", "type", revolute.lower, revolute.upper, revolute.max_speed, revolute.max_accel,
                           revolute.homing_uncertainty, prismatic.lower, prismatic.upper, prismatic.max_speed,
                           prismatic.max_accel, prismatic.homing_uncertainty, "encoder_counts_per_rev", "gear_ratio",
                           "lead_m", "can_node_id"});
    r.string(t, where, "group", joint.group);
    joint.type = read_joint_type(r, t, where);
    refuse_other_units(r, t, where, joint.type);
    const UnitKeys &keys = unit_keys(joint.type);
    r.number(t, where, keys.lower, joint.limits.lower_rad, at_most_zero, "<= 0 (the zero pose lies in the range)");
    r.number(t, where, keys.upper, joint.limits.upper_rad, non_negative, ">= 0 (the zero pose lies in the range)");
    const double lower = joint.limits.lower_rad;
    if (!r.failed() && !(joint.limits.upper_rad > lower))
        r.fail(where + "." + keys.upper,
               std::string("must be > ") + keys.lower + ", got " + number_text(joint.limits.upper_rad));
    r.number(t, where, keys.max_speed, joint.max_speed_rad_s, positive, "> 0");
    r.number(t, where, keys.max_accel, joint.max_accel_rad_s2, positive, "> 0");
    // Sec. 5.1.1's exploratory space [min(lower + alpha, 0), max(upper - alpha, 0)] must leave room to move.
    const double reach = std::max(-lower, joint.limits.upper_rad);
    r.number(t, where, keys.homing_uncertainty, joint.homing_uncertainty_rad,
             [reach](double v) { return v >= 0.0 && v < reach; }, ">= 0 and less than the farther limit");
    r.integer(t, where, "encoder_counts_per_rev", joint.encoder_counts_per_rev, 1, 1 << 24);
    r.number(t, where, "gear_ratio", joint.gear_ratio, positive, "> 0");
    if (joint.type == JointType::prismatic)
        r.number(t, where, "lead_m", joint.lead_m, positive, "> 0");
    else if (t.contains("lead_m"))
        r.fail(where + ".lead_m", "only a prismatic joint has a lead screw");
    std::int64_t node_id = 0;
    r.integer(t, where, "can_node_id", node_id, 1, 127);
    joint.can_node_id = static_cast<int>(node_id);
    if (r.failed()) return;
    // The EPOS position objects are int32 ticks: the whole range must be representable.
    const double reach_ticks = std::max(-lower, joint.limits.upper_rad) * JointUnits(joint).ticks_per_rad();
    if (reach_ticks >= static_cast<double>(std::numeric_limits<std::int32_t>::max()))
        r.fail(where + ".gear_ratio", "with encoder_counts_per_rev gives more ticks than an int32 position holds");
}

// The [behaviours] tables are the chain's to check (chain/behaviour_settings.hpp); here they are kept as text.
void keep_behaviours(KeyReader &r, const toml::table &root, std::string &text) {
    if (r.failed() || !root.contains("behaviours")) return;
    const toml::table *behaviours = r.table(root, "behaviours");
    if (!behaviours) return;
    std::ostringstream out;
    out << *behaviours;
    text = out.str();
}

void read_joints(KeyReader &r, const toml::table &root, std::vector<JointConfig> &joints) {
    if (r.failed()) return;
    const toml::node *node = root.get("joint");
    if (!node) return r.fail("joint", "missing (at least one [[joint]] table)");
    const toml::array *array = node->as_array();
    if (!array || !array->is_array_of_tables())
        return r.fail("joint", std::string("must be an array of tables ([[joint]]), got ") + toml_value_kind(*node));
    if (array->empty()) return r.fail("joint", "must have at least one [[joint]] table");
    std::set<std::string> names;
    std::set<int> node_ids;
    for (std::size_t i = 0; i < array->size() && !r.failed(); ++i) {
        JointConfig joint;
        read_joint(r, *array->get(i)->as_table(), i, joint);
        if (r.failed()) return;
        const std::string where = "joint[" + std::to_string(i) + "] (" + joint.name + ")";
        if (!names.insert(joint.name).second) return r.fail(where + ".name", "duplicate joint name");
        if (!node_ids.insert(joint.can_node_id).second)
            return r.fail(where + ".can_node_id",
                          "duplicate CAN node ID " + std::to_string(joint.can_node_id));
        joints.push_back(joint);
    }
}

}  // namespace

Status parse_robot_config(std::string_view text, const std::string &file, RobotConfig &config) {
    config = RobotConfig{};
    config.file = file;
    toml::table root;
    try {
        root = toml::parse(text, file);
    } catch (const toml::parse_error &e) {
        const auto &begin = e.source().begin;
        return Status::error(Status::Code::invalid_argument,
                             file + ":" + std::to_string(begin.line) + ":" + std::to_string(begin.column) +
                                 ": not valid TOML: " + std::string(e.description()));
    }
    Status status;
    KeyReader r(file, status);
    std::int64_t schema = 0;
    r.integer(root, "", "schema", schema, 1, std::numeric_limits<std::int64_t>::max());
    if (!r.failed() && schema != robot_config_schema)
        r.fail("schema", "must be " + std::to_string(robot_config_schema) +
                             " (the version this program reads), got " + std::to_string(schema));
    config.schema = static_cast<int>(schema);
    std::string wrist_name;
    r.only_keys(root, "", {"schema", "robot", "camera", "joint", "behaviours"});
    read_robot(r, root, config, wrist_name);
    read_camera(r, root, config.camera);
    read_joints(r, root, config.joints);
    find_wrist_joint(r, wrist_name, config);
    keep_behaviours(r, root, config.behaviours_toml);
    return status;
}

Status load_robot_config(const std::string &path, RobotConfig &config) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::error(Status::Code::io_error, path + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return Status::error(Status::Code::io_error, path + ": read failed");
    return parse_robot_config(text.str(), path, config);
}

}  // namespace amb::host
