// behaviour_settings.cpp: the [behaviours] tables read by one list of keys per table, each key bound to
// its field with the rule its value must follow.
#include "behaviour_settings.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <variant>

#include <toml++/toml.h>

#include "config/toml_value_kind.hpp"

namespace amb::host {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// A number's rule: lowest < value (or <=, closed) and value <= highest.
struct Range {
    double lowest = 0.0;
    bool closed = true;
    double highest = infinity;
};
constexpr Range positive{0.0, false};
constexpr Range non_negative{0.0, true};
constexpr Range fraction{0.0, false, 1.0};
constexpr Range at_least_one{1.0, true};

template <class Settings>
using Field = std::variant<double Settings::*, int Settings::*, bool Settings::*, std::string Settings::*,
                           std::vector<std::string> Settings::*>;

template <class Settings>
struct Key {
    const char *name;
    Field<Settings> field;
    Range range{};            // numbers
    bool required = false;    // joint names
};

const std::vector<Key<FindHandSettings>> &find_hand_keys() {
    using S = FindHandSettings;
    static const std::vector<Key<S>> keys{
        {"wave_joint", &S::wave_joint, {}, true},
        {"amplitude_rad", &S::amplitude_rad, positive},
        {"frequency_hz", &S::frequency_hz, positive},
        {"cycles", &S::cycles, positive},
        {"hold_s", &S::hold_s, non_negative},
        {"settle_s", &S::settle_s, non_negative},
        {"second_frequency_hz", &S::second_frequency_hz, positive},
        {"second_amplitude_rad", &S::second_amplitude_rad, non_negative},
        {"search_radius_px", &S::search_radius_px, {1.0, true, 32.0}},
        {"subpixel", &S::subpixel},
        {"still_margin", &S::still_margin, non_negative},
        {"normalise_brightness", &S::normalise_brightness},
        {"smoothing_frames", &S::smoothing_frames, at_least_one},
        {"lambda_hand", &S::lambda_hand, fraction},
        {"min_blocks", &S::min_blocks, at_least_one},
        {"merge_gap_px", &S::merge_gap_px, non_negative},
        {"rival_blocks", &S::rival_blocks, at_least_one},
        {"rival_fraction", &S::rival_fraction, fraction},
        {"frame_timeout_s", &S::frame_timeout_s, positive},
    };
    return keys;
}

const std::vector<Key<CentreSettings>> &centre_keys() {
    using S = CentreSettings;
    static const std::vector<Key<S>> keys{
        {"joints", &S::joints, {}, true},
        {"exploratory_step_rad", &S::exploratory_step_rad, positive},
        {"gain", &S::gain, positive},
        {"epsilon_hand_px", &S::epsilon_hand_px, positive},
        {"max_iterations", &S::max_iterations, non_negative},
        {"max_step_rad", &S::max_step_rad, positive},
        {"search_radius_px", &S::search_radius_px, at_least_one},
        {"min_score", &S::min_score, fraction},
        {"still_frames", &S::still_frames, at_least_one},
        {"still_px", &S::still_px, non_negative},
        {"max_settle_frames", &S::max_settle_frames, at_least_one},
        {"take_up_rad", &S::take_up_rad, non_negative},
    };
    return keys;
}

const std::vector<Key<HandModelSettings>> &hand_model_keys() {
    using S = HandModelSettings;
    static const std::vector<Key<S>> keys{
        {"turn_rad", &S::turn_rad, {0.0, false, M_PI}},
        {"speed_rad_s", &S::speed_rad_s, positive},
        {"limit_margin_rad", &S::limit_margin_rad, non_negative},
        {"left_behind_tolerance_m", &S::left_behind_tolerance_m, non_negative},
        {"start_from_wave_blocks", &S::start_from_wave_blocks},
        {"static_tolerance_m", &S::static_tolerance_m, non_negative},
        {"static_baseline_deg", &S::static_baseline_deg, {0.0, true, 90.0}},
        {"max_lost_fraction", &S::max_lost_fraction, {0.0, true, 1.0}},
        {"distal_turn_rad", &S::distal_turn_rad, positive},
        {"distal_rounds", &S::distal_rounds, non_negative},
        {"distal_wrist_turn_rad", &S::distal_wrist_turn_rad, {0.0, true, M_PI}},
        {"phi_model_deg", &S::phi_model_deg, {0.0, false, 90.0}},
        {"d_max_m", &S::d_max_m, positive},
        {"merge_normal_angle_deg", &S::merge_normal_angle_deg, {0.0, true, 90.0}},
        {"confirm_count", &S::confirm_count, non_negative},
        {"confirm_merges", &S::confirm_merges, non_negative},
        {"capacity", &S::capacity, at_least_one},
        {"max_depth_step_m", &S::max_depth_step_m, positive},
        {"erosion_radius_px", &S::erosion_radius_px, {0.0, true, 8.0}},
        {"normal_smoothing_px", &S::normal_smoothing_px, {0.0, true, 8.0}},
        {"subpixel_matching", &S::subpixel_matching},
        {"model_normals", &S::model_normals},
        {"coarse_stride", &S::coarse_stride, {1.0, true, 16.0}},
        {"max_iterations", &S::max_iterations, at_least_one},
        {"max_distance_m", &S::max_distance_m, positive},
        {"fine_max_distance_m", &S::fine_max_distance_m, non_negative},
        {"predict_motion", &S::predict_motion},
        {"max_normal_angle_deg", &S::max_normal_angle_deg, {0.0, false, 90.0}},
        {"rect_padding_px", &S::rect_padding_px, non_negative},
        {"near_quantile", &S::near_quantile, {0.0, true, 1.0}},
        {"near_margin_m", &S::near_margin_m, non_negative},
        {"frame_timeout_s", &S::frame_timeout_s, positive},
    };
    return keys;
}

const std::vector<Key<KinematicsSettings>> &kinematics_keys() {
    using S = KinematicsSettings;
    static const std::vector<Key<S>> keys{
        {"sweep_fraction", &S::sweep_fraction, fraction},
        {"max_sweep", &S::max_sweep, positive},
        {"limit_margin", &S::limit_margin, non_negative},
        {"speed_fraction", &S::speed_fraction, fraction},
        {"max_sweep_speed", &S::max_sweep_speed, positive},
        {"min_span_fraction", &S::min_span_fraction, fraction},
        {"max_gain_error", &S::max_gain_error, fraction},
        {"min_rotation_rad", &S::min_rotation_rad, positive},
        {"max_attempts", &S::max_attempts, at_least_one},
        {"reference_frames", &S::reference_frames, at_least_one},
        {"max_lost_frames", &S::max_lost_frames, at_least_one},
        {"max_robot_time_s", &S::max_robot_time_s, positive},
        {"take_up", &S::take_up, non_negative},
    };
    return keys;
}

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    // TOML needs a float to look like one.
    std::string s = text;
    if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
    return s;
}

