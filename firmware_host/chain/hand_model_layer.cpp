// hand_model_layer.cpp: the hand's surfel model (Sec. 4.2.3) from the hand's box at the centred pose:
// BuildHandModel's wrist turn, then the distal turns that remove what stays behind (beyond the thesis).
// Files: hand_model.ply (the surfels) and hand_model.json (the tracker's pose, box and hand frame at the
// layer's end, what tracking needs to carry on after --resume).
#include "build_hand_model.hpp"
#include "layer_configs.hpp"
#include "layers.hpp"

namespace amb::host {
namespace {

nlohmann::json pose_json(const HandTrackerPose &p) {
    return {{"T_cam_model", p.T_cam_model}, {"T_model_box", p.T_model_box}, {"T_model_hand", p.T_model_hand},
            {"box_half_size_m", p.box_half_size_m}};
}

class HandModelLayer : public Layer {
public:
    std::string name() const override { return "hand_model"; }
    std::string missing_input(const ChainProducts &p) const override {
        return p.hand ? "" : "the hand's box in the image (find_hand or centre)";
    }

    Status run(LayerContext &c, LayerRecord &record) override {
        const HandModelSettings &s = c.settings.hand_model;
        std::unique_ptr<HandTracker> tracker;
        if (Status st = HandTracker::make(hand_tracker_config(c.robot_config, c.camera.intrinsics(), s), tracker); !st)
            return st;
        const amb_pixel_box &box = c.products.hand->box;
        const amb_pixel_rect rect{box.x, box.y, box.x + box.width - 1, box.y + box.height - 1};
        const HandLocation &hand = *c.products.hand;
        HandBlocks blocks;
        if (s.start_from_wave_blocks && !hand.episodes.empty() && !hand.block_mask.empty())
            blocks = {hand.block_mask.data(), hand.episodes.back().blocks_x, hand.episodes.back().blocks_y};
        c.set_step("turning " + c.robot_config.joints[c.robot_config.wrist_joint].name);
        BuildHandModelReport built;
        if (Status st = build_hand_model(c.robot, c.camera, *tracker, rect, blocks.mask ? &blocks : nullptr,
                                         build_hand_model_config(c.robot_config, s), built);
            !st)
            return st;
        record.figures = {{"frames", built.frames},       {"merges", built.merges},
                          {"lost_frames", built.lost_frames}, {"left_behind", built.left_behind},
                          {"turn_s", built.seconds}};
        if (built.lost_frames > s.max_lost_fraction * built.frames)
            return Status::error(Status::Code::fault, "the tracker lost the hand in " + std::to_string(built.lost_frames) +
                                                          " of the wrist turn's " + std::to_string(built.frames) + " frames");
        const DistalTurnsConfig distal = distal_turns_config(c.robot_config, s);
        if (s.distal_rounds > 0 && !distal.joints.empty()) {
            c.set_step("turning the joints after the wrist");
            DistalTurnsReport turned;
            if (Status st = remove_what_stays_behind(c.robot, c.camera, *tracker, distal, turned); !st) return st;
            record.figures["distal_frames"] = turned.frames;
            record.figures["distal_lost_frames"] = turned.lost_frames;
            record.figures["distal_removed"] = turned.removed;
            if (turned.lost_frames > s.max_lost_fraction * turned.frames)
                return Status::error(Status::Code::fault, "the tracker lost the hand in " + std::to_string(turned.lost_frames) +
                                                              " of the distal turns' " + std::to_string(turned.frames) + " frames");
        }
        const SurfelModelData surfels = tracker->surfels();
        record.figures["surfels"] = surfels.size();
        record.figures["largest_cloud_points"] = tracker->largest_cloud();
        std::string ply;
        if (Status st = surfel_ply_bytes(surfels, c.folder.file("hand_model.ply"), ply); !st) return st;
        if (Status st = c.folder.write("hand_model.ply", ply, record); !st) return st;
        std::vector<double> readings;
        if (Status st = read_readings(c.robot, readings); !st) return st;
        nlohmann::json state = pose_json(tracker->pose());
        state["readings"] = readings;
        if (Status st = c.folder.write("hand_model.json", state.dump(2) + "\n", record); !st) return st;
        record.reason = std::to_string(surfels.size()) + " surfels";
        c.products.tracker = std::move(tracker);
        return Status::ok();
    }

    Status load(LayerContext &c, const LayerRecord &record) override {
        return load_hand_tracker(c.folder, record,
                                 hand_tracker_config(c.robot_config, c.camera.intrinsics(), c.settings.hand_model),
                                 c.products.tracker);
    }
};

}  // namespace

Status load_hand_tracker(const ModelsFolder &folder, const LayerRecord &record, const HandTrackerConfig &config,
                         std::unique_ptr<HandTracker> &out) {
    std::string ply, text;
    if (Status s = folder.read("hand_model.ply", record, ply); !s) return s;
    if (Status s = folder.read("hand_model.json", record, text); !s) return s;
    SurfelModelData surfels;
    if (Status s = read_surfel_ply(folder.file("hand_model.ply"), surfels); !s) return s;
    HandTrackerPose pose;
    const std::string where = folder.file("hand_model.json");
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    try {
        pose.T_cam_model = j.at("T_cam_model").get<std::array<double, 16>>();
        pose.T_model_box = j.at("T_model_box").get<std::array<double, 16>>();
        pose.T_model_hand = j.at("T_model_hand").get<std::array<double, 16>>();
        pose.box_half_size_m = j.at("box_half_size_m").get<std::array<double, 3>>();
    } catch (const nlohmann::json::exception &e) {
        return Status::error(Status::Code::invalid_argument, where + ": not the hand model's state: " + e.what());
    }
    std::unique_ptr<HandTracker> tracker;
    if (Status s = HandTracker::make(config, tracker); !s) return s;
    if (Status s = tracker->restore(surfels, pose); !s) return Status::error(s.code(), where + ": " + s.message());
    out = std::move(tracker);
    return Status::ok();
}

std::unique_ptr<Layer> make_hand_model_layer() { return std::make_unique<HandModelLayer>(); }

}  // namespace amb::host
