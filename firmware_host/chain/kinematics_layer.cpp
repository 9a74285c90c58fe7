// kinematics_layer.cpp: IdentifyKinematics (Sec. 4.2.4) with the hand tracked by the hand model's tracker:
// every joint swept, its axis fitted, the zero-reference model assembled. Files: model.json (read back by
// the onboard program), model.urdf and dh.csv.
#include <cmath>

#include "dh_table.hpp"
#include "identify_kinematics.hpp"
#include "layer_configs.hpp"
#include "layers.hpp"
#include "model_json.hpp"
#include "urdf.hpp"

namespace amb::host {
namespace {

// The tracked hand as the sweeps see it. It tells the chain which joint is being swept, and whenever the
// tracker has lost the hand while the joints are back at their readings of the layer's start (the sweep
// passing home, or home again), it puts the tracker's pose back where the hand was then: a hand lost far
// out on a sweep (out of view, too fast) is found again at home, not searched for where it was lost.
class SweepingHand : public HandPoseSource {
public:
    SweepingHand(HandTracker &tracker, Camera &camera, Robot &robot, const std::unique_ptr<IdentifyKinematics> &behaviour,
                 const LayerContext &context, double frame_timeout_s)
        : tracked_(camera, tracker, frame_timeout_s), tracker_(tracker), robot_(robot), behaviour_(behaviour),
          context_(context), T_cam_model_home_(tracker.T_cam_model()) {}

    Status next(HandObservation &observation) override {
        report_sweep();
        if (lost_) {
            if (Status s = read_readings(robot_, readings_); !s) return s;
            if (home_.empty()) home_ = readings_;  // the first reading: the layer's start
            if (at_home()) tracker_.set_pose(T_cam_model_home_);
        } else if (home_.empty()) {
            if (Status s = read_readings(robot_, home_); !s) return s;
        }
        if (Status s = tracked_.next(observation); !s) return s;
        lost_ = !observation.visible;
        return Status::ok();
    }

private:
    static constexpr double kAtHomeRad = 0.002;

    bool at_home() const {
        for (std::size_t j = 0; j < home_.size(); ++j)
            if (std::abs(readings_[j] - home_[j]) > kAtHomeRad) return false;
        return true;
    }

    void report_sweep() {
        const std::size_t done = behaviour_ ? behaviour_->joints().size() : 0;
        if (started_ && done == reported_) return;
        const std::size_t total = context_.robot_config.joints.size();
        context_.set_step(done < total ? "sweeping " + context_.robot_config.joints[done].name + " (joint " +
                                             std::to_string(done + 1) + " of " + std::to_string(total) + ")"
                                       : "returning home");
        reported_ = done;
        started_ = true;
    }

    TrackHand tracked_;
    HandTracker &tracker_;
    Robot &robot_;
    const std::unique_ptr<IdentifyKinematics> &behaviour_;
    const LayerContext &context_;
    const Eigen::Matrix4d T_cam_model_home_;
    std::vector<double> home_, readings_;
    bool lost_ = false, started_ = false;
    std::size_t reported_ = 0;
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
            {"sweep_s", id.sweep_time_s},
            // The thesis's screw between the sweep's extreme tracked poses, for comparison with the fit.
            {"endpoint", {{"direction", id.endpoints.direction}, {"point", id.endpoints.point},
                          {"angle_rad", id.endpoints.angle_rad}}}};
}

class KinematicsLayer : public Layer {
public:
    std::string name() const override { return "kinematics"; }
    std::string missing_input(const ChainProducts &p) const override {
        return p.tracker ? "" : "the hand's surfel model to track it with (hand_model)";
    }

    Status run(LayerContext &c, LayerRecord &record) override {
        const KinematicsSettings &s = c.settings.kinematics;
        std::unique_ptr<IdentifyKinematics> behaviour;
        SweepingHand hand(*c.products.tracker, c.camera, c.robot, behaviour, c, c.settings.hand_model.frame_timeout_s);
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
            record.figures = {{"joints_identified", joints.size()}, {"sweeps_redone", redone}, {"joints", joints},
                              {"largest_cloud_points", c.products.tracker->largest_cloud()}};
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