std::string rule_text(const Range &r) {
    if (r.highest == infinity) return std::string(r.closed ? ">= " : "> ") + number_text(r.lowest);
    return std::string("in ") + (r.closed ? "[" : "(") + number_text(r.lowest) + ", " + number_text(r.highest) + "]";
}

bool obeys(const Range &r, double v) { return (r.closed ? v >= r.lowest : v > r.lowest) && v <= r.highest; }

// Reads one table into settings; the first problem becomes the status.
class TableReader {
public:
    TableReader(const RobotConfig &robot, const std::string &table) : robot_(robot), where_("behaviours." + table) {}

    template <class Settings>
    Status read(const toml::table *table, const std::vector<Key<Settings>> &keys, Settings &settings) {
        if (table) {
            for (const auto &[name, node] : *table) {
                const std::string key(name.str());
                bool known = false;
                for (const Key<Settings> &k : keys) known = known || key == k.name;
                if (!known) return fail(key, "not a key of this table (" + names(keys) + ")");
            }
        }
        for (const Key<Settings> &k : keys) {
            const toml::node *node = table ? table->get(k.name) : nullptr;
            if (!node) {
                if (k.required) return fail(k.name, "missing");
                continue;
            }
            if (Status s = std::visit([&](auto member) { return set(*node, k, settings.*member); }, k.field); !s)
                return s;
        }
        return Status::ok();
    }

