// model_json.cpp: the kinematic model to and from JSON (nlohmann::json).
#include "model_json.hpp"

#include <climits>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "atomic_file.hpp"

namespace amb::host {

namespace {

using nlohmann::json;

constexpr int model_schema = 1;
constexpr const char *model_kind = "amb.kinematic_model";

json vec3(const double *v) { return json::array({v[0], v[1], v[2]}); }

// Reading with messages that name the file and the key.
class Reader {
public:
    explicit Reader(const std::string &file) : file_(file) {}

    Status fail(const std::string &key, const std::string &what) const {
        return Status::error(Status::Code::invalid_argument, file_ + ": " + key + ": " + what);
    }

    Status number(const json &object, const std::string &key, const std::string &where, double &out) const {
        if (!object.contains(key)) return fail(where + key, "missing");
        if (!object[key].is_number()) return fail(where + key, "must be a number");
        out = object[key].get<double>();
        return Status::ok();
    }

    // A whole number within [lowest, highest] (a larger one is not cut down to fit an int).
    Status integer(const json &object, const std::string &key, const std::string &where, long long lowest,
                   long long highest, int &out) const {
        if (!object.contains(key) || !object[key].is_number_integer()) return fail(where + key, "must be an integer");
        const bool too_large = object[key].is_number_unsigned() && object[key].get<unsigned long long>() >
                                                                       static_cast<unsigned long long>(highest);
        const long long value = object[key].get<long long>();
        if (too_large || value < lowest || value > highest)
            return fail(where + key, "must be an integer from " + std::to_string(lowest) + " to " + std::to_string(highest));
        out = static_cast<int>(value);
        return Status::ok();
    }

