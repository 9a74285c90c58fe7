// build_hand_model.cpp: the wrist's turn while tracking and merging, and tracking frame by frame.
#include "build_hand_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace amb::host {

namespace {

// How a turn moves one joint: at what speed, when it has arrived, how long to wait for a frame and for how
// many frames at most.
struct TurnSpeed {
    double speed_rad_s;
    const std::vector<double> &max_speeds_rad_s;  // empty: speed_rad_s for every joint
    double arrived_rad, frame_timeout_s;
    int max_frames;
};

// Commands joint to target_angle (the others held at start) and, frame by frame until it arrives, tracks
// the hand and hands each tracked frame to on_tracked(frame); counts frames and lost frames.
template <class OnTracked>
Status turn_tracking(Robot &robot, Camera &camera, HandTracker &tracker, const std::vector<double> &start,
                     std::size_t joint, double target_angle, const TurnSpeed &how, int &frames, int &lost_frames,
                     Frame &frame, OnTracked on_tracked) {
    std::vector<double> target = start, speeds(start.size(), how.speed_rad_s), reading(start.size());
    target[joint] = target_angle;
    for (std::size_t j = 0; j < how.max_speeds_rad_s.size() && j < speeds.size(); ++j)
        speeds[j] = std::min(speeds[j], how.max_speeds_rad_s[j]);
    if (Status s = robot.command_positions(target.data(), speeds.data()); !s) return s;
    for (int turn_frames = 0;; ++turn_frames) {
        if (turn_frames >= how.max_frames)
            return Status::error(Status::Code::timeout, robot.joint_name(joint) + " did not reach its target within " +
                                                            std::to_string(how.max_frames) + " frames");
        if (Status s = camera.grab(frame, how.frame_timeout_s); !s) return s;
        ++frames;
        HandObservation hand;
        if (Status s = tracker.track(frame, hand); !s) return s;
        if (hand.visible) {
            if (Status s = on_tracked(frame); !s) return s;
        } else {
            ++lost_frames;
        }
        double time_s = 0;
        if (Status s = robot.read_positions(reading.data(), &time_s); !s) return s;
        if (std::abs(reading[joint] - target_angle) < how.arrived_rad) return Status::ok();
    }
}

}  // namespace

Status build_hand_model(Robot &robot, Camera &camera, HandTracker &tracker, const amb_pixel_rect &hand_rect,
                        const HandBlocks *blocks, const BuildHandModelConfig &config, BuildHandModelReport &report) {
    report = BuildHandModelReport{};
    const std::size_t joints = robot.joint_count();
    if (config.wrist_joint >= joints)
        return Status::error(Status::Code::invalid_argument, "wrist_joint " + std::to_string(config.wrist_joint) +
                                                                 " is not one of the robot's " + std::to_string(joints) + " joints");
    if (!(config.turn_rad > 0) || !(config.speed_rad_s > 0) || !(config.arrived_rad > 0) ||
        !(config.limit_margin_rad >= 0) || !(config.limits.lower_rad < config.limits.upper_rad))
        return Status::error(Status::Code::invalid_argument,
                             "turn_rad, speed_rad_s and arrived_rad must be > 0, limit_margin_rad >= 0, limits lower < upper");
    if (!(config.left_behind_tolerance_m >= 0) || !std::isfinite(config.left_behind_tolerance_m))
        return Status::error(Status::Code::invalid_argument, "left_behind_tolerance_m must be >= 0");
    const bool remove_left_behind = config.left_behind_tolerance_m > 0;
    std::vector<double> start(joints);
    double time_s = 0;
    if (Status s = robot.read_positions(start.data(), &time_s); !s) return s;
    Frame frame;
    if (Status s = camera.grab(frame, config.frame_timeout_s); !s) return s;
    if (Status s = tracker.start(frame, hand_rect, blocks); !s) return s;
    if (Status s = tracker.add_static_reference(frame); !s) return s;
    const double first_time = frame.time_s;
    report.frames = 1;
    const TurnSpeed how{config.speed_rad_s, config.max_speeds_rad_s, config.arrived_rad, config.frame_timeout_s,
                        config.max_frames};
    auto vote_and_merge = [&](const Frame &tracked) {
        if (remove_left_behind) {
            if (Status s = tracker.observe_left_behind(tracked, config.left_behind_tolerance_m); !s) return s;
        }
        bool merged = false;
        return tracker.merge_if_turned(merged);
    };
    const double wrist = start[config.wrist_joint];
    const double up = std::min(wrist + config.turn_rad, config.limits.upper_rad - config.limit_margin_rad);
    const double down = std::max(wrist - config.turn_rad, config.limits.lower_rad + config.limit_margin_rad);
    if (!(up > wrist) || !(down < wrist))
        return Status::error(Status::Code::out_of_limits,
                             robot.joint_name(config.wrist_joint) + " at " + std::to_string(wrist) +
                                 " has no room to turn within its limits less " +
                                 std::to_string(config.limit_margin_rad));
    for (const double target_angle : {up, down, wrist}) {
        if (Status s = turn_tracking(robot, camera, tracker, start, config.wrist_joint, target_angle, how, report.frames,
                                     report.lost_frames, frame, vote_and_merge);
            !s)
            return s;
        // Each end of the turn is a view the later merges' points are tested against (the way back passes
        // the first view again, where nothing that stays could be told from the hand).
        if (target_angle != wrist) {
            if (Status s = tracker.add_static_reference(frame); !s) return s;
        }
    }
    if (remove_left_behind) {
        if (Status s = tracker.remove_left_behind(report.left_behind); !s) return s;
    }
    report.merges = tracker.merges();
    report.seconds = frame.time_s - first_time;
    return Status::ok();
}

