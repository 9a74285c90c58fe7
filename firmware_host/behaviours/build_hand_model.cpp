// build_hand_model.cpp: the wrist's turn while tracking and merging, and tracking frame by frame.
#include "build_hand_model.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace amb::host {

Status build_hand_model(Robot &robot, Camera &camera, HandTracker &tracker, const amb_pixel_rect &hand_rect,
                        const BuildHandModelConfig &config, BuildHandModelReport &report) {
    report = BuildHandModelReport{};
    const std::size_t joints = robot.joint_count();
    if (config.wrist_joint >= joints)
        return Status::error(Status::Code::invalid_argument, "wrist_joint " + std::to_string(config.wrist_joint) +
                                                                 " is not one of the robot's " + std::to_string(joints) + " joints");
    if (!(config.turn_rad > 0) || !(config.speed_rad_s > 0) || !(config.arrived_rad > 0))
        return Status::error(Status::Code::invalid_argument, "turn_rad, speed_rad_s and arrived_rad must be > 0");
    if (!(config.left_behind_tolerance_m >= 0) || !std::isfinite(config.left_behind_tolerance_m))
        return Status::error(Status::Code::invalid_argument, "left_behind_tolerance_m must be >= 0");
    const bool remove_left_behind = config.left_behind_tolerance_m > 0;
    std::vector<double> start(joints), reading(joints), speeds(joints, config.speed_rad_s);
    double time_s = 0;
    if (Status s = robot.read_positions(start.data(), &time_s); !s) return s;
    Frame frame;
    if (Status s = camera.grab(frame, config.frame_timeout_s); !s) return s;
    if (Status s = tracker.start(frame, hand_rect); !s) return s;
    const double first_time = frame.time_s;
    report.frames = 1;
    const double wrist = start[config.wrist_joint];
    for (const double target_angle : {wrist + config.turn_rad, wrist - config.turn_rad, wrist}) {
        std::vector<double> target = start;
        target[config.wrist_joint] = target_angle;
        if (Status s = robot.command_positions(target.data(), speeds.data()); !s) return s;
        for (;;) {
            if (report.frames >= config.max_frames)
                return Status::error(Status::Code::timeout, "the wrist did not reach its target within " +
                                                                std::to_string(config.max_frames) + " frames");
            if (Status s = camera.grab(frame, config.frame_timeout_s); !s) return s;
            ++report.frames;
            HandObservation hand;
            if (Status s = tracker.track(frame, hand); !s) return s;
            if (hand.visible) {
                if (remove_left_behind) {
                    if (Status s = tracker.observe_left_behind(frame, config.left_behind_tolerance_m); !s) return s;
                }
                bool merged = false;
                if (Status s = tracker.merge_if_turned(merged); !s) return s;
            } else {
                ++report.lost_frames;
            }
            if (Status s = robot.read_positions(reading.data(), &time_s); !s) return s;
            if (std::abs(reading[config.wrist_joint] - target_angle) < config.arrived_rad) break;
        }
    }
    if (remove_left_behind) {
        if (Status s = tracker.remove_left_behind(report.left_behind); !s) return s;
    }
    report.merges = tracker.merges();
    report.seconds = frame.time_s - first_time;
    return Status::ok();
}

Status TrackHand::next(HandObservation &observation) {
    Frame frame;
    if (Status s = camera_.grab(frame, frame_timeout_s_); !s) return s;
    return tracker_.track(frame, observation);
}

}  // namespace amb::host
