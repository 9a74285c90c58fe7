// kinematic_model.cpp: checking a kinematic model and giving it to libcore.
#include "kinematic_model.hpp"

#include "config/robot_config.hpp"

#include <set>

namespace amb::host {

Status check_model(const KinematicModel &model) {
    auto bad = [](const std::string &what) { return Status::error(Status::Code::invalid_argument, what); };
    if (model.joints.empty()) return bad("the model has no joints");
    std::set<std::string> names;
    std::vector<bool> driven(model.joints.size(), false);
    for (std::size_t i = 0; i < model.joints.size(); ++i) {
        const ModelJoint &j = model.joints[i];
        const std::string where = "joints[" + std::to_string(i) + "] (" + j.name + ")";
        if (j.name.empty()) return bad("joints[" + std::to_string(i) + "]: the name is empty");
        if (!is_joint_name(j.name))
            return bad("joints[" + std::to_string(i) + "].name: letters, digits, '_', '-' and '.' only");
        if (!names.insert(j.name).second) return bad(where + ": the name is used twice");
        const int r = j.joint.robot_joint;
        if (r < 0 || r >= static_cast<int>(model.joints.size()) || driven[r])
            return bad(where + ".robot_joint: " + std::to_string(r) + " does not number the joints 0.." +
                       std::to_string(model.joints.size() - 1) + " once each");
        driven[r] = true;
        if (!(j.limits.lower_rad <= j.limits.upper_rad))
            return bad(where + ".limits: [" + std::to_string(j.limits.lower_rad) + ", " +
                       std::to_string(j.limits.upper_rad) + "] is empty");
        if (!(j.max_speed >= 0.0)) return bad(where + ".max_speed: must be >= 0");
        if (!(j.joint.reference_position >= j.limits.lower_rad && j.joint.reference_position <= j.limits.upper_rad))
            return bad(where + ".reference_position: " + std::to_string(j.joint.reference_position) +
                       " is outside its limits");
        if (j.measurement.poses < 0) return bad(where + ".measurement.poses: must be >= 0");
    }
    std::unique_ptr<ModelChain> chain;
    return ModelChain::make(model, chain);
}

Status ModelChain::make(const KinematicModel &model, std::unique_ptr<ModelChain> &out) {
    if (model.joints.empty()) return Status::error(Status::Code::invalid_argument, "the model has no joints");
    const amb_chain_config config{static_cast<std::int32_t>(model.joints.size())};
    std::unique_ptr<ModelChain> made(new ModelChain());
    if (Status s = made->chain_.create(config, amb_chain_check_config, amb_chain_bytes_required, amb_chain_init,
                                       "kinematic chain");
        !s)
        return s;
    std::vector<amb_joint> joints;
    for (const ModelJoint &j : model.joints) joints.push_back(j.joint);
    if (amb_chain_set(made->chain_.handle, joints.data(), static_cast<std::int32_t>(joints.size()),
                      model.T_cam_hand_reference.data()) != AMB_OK)
        return Status::error(Status::Code::invalid_argument, amb_chain_last_error(made->chain_.handle));
    out = std::move(made);
    return Status::ok();
}

std::vector<double> reference_readings(const KinematicModel &model) {
    std::vector<double> q(model.joints.size(), 0.0);
    for (const ModelJoint &j : model.joints)
        if (j.joint.robot_joint >= 0 && j.joint.robot_joint < static_cast<int>(q.size()))
            q[j.joint.robot_joint] = j.joint.reference_position;
    return q;
}

}  // namespace amb::host