Status remove_what_stays_behind(Robot &robot, Camera &camera, HandTracker &tracker, const DistalTurnsConfig &config,
                                DistalTurnsReport &report) {
    report = DistalTurnsReport{};
    const std::size_t joints = robot.joint_count();
    for (const DistalJoint &distal : config.joints)
        if (distal.joint >= joints || !(distal.lower_rad < distal.upper_rad))
            return Status::error(Status::Code::invalid_argument, "distal joint " + std::to_string(distal.joint) +
                                                                     ": not one of the robot's joints, or its limits are not lower < upper");
    if (!(config.turn_rad > 0) || !(config.speed_rad_s > 0) || !(config.arrived_rad > 0) || !(config.tolerance_m > 0) ||
        !(config.limit_margin_rad >= 0) || config.rounds < 1)
        return Status::error(Status::Code::invalid_argument,
                             "turn_rad, speed_rad_s, arrived_rad and tolerance_m must be > 0, limit_margin_rad >= 0, rounds >= 1");
    if (!(config.wrist_turn_rad >= 0) || (config.wrist_turn_rad > 0 && (config.wrist_joint >= joints ||
                                                                         !(config.wrist_limits.lower_rad < config.wrist_limits.upper_rad))))
        return Status::error(Status::Code::invalid_argument,
                             "wrist_turn_rad must be >= 0, and when > 0 the wrist joint one of the robot's with limits lower < upper");
    const TurnSpeed how{config.speed_rad_s, config.max_speeds_rad_s, config.arrived_rad, config.frame_timeout_s,
                        config.max_frames};
    auto vote = [&](const Frame &tracked) { return tracker.observe_left_behind(tracked, config.tolerance_m); };
    auto only_track = [](const Frame &) { return Status::ok(); };
    std::vector<double> start(joints);
    Frame frame;
    auto turn_the_distal_joints = [&]() -> Status {
        for (int round = 0; round < config.rounds; ++round) {
            for (const DistalJoint &distal : config.joints) {
                double time_s = 0;
                if (Status s = robot.read_positions(start.data(), &time_s); !s) return s;
                const double at = start[distal.joint];
                const double up = std::min(at + config.turn_rad, distal.upper_rad - config.limit_margin_rad);
                const double down = std::max(at - config.turn_rad, distal.lower_rad + config.limit_margin_rad);
                if (Status s = tracker.mark_places(); !s) return s;
                for (const double target_angle : {up, down, at}) {
                    if (Status s = turn_tracking(robot, camera, tracker, start, distal.joint, target_angle, how,
                                                 report.frames, report.lost_frames, frame, vote);
                        !s)
                        return s;
                }
                int removed = 0;
                if (Status s = tracker.remove_left_behind(removed); !s) return s;
                report.removed += removed;
            }
        }
        return Status::ok();
    };
    if (Status s = turn_the_distal_joints(); !s) return s;
    if (config.wrist_turn_rad == 0) return Status::ok();
    double time_s = 0;
    if (Status s = robot.read_positions(start.data(), &time_s); !s) return s;
    const double wrist = start[config.wrist_joint];
    const double up = std::min(wrist + config.wrist_turn_rad, config.wrist_limits.upper_rad - config.limit_margin_rad);
    const double down = std::max(wrist - config.wrist_turn_rad, config.wrist_limits.lower_rad + config.limit_margin_rad);
    for (const double wrist_angle : {up, down, wrist}) {
        if (Status s = turn_tracking(robot, camera, tracker, start, config.wrist_joint, wrist_angle, how, report.frames,
                                     report.lost_frames, frame, only_track);
            !s)
            return s;
        if (wrist_angle == wrist) break;
        if (Status s = turn_the_distal_joints(); !s) return s;
        if (Status s = robot.read_positions(start.data(), &time_s); !s) return s;
    }
    return Status::ok();
}

Status TrackHand::next(HandObservation &observation) {
    Frame frame;
    if (Status s = camera_.grab(frame, frame_timeout_s_); !s) return s;
    return tracker_.track(frame, observation);
}

}  // namespace amb::host
