// layer_configs.cpp: settings and robot description into the behaviours' configurations.
#include "layer_configs.hpp"

#include <cmath>

namespace amb::host {

std::vector<JointRange> exploratory_limits(const RobotConfig &robot) {
    std::vector<JointRange> limits;
    for (const JointConfig &joint : robot.joints) limits.push_back(joint.exploratory_limits());
    return limits;
}

std::vector<double> max_speeds(const RobotConfig &robot) {
    std::vector<double> speeds;
    for (const JointConfig &joint : robot.joints) speeds.push_back(joint.max_speed_rad_s);
    return speeds;
}

LocateHandConfig locate_hand_config(const RobotConfig &robot, const amb_intrinsics &camera, const FindHandSettings &s) {
    LocateHandConfig c;
    WaveEpisodeConfig &e = c.episode;
    e.camera = camera;
    e.camera_rate_hz = robot.camera.rate_hz;
    e.limits = exploratory_limits(robot);
    e.max_speeds_rad_s = max_speeds(robot);
    e.search_radius_px = s.search_radius_px;
    e.subpixel = s.subpixel ? AMB_FLOW_SUBPIXEL_EQUIANGULAR : AMB_FLOW_SUBPIXEL_NONE;
    e.still_margin = s.still_margin;
    e.normalise_brightness = s.normalise_brightness;
    e.lambda_hand = s.lambda_hand;
    e.smoothing_frames = s.smoothing_frames;
    e.frame_timeout_s = s.frame_timeout_s;
    c.wave.joint = static_cast<std::size_t>(robot.joint_index(s.wave_joint));
    c.wave.amplitude_rad = s.amplitude_rad;
    c.wave.frequency_hz = s.frequency_hz;
    c.wave.cycles = s.cycles;
    c.wave.hold_s = s.hold_s;
    c.wave.settle_s = s.settle_s;
    c.second_frequency_hz = s.second_frequency_hz;
    // The same peak speed A f as the first episode unless given.
    c.second_amplitude_rad =
        s.second_amplitude_rad > 0 ? s.second_amplitude_rad : s.amplitude_rad * s.frequency_hz / s.second_frequency_hz;
    c.min_blocks = s.min_blocks;
    c.merge_gap_px = s.merge_gap_px;
    c.rival_blocks = s.rival_blocks;
    c.rival_fraction = s.rival_fraction;
    return c;
}

CentreHandConfig centre_hand_config(const RobotConfig &robot, const amb_intrinsics &camera, const BehaviourSettings &s) {
    CentreHandConfig c;
    c.locate = locate_hand_config(robot, camera, s.find_hand);
    const CentreSettings &centre = s.centre;
    c.jacobian.camera = camera;
    for (const std::string &name : centre.joints) c.jacobian.joints.push_back(static_cast<std::size_t>(robot.joint_index(name)));
    c.jacobian.limits = c.locate.episode.limits;
    c.jacobian.max_speeds_rad_s = c.locate.episode.max_speeds_rad_s;
    c.jacobian.step_rad = centre.exploratory_step_rad;
    c.jacobian.search_radius_px = centre.search_radius_px;
    c.jacobian.min_score = centre.min_score;
    c.jacobian.still_frames = centre.still_frames;
    c.jacobian.still_px = centre.still_px;
    c.jacobian.max_settle_frames = centre.max_settle_frames;
    c.jacobian.take_up_rad = centre.take_up_rad;
    c.gain = centre.gain;
    c.epsilon_hand_px = centre.epsilon_hand_px;
    c.max_iterations = centre.max_iterations;
    c.max_step_rad = centre.max_step_rad;
    return c;
}

HandTrackerConfig hand_tracker_config(const RobotConfig &robot, const amb_intrinsics &camera, const HandModelSettings &s) {
    HandTrackerConfig c = hand_tracker_defaults(camera, robot.camera.depth_min_m, robot.camera.depth_max_m);
    c.phi_model_rad = s.phi_model_deg * M_PI / 180.0;
    c.surfels.d_max_m = s.d_max_m;
    c.surfels.max_normal_angle_rad = s.merge_normal_angle_deg * M_PI / 180.0;
    c.surfels.confirm_count = s.confirm_count;
    c.surfels.confirm_merges = s.confirm_merges;
    c.surfels.capacity = s.capacity;
    c.cloud.max_depth_step_m = s.max_depth_step_m;
    c.cloud.erosion_radius_px = s.erosion_radius_px;
    c.cloud.normal_smoothing_px = s.normal_smoothing_px;
    c.icp.subpixel_matching = s.subpixel_matching ? 1 : 0;
    c.icp.model_normals = s.model_normals ? 1 : 0;
    c.icp.coarse_stride = s.coarse_stride;
    c.icp.max_iterations = s.max_iterations;
    c.icp.max_distance_m = s.max_distance_m;
    c.icp.fine_max_distance_m = s.fine_max_distance_m;
    c.predict_motion = s.predict_motion;
    c.icp.max_normal_angle_rad = s.max_normal_angle_deg * M_PI / 180.0;
    c.rect_padding_px = s.rect_padding_px;
    c.near_quantile = s.near_quantile;
    c.near_margin_m = s.near_margin_m;
    c.static_tolerance_m = s.static_tolerance_m;
    c.static_baseline_rad = s.static_baseline_deg * M_PI / 180.0;
    return c;
}

BuildHandModelConfig build_hand_model_config(const RobotConfig &robot, const HandModelSettings &s) {
    BuildHandModelConfig c;
    c.wrist_joint = robot.wrist_joint;
    c.limits = robot.joints[robot.wrist_joint].exploratory_limits();
    c.turn_rad = s.turn_rad;
    c.limit_margin_rad = s.limit_margin_rad;
    c.speed_rad_s = s.speed_rad_s;
    c.max_speeds_rad_s = max_speeds(robot);
    c.frame_timeout_s = s.frame_timeout_s;
    c.left_behind_tolerance_m = s.left_behind_tolerance_m;
    return c;
}

DistalTurnsConfig distal_turns_config(const RobotConfig &robot, const HandModelSettings &s) {
    DistalTurnsConfig c;
    const std::string &group = robot.joints[robot.wrist_joint].group;
    for (std::size_t j = robot.wrist_joint + 1; j < robot.joints.size(); ++j) {
        if (robot.joints[j].group != group) continue;
        const JointRange range = robot.joints[j].exploratory_limits();
        c.joints.push_back({j, range.lower_rad, range.upper_rad});
    }
    c.turn_rad = s.distal_turn_rad;
    c.limit_margin_rad = s.limit_margin_rad;
    c.speed_rad_s = s.speed_rad_s;
    c.max_speeds_rad_s = max_speeds(robot);
    c.frame_timeout_s = s.frame_timeout_s;
    c.rounds = s.distal_rounds;
    c.wrist_joint = robot.wrist_joint;
    c.wrist_limits = robot.joints[robot.wrist_joint].exploratory_limits();
    c.wrist_turn_rad = s.distal_wrist_turn_rad;
    c.tolerance_m = s.left_behind_tolerance_m > 0 ? s.left_behind_tolerance_m : c.tolerance_m;
    return c;
}

IdentifyKinematicsConfig identify_kinematics_config(const RobotConfig &robot, const KinematicsSettings &s) {
    IdentifyKinematicsConfig c;
    c.robot = robot.name;
    c.joints = robot.joints;
    for (JointConfig &joint : c.joints) joint.limits = joint.exploratory_limits();
    c.sweep_fraction = s.sweep_fraction;
    c.max_sweep = s.max_sweep;
    c.limit_margin = s.limit_margin;
    c.speed_fraction = s.speed_fraction;
    c.max_sweep_speed = s.max_sweep_speed;
    c.min_span_fraction = s.min_span_fraction;
    c.max_gain_error = s.max_gain_error;
    c.min_rotation_rad = s.min_rotation_rad;
    c.max_attempts = s.max_attempts;
    c.reference_frames = s.reference_frames;
    c.max_lost_frames = s.max_lost_frames;
    c.take_up = s.take_up;
    return c;
}

}  // namespace amb::host