    Status numbers(const json &value, std::size_t n, const std::string &key, double *out) const {
        if (!value.is_array() || value.size() != n) return fail(key, "must be " + std::to_string(n) + " numbers");
        for (std::size_t i = 0; i < n; ++i) {
            if (!value[i].is_number()) return fail(key, "must be " + std::to_string(n) + " numbers");
            out[i] = value[i].get<double>();
        }
        return Status::ok();
    }

private:
    std::string file_;
};

}  // namespace

std::string model_to_json(const KinematicModel &model) {
    json joints = json::array();
    for (const ModelJoint &j : model.joints) {
        joints.push_back({{"name", j.name},
                          {"type", j.joint.type == AMB_JOINT_PRISMATIC ? "prismatic" : "revolute"},
                          {"robot_joint", j.joint.robot_joint},
                          {"direction", vec3(j.joint.direction)},
                          {"point", vec3(j.joint.point)},
                          {"reference_position", j.joint.reference_position},
                          {"lower", j.limits.lower_rad},
                          {"upper", j.limits.upper_rad},
                          {"max_speed", j.max_speed},
                          {"measurement",
                           {{"poses", j.measurement.poses},
                            {"direction_sigma_rad", j.measurement.direction_sigma_rad},
                            {"point_sigma_m", j.measurement.point_sigma_m},
                            {"motion_per_reading", j.measurement.motion_per_reading}}}});
    }
    json hand = json::array();
    for (int r = 0; r < 4; ++r)
        hand.push_back(json::array({model.T_cam_hand_reference[4 * r], model.T_cam_hand_reference[4 * r + 1],
                                    model.T_cam_hand_reference[4 * r + 2], model.T_cam_hand_reference[4 * r + 3]}));
    const json document = {{"schema", model_schema}, {"kind", model_kind},   {"robot", model.robot},
                           {"T_cam_hand_reference", hand}, {"joints", joints}};
    return document.dump(2) + "\n";
}

Status model_from_json(const std::string &text, const std::string &file, KinematicModel &model) {
    const Reader in(file);
    const json document = json::parse(text, nullptr, false);
    if (document.is_discarded()) return in.fail("(document)", "is not valid JSON");
    if (!document.is_object()) return in.fail("(document)", "must be an object");
    int schema = 0;
    if (!in.integer(document, "schema", "", 0, INT_MAX, schema) || schema != model_schema)
        return in.fail("schema", "must be " + std::to_string(model_schema));
    if (!document.contains("kind") || document["kind"] != model_kind)
        return in.fail("kind", std::string("must be \"") + model_kind + "\"");
    KinematicModel read;
    if (!document.contains("robot") || !document["robot"].is_string()) return in.fail("robot", "must be a string");
    read.robot = document["robot"].get<std::string>();

    if (!document.contains("T_cam_hand_reference") || !document["T_cam_hand_reference"].is_array() ||
        document["T_cam_hand_reference"].size() != 4)
        return in.fail("T_cam_hand_reference", "must be 4 rows of 4 numbers");
    for (int r = 0; r < 4; ++r) {
        const std::string key = "T_cam_hand_reference[" + std::to_string(r) + "]";
        if (Status s = in.numbers(document["T_cam_hand_reference"][r], 4, key, &read.T_cam_hand_reference[4 * r]); !s)
            return s;
    }

    if (!document.contains("joints") || !document["joints"].is_array()) return in.fail("joints", "must be an array");
    for (std::size_t i = 0; i < document["joints"].size(); ++i) {
        const json &j = document["joints"][i];
        const std::string where = "joints[" + std::to_string(i) + "].";
        if (!j.is_object()) return in.fail("joints[" + std::to_string(i) + "]", "must be an object");
        ModelJoint joint;
        if (!j.contains("name") || !j["name"].is_string()) return in.fail(where + "name", "must be a string");
        joint.name = j["name"].get<std::string>();
        if (!j.contains("type") || (j["type"] != "revolute" && j["type"] != "prismatic"))
            return in.fail(where + "type", "must be \"revolute\" or \"prismatic\"");
        joint.joint.type = j["type"] == "prismatic" ? AMB_JOINT_PRISMATIC : AMB_JOINT_REVOLUTE;
        if (Status s = in.integer(j, "robot_joint", where, 0, INT_MAX, joint.joint.robot_joint); !s) return s;
        if (!j.contains("direction")) return in.fail(where + "direction", "missing");
        if (Status s = in.numbers(j["direction"], 3, where + "direction", joint.joint.direction); !s) return s;
        if (!j.contains("point")) return in.fail(where + "point", "missing");
        if (Status s = in.numbers(j["point"], 3, where + "point", joint.joint.point); !s) return s;
        if (Status s = in.number(j, "reference_position", where, joint.joint.reference_position); !s) return s;
        if (Status s = in.number(j, "lower", where, joint.limits.lower_rad); !s) return s;
        if (Status s = in.number(j, "upper", where, joint.limits.upper_rad); !s) return s;
        if (Status s = in.number(j, "max_speed", where, joint.max_speed); !s) return s;
        if (j.contains("measurement")) {
            const json &m = j["measurement"];
            const std::string at = where + "measurement.";
            if (!m.is_object()) return in.fail(where + "measurement", "must be an object");
            if (Status s = in.integer(m, "poses", at, 0, INT_MAX, joint.measurement.poses); !s) return s;
            if (Status s = in.number(m, "direction_sigma_rad", at, joint.measurement.direction_sigma_rad); !s) return s;
            if (Status s = in.number(m, "point_sigma_m", at, joint.measurement.point_sigma_m); !s) return s;
            if (Status s = in.number(m, "motion_per_reading", at, joint.measurement.motion_per_reading); !s) return s;
        }
        read.joints.push_back(joint);
    }
    if (Status s = check_model(read); !s) return Status::error(s.code(), file + ": " + s.message());
    model = std::move(read);
    return Status::ok();
}

Status write_model_json(const KinematicModel &model, const std::string &path) {
    if (Status s = check_model(model); !s) return s;
    return write_file_atomically(path, model_to_json(model));
}

Status read_model_json(const std::string &path, KinematicModel &model) {
    std::ifstream file(path);
    if (!file) return Status::error(Status::Code::io_error, path + ": cannot be read");
    std::ostringstream text;
    text << file.rdbuf();
    return model_from_json(text.str(), path, model);
}

}  // namespace amb::host
