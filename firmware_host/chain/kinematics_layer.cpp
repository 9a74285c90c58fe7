// kinematics_layer.cpp: IdentifyKinematics (Sec. 4.2.4) with the hand tracked by the hand model's tracker:
// every joint swept, its axis fitted, the zero-reference model assembled. Files: model.json (read back by
// the onboard program), model.urdf and dh.csv.
#include "dh_table.hpp"
#include "identify_kinematics.hpp"
#include "layer_configs.hpp"
#include "layers.hpp"
#include "model_json.hpp"
#include "urdf.hpp"

namespace amb::host {
namespace {

// The tracked hand, telling the chain which joint is being swept.
class SweepReportingSource : public HandPoseSource {
public:
    SweepReportingSource(HandPoseSource &inner, const std::unique_ptr<IdentifyKinematics> &behaviour,
                         const LayerContext &context)
        : inner_(inner), behaviour_(behaviour), context_(context) {}

    Status next(HandObservation &observation) override {
        const std::size_t done = behaviour_ ? behaviour_->joints().size() : 0;
        if (done != reported_ || !started_) {
            const std::size_t total = context_.robot_config.joints.size();
            context_.set_step(done < total ? "sweeping " + context_.robot_config.joints[done].name + " (joint " +
                                                 std::to_string(done + 1) + " of " + std::to_string(total) + ")"
                                           : "returning home");
            reported_ = done;
            started_ = true;
        }
        return inner_.next(observation);
    }

private:
    HandPoseSource &inner_;
    const std::unique_ptr<IdentifyKinematics> &behaviour_;
    const LayerContext &context_;
    std::size_t reported_ = 0;
    bool started_ = false;
};

nlohmann::json joint_figures(const JointIdentification &id) {
    return {{"name", id.name},
            {"type", id.fit.joint.type == AMB_JOINT_PRISMATIC ? "prismatic" : "revolute"},
            {"attempts", id.attempts},
            {"poses", id.fit.poses},
            {"motion_per_reading", id.fit.motion_per_reading},
            {"direction_sigma_deg", id.fit.direction_sigma_rad * 180.0 / M_PI},
            {"point_sigma_mm", id.fit.point_sigma_m * 1000.0},
            {"reading_span", id.reading_span},
            {"sweep_s", id.sweep_time_s}};
}

class KinematicsLayer : public Layer {
public:
    std::string name() const override { return "kinematics"; }
    std::string missing_input(const ChainProducts &p) const override {
        return p.tracker ? "" : "the hand's surfel model to track it with (hand_model)";
    }

    Status run(LayerContext &c, LayerRecord &record) override {
        const KinematicsSettings &s = c.settings.kinematics;
        TrackHand tracked(c.camera, *c.products.tracker, c.settings.hand_model.frame_timeout_s);
        std::unique_ptr<IdentifyKinematics> behaviour;
        SweepReportingSource hand(tracked, behaviour, c);
        const long frame_budget = static_cast<long>(s.max_robot_time_s * c.robot_config.camera.rate_hz);
        const Status identified =
            run_identify_kinematics(c.robot, hand, identify_kinematics_config(c.robot_config, s), frame_budget, behaviour);
        if (behaviour) {
            nlohmann::json joints = nlohmann::json::array();
            int redone = 0;
            for (const JointIdentification &id : behaviour->joints()) {
                joints.push_back(joint_figures(id));
                redone += id.attempts - 1;
            }
            record.figures = {{"joints_identified", joints.size()}, {"sweeps_redone", redone}, {"joints", joints}};
        }
        if (!identified) return identified;
        const KinematicModel &model = behaviour->model();
        std::string urdf, dh;
        if (Status st = model_urdf(model, urdf); !st) return st;
        if (Status st = dh_table_csv(model, dh); !st) return st;
        if (Status st = c.folder.write("model.json", model_to_json(model), record); !st) return st;
        if (Status st = c.folder.write("model.urdf", urdf, record); !st) return st;
        if (Status st = c.folder.write("dh.csv", dh, record); !st) return st;
        record.reason = std::to_string(model.joints.size()) + " joints identified";
        c.products.kinematics = model;
        return Status::ok();
    }

    Status load(LayerContext &c, const LayerRecord &record) override {
        std::string text;
        if (Status s = c.folder.read("model.json", record, text); !s) return s;
        KinematicModel model;
        if (Status s = model_from_json(text, c.folder.file("model.json"), model); !s) return s;
        c.products.kinematics = std::move(model);
        return Status::ok();
    }
};

}  // namespace

std::unique_ptr<Layer> make_kinematics_layer() { return std::make_unique<KinematicsLayer>(); }

}  // namespace amb::host
