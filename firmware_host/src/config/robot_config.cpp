// robot_config.cpp: reads a robot description with toml++ and checks every key the firmware uses.
#include "amb/host/robot_config.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "amb/host/joint_units.hpp"

namespace amb::host {

JointRange JointConfig::exploratory_limits() const {
    // Sec. 5.1.1: the exploratory joint space [min(theta_low + alpha, 0), max(theta_high - alpha, 0)].
    return {std::min(limits.lower_rad + homing_uncertainty_rad, 0.0),
            std::max(limits.upper_rad - homing_uncertainty_rad, 0.0)};
}

int RobotConfig::joint_index(std::string_view joint_name) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == joint_name) return static_cast<int>(i);
    return -1;
}

namespace {

std::string type_name(const toml::node &node) {
    switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
    }
}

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

private:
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
        fail(key_path, std::string("must be ") + wanted + ", got " + type_name(node));
    }

    const std::string &file_;
    Status &error_;
};

bool positive(double v) { return v > 0.0; }
bool non_negative(double v) { return v >= 0.0; }
bool at_most_zero(double v) { return v <= 0.0; }

void read_robot(KeyReader &r, const toml::table &root, RobotConfig &config) {
    const toml::table *robot = r.table(root, "robot");
    if (!robot) return;
    r.string(*robot, "robot", "name", config.name);
    r.string(*robot, "robot", "model", config.model);
    r.string(*robot, "robot", "hand_body", config.hand_body);
    r.string(*robot, "robot", "camera_body", config.camera_body);
}

void read_camera(KeyReader &r, const toml::table &root, CameraConfig &camera) {
    const toml::table *t = r.table(root, "camera");
    if (!t) return;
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

void read_joint(KeyReader &r, const toml::table &t, std::size_t index, JointConfig &joint) {
    std::string where = "joint[" + std::to_string(index) + "]";
    r.string(t, where, "name", joint.name);
    if (r.failed()) return;
    where += " (" + joint.name + ")";
    r.string(t, where, "group", joint.group);
    r.number(t, where, "lower_rad", joint.limits.lower_rad, at_most_zero, "<= 0 (the zero pose lies in the range)");
    r.number(t, where, "upper_rad", joint.limits.upper_rad, non_negative, ">= 0 (the zero pose lies in the range)");
    const double lower = joint.limits.lower_rad;
    if (!r.failed() && !(joint.limits.upper_rad > lower))
        r.fail(where + ".upper_rad", "must be > lower_rad, got " + number_text(joint.limits.upper_rad));
    r.number(t, where, "max_speed_rad_s", joint.max_speed_rad_s, positive, "> 0");
    r.number(t, where, "max_accel_rad_s2", joint.max_accel_rad_s2, positive, "> 0");
    r.number(t, where, "homing_uncertainty_rad", joint.homing_uncertainty_rad, non_negative, ">= 0");
    r.integer(t, where, "encoder_counts_per_rev", joint.encoder_counts_per_rev, 1, 1 << 24);
    r.number(t, where, "gear_ratio", joint.gear_ratio, positive, "> 0");
    std::int64_t node_id = 0;
    r.integer(t, where, "can_node_id", node_id, 1, 127);
    joint.can_node_id = static_cast<int>(node_id);
    if (r.failed()) return;
    // The EPOS position objects are int32 ticks: the whole range must be representable.
    const double reach_ticks = std::max(-lower, joint.limits.upper_rad) * JointUnits(joint).ticks_per_rad();
    if (reach_ticks >= static_cast<double>(std::numeric_limits<std::int32_t>::max()))
        r.fail(where + ".gear_ratio", "with encoder_counts_per_rev gives more ticks than an int32 position holds");
}

void read_joints(KeyReader &r, const toml::table &root, std::vector<JointConfig> &joints) {
    if (r.failed()) return;
    const toml::node *node = root.get("joint");
    if (!node) return r.fail("joint", "missing (at least one [[joint]] table)");
    const toml::array *array = node->as_array();
    if (!array || !array->is_array_of_tables())
        return r.fail("joint", "must be an array of tables ([[joint]]), got " + type_name(*node));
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
    read_robot(r, root, config);
    read_camera(r, root, config.camera);
    read_joints(r, root, config.joints);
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