    Status fail(const std::string &key, const std::string &what) const {
        return Status::error(Status::Code::invalid_argument, robot_.file + ": " + where_ + "." + key + ": " + what);
    }

    // A joint of the robot, revolute when it must turn.
    Status check_joint(const std::string &key, const std::string &name, bool revolute) const {
        const int index = robot_.joint_index(name);
        if (index < 0) return fail(key, "'" + name + "' is not a joint of the file");
        if (revolute && robot_.joints[index].type != JointType::revolute)
            return fail(key, "'" + name + "' is prismatic: it must turn");
        return Status::ok();
    }

private:
    template <class Settings>
    static std::string names(const std::vector<Key<Settings>> &keys) {
        std::string text;
        for (const Key<Settings> &k : keys) text += (text.empty() ? "" : ", ") + std::string(k.name);
        return text;
    }

    template <class Settings>
    Status set(const toml::node &node, const Key<Settings> &k, double &out) const {
        if (!node.is_number()) return fail(k.name, std::string("must be a number, got ") + toml_value_kind(node));
        out = node.value<double>().value_or(std::nan(""));
        if (!std::isfinite(out)) return fail(k.name, "must be finite, got " + number_text(out));
        if (!obeys(k.range, out)) return fail(k.name, "must be " + rule_text(k.range) + ", got " + number_text(out));
        return Status::ok();
    }
    template <class Settings>
    Status set(const toml::node &node, const Key<Settings> &k, int &out) const {
        if (!node.is_integer()) return fail(k.name, std::string("must be an integer, got ") + toml_value_kind(node));
        const std::int64_t v = node.as_integer()->get();
        const Range &r = k.range;
        const bool open_above = r.highest == infinity;
        const double highest = open_above ? std::numeric_limits<int>::max() : r.highest;
        if (!obeys({r.lowest, r.closed, highest}, static_cast<double>(v))) {
            const std::string low = std::to_string(static_cast<long long>(r.lowest));
            const std::string rule = open_above ? (r.closed ? ">= " : "> ") + low
                                                : "in " + low + ".." + std::to_string(static_cast<long long>(highest));
            return fail(k.name, "must be " + rule + ", got " + std::to_string(v));
        }
        out = static_cast<int>(v);
        return Status::ok();
    }
    template <class Settings>
    Status set(const toml::node &node, const Key<Settings> &k, bool &out) const {
        if (!node.is_boolean()) return fail(k.name, std::string("must be true or false, got ") + toml_value_kind(node));
        out = node.as_boolean()->get();
        return Status::ok();
    }
    template <class Settings>
    Status set(const toml::node &node, const Key<Settings> &k, std::string &out) const {
        if (!node.is_string()) return fail(k.name, std::string("must be a string, got ") + toml_value_kind(node));
        out = node.as_string()->get();
        return Status::ok();
    }
    template <class Settings>
    Status set(const toml::node &node, const Key<Settings> &k, std::vector<std::string> &out) const {
        const toml::array *array = node.as_array();
        if (!array || array->empty()) return fail(k.name, "must be a non-empty array of joint names");
        out.clear();
        for (const toml::node &item : *array) {
            if (!item.is_string()) return fail(k.name, std::string("must hold joint names, got ") + toml_value_kind(item));
            out.push_back(item.as_string()->get());
        }
        return Status::ok();
    }

    const RobotConfig &robot_;
    std::string where_;
};

// Merges overrides over base, table by table and key by key.
void merge_tables(toml::table &base, const toml::table &overrides) {
    for (const auto &[name, node] : overrides) {
        toml::node *existing = base.get(name);
        if (existing && existing->is_table() && node.is_table()) merge_tables(*existing->as_table(), *node.as_table());
        else base.insert_or_assign(name, node);
    }
}

