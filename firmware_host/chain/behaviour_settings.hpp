// behaviour_settings.hpp: the behaviours' parameters, as the robot description's [behaviours] tables
// give them: one table per layer of the chain.
//
//   [behaviours.find_hand]   LocateHandWithWave (Sec. 4.2.1)
//   [behaviours.centre]      CentreHand, Algorithm 1 (Sec. 4.2.2)
//   [behaviours.hand_model]  BuildHandModel, the distal turns and the hand tracker (Sec. 4.2.3)
//   [behaviours.kinematics]  IdentifyKinematics (Sec. 4.2.4)
//
// Joints are named by their [[joint]] names; the wave joint and the centring joints must be given, and
// the wrist joint that turns the hand is the [robot] table's. Every other key may be left out and then
// has the default written beside it below: the thesis's value where the thesis gives one. A key that is
// not known, of the wrong type or out of range is refused with one message naming the file and the key:
//
//     bert.toml: behaviours.hand_model.turn_rad: must be > 0, got -1
//
// Overrides (amb-host run --set, the harness's parameter studies) are TOML text in the same form,
// `[find_hand]` tables and keys merged over the file's before the check.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "config/robot_config.hpp"
#include "amb/host/status.hpp"

namespace amb::host {

struct FindHandSettings {
    std::string wave_joint;              // the joint that waves (required)
    double amplitude_rad = 0.1;          // A of Eq. 4.1
    double frequency_hz = 1.0;           // f of Eq. 4.1
    double cycles = 3.0;                 // periods played
    double hold_s = 0.4;                 // held still before the wave ...
    double settle_s = 0.5;               // ... and after it
    double second_frequency_hz = 0.7;    // the second episode's, when the first is inconclusive ...
    double second_amplitude_rad = 0.0;   // ... and its amplitude; 0: A f / f2, the first's peak speed
    int search_radius_px = 8;            // block flow search, +-R
    bool subpixel = false;               // equiangular sub-pixel flow
    int still_margin = 64;               // SAD a flat block must gain to move
    bool normalise_brightness = true;    // frames scaled to one brightness: flicker moves no block
    int smoothing_frames = 5;            // running mean of each block's motion before the correlation
    double lambda_hand = 0.52;           // Sec. 4.2.1
    int min_blocks = 3;                  // smaller sets of blocks are noise
    int merge_gap_px = 16;               // sets this close are parts of one object
    int rival_blocks = 5;                // a second set this large ...
    double rival_fraction = 0.3;         // ... or this fraction of the largest is a rival
    double frame_timeout_s = 1.0;        // a camera silent this long fails the layer
};

struct CentreSettings {
    std::vector<std::string> joints;     // the joints that move the hand in the image (required)
    double exploratory_step_rad = 0.05;  // BuildJacobian's move of each joint
    double gain = 1.0;                   // k of Eq. 4.7
    double epsilon_hand_px = 5.0;        // centred when |x_c - x| is within this
    int max_iterations = 3;              // steps of Algorithm 1's loop at most
    double max_step_rad = 0.5;           // no joint moves further in one step
    int search_radius_px = 40;           // template search after an exploratory move
    double min_score = 0.6;              // zero-mean NCC below this: the hand is lost
    int still_frames = 6;                // the hand is at rest after a move when this many successive matches ...
    double still_px = 0.5;               // ... lie within this of each other (image_jacobian.hpp)
    int max_settle_frames = 90;          // frames watched at most for that
    double take_up_rad = 0.0;            // more than the joints' play: taken up before each move (image_jacobian.hpp)
};

struct HandModelSettings {
    // The wrist turn (Sec. 4.2.3), within the joint's exploratory limits less limit_margin_rad.
    double turn_rad = 1.5707963267948966;  // each way from the centred pose
    double speed_rad_s = 0.52;             // about a degree per frame at 30 Hz
    double limit_margin_rad = 0.05;
    double left_behind_tolerance_m = 0.003;  // what the wrist does not turn leaves the model; 0: kept (the thesis)
    bool start_from_wave_blocks = true;    // the first model holds only the wave's blocks; false: the whole box (the thesis)
    double static_tolerance_m = 0.003;     // a merge adds no point a reference view shows staying; 0: off (the thesis)
    double static_baseline_deg = 15.0;     // ... and waits for this much turn from one of the views
    double max_lost_fraction = 0.1;        // the layer fails when the tracker loses more of the turns' frames
    // The joints after the wrist joint in its group, turned each way to remove what stays behind them.
    double distal_turn_rad = 0.35;
    int distal_rounds = 2;                 // 0: no distal turns (the thesis)
    double distal_wrist_turn_rad = 0.0;    // the turns again with the wrist this far each way; 0: only where it is
    // The hand tracker: cloud, ICP and surfel model.
    double phi_model_deg = 5.0;            // a merge every phi_model of rotation (Sec. 4.2.3.2)
    double d_max_m = 0.01;                 // the merge rules' depth threshold (Sec. 4.2.3.2)
    double merge_normal_angle_deg = 0.0;   // a point turned further from its surfel is a new one; 0: never (the thesis)
    int confirm_count = 0;                 // unconfirmed surfels removed; 0: never (the thesis)
    int confirm_merges = 0;
    int capacity = 65536;                  // surfels
    double max_depth_step_m = 0.02;        // a depth discontinuity
    int erosion_radius_px = 0;             // erosion at discontinuities
    int normal_smoothing_px = 1;           // 0: the thesis's normals
    bool subpixel_matching = true;         // false: the thesis's projective association
    bool model_normals = true;             // false: the frame's normals in the metric (the thesis)
    int coarse_stride = 4;                 // 1: no coarse phase (the thesis)
    int max_iterations = 30;
    double max_distance_m = 0.02;          // ICP's gate
    double fine_max_distance_m = 0.005;    // a finer gate once aligned; 0: one gate (the thesis)
    bool predict_motion = true;            // each alignment from the hand's predicted pose; false: the last (the thesis)
    double max_normal_angle_deg = 45.0;
    int rect_padding_px = 10;              // the 2D hand box grows by this before the 3D box is made
    double near_quantile = 0.02;           // the hand's nearest depth: this quantile of its box ...
    double near_margin_m = 0.01;           // ... less this margin
    double frame_timeout_s = 1.0;
};

struct KinematicsSettings {
    double sweep_fraction = 0.3;        // each direction sweeps up to this fraction of the range ...
    double max_sweep = 0.7;             // ... and no more than this (rad or m)
    double limit_margin = 0.05;         // staying this far inside the exploratory limits
    double speed_fraction = 0.2;        // sweep speed: this fraction of the joint's max speed ...
    double max_sweep_speed = 0.12;      // ... and no faster
    double min_span_fraction = 0.05;    // a sweep must cover this fraction of the range while tracked
    double max_gain_error = 0.05;       // |measured motion per reading - 1| allowed
    double min_rotation_rad = 0.035;    // a sweep turning the hand less is a prismatic joint
    int max_attempts = 3;               // sweeps of one joint before giving up (the sweep redone)
    int reference_frames = 30;          // frames averaged for the reference pose
    int max_lost_frames = 300;          // frames without the hand at rest before giving up
    double max_robot_time_s = 3600.0;   // the layer gives up after this much robot time
    double take_up = 0.0;               // more than the joints' play: the fit sees one side (identify_kinematics.hpp)
};

struct BehaviourSettings {
    FindHandSettings find_hand;
    CentreSettings centre;
    HandModelSettings hand_model;
    KinematicsSettings kinematics;
};

// The layers' table names, in the chain's order.
const std::vector<std::string> &behaviour_tables();

// Reads robot.behaviours_toml with overrides merged over it, and checks it against the robot's joints.
Status read_behaviour_settings(const RobotConfig &robot, std::string_view overrides_toml, BehaviourSettings &settings);

// One layer's settings as TOML text, every key with its value (defaults included), in a fixed order: what
// the layer's result depends on, for run.jsonl and --resume.
std::string settings_text(const BehaviourSettings &settings, const std::string &table);

}  // namespace amb::host