Status parse_toml(std::string_view text, const std::string &file, toml::table &out) {
    try {
        out = toml::parse(text, file);
    } catch (const toml::parse_error &e) {
        return Status::error(Status::Code::invalid_argument,
                             file + ":" + std::to_string(e.source().begin.line) + ": not valid TOML: " +
                                 std::string(e.description()));
    }
    return Status::ok();
}

template <class Settings>
void write_keys(std::ostringstream &out, const std::vector<Key<Settings>> &keys, const Settings &settings) {
    for (const Key<Settings> &k : keys) {
        out << k.name << " = ";
        std::visit(
            [&](auto member) {
                const auto &value = settings.*member;
                using T = std::decay_t<decltype(value)>;
                if constexpr (std::is_same_v<T, double>) out << number_text(value);
                else if constexpr (std::is_same_v<T, int>) out << value;
                else if constexpr (std::is_same_v<T, bool>) out << (value ? "true" : "false");
                else if constexpr (std::is_same_v<T, std::string>) out << '"' << value << '"';
                else {
                    out << '[';
                    for (std::size_t i = 0; i < value.size(); ++i) out << (i ? ", " : "") << '"' << value[i] << '"';
                    out << ']';
                }
            },
            k.field);
        out << '\n';
    }
}

}  // namespace

const std::vector<std::string> &behaviour_tables() {
    static const std::vector<std::string> tables{"find_hand", "centre", "hand_model", "kinematics"};
    return tables;
}

Status read_behaviour_settings(const RobotConfig &robot, std::string_view overrides_toml, BehaviourSettings &settings) {
    settings = BehaviourSettings{};
    toml::table tables, overrides;
    if (Status s = parse_toml(robot.behaviours_toml, robot.file, tables); !s) return s;
    if (Status s = parse_toml(overrides_toml, "the overrides", overrides); !s) return s;
    merge_tables(tables, overrides);
    for (const auto &[name, node] : tables) {
        const std::string table(name.str());
        bool known = false;
        for (const std::string &t : behaviour_tables()) known = known || t == table;
        if (!known) return Status::error(Status::Code::invalid_argument,
                                         robot.file + ": behaviours." + table + ": not a layer's table "
                                         "(find_hand, centre, hand_model, kinematics)");
        if (!node.is_table())
            return Status::error(Status::Code::invalid_argument,
                                 robot.file + ": behaviours." + table + ": must be a table, got " + toml_value_kind(node));
    }
    auto table_of = [&](const char *name) { return tables.get_as<toml::table>(name); };
    TableReader find_hand(robot, "find_hand"), centre(robot, "centre"), hand_model(robot, "hand_model"),
        kinematics(robot, "kinematics");
    if (Status s = find_hand.read(table_of("find_hand"), find_hand_keys(), settings.find_hand); !s) return s;
    if (Status s = find_hand.check_joint("wave_joint", settings.find_hand.wave_joint, true); !s) return s;
    if (Status s = centre.read(table_of("centre"), centre_keys(), settings.centre); !s) return s;
    for (const std::string &joint : settings.centre.joints)
        if (Status s = centre.check_joint("joints", joint, false); !s) return s;
    if (Status s = hand_model.read(table_of("hand_model"), hand_model_keys(), settings.hand_model); !s) return s;
    return kinematics.read(table_of("kinematics"), kinematics_keys(), settings.kinematics);
}

std::string settings_text(const BehaviourSettings &settings, const std::string &table) {
    std::ostringstream out;
    out << '[' << table << "]\n";
    if (table == "find_hand") write_keys(out, find_hand_keys(), settings.find_hand);
    else if (table == "centre") write_keys(out, centre_keys(), settings.centre);
    else if (table == "hand_model") write_keys(out, hand_model_keys(), settings.hand_model);
    else if (table == "kinematics") write_keys(out, kinematics_keys(), settings.kinematics);
    return out.str();
}

}  // namespace amb::host
