// identify_kinematics.hpp: IdentifyKinematics, the behaviour that builds the arm's kinematic model by
// sweeping each joint while tracking the hand (Sec. 4.2.4, 4.2.4.3).
//
// With the hand tracked and the robot at rest in its initial pose, the behaviour
//   1. averages the hand's pose over a few frames: the hand frame at the reference pose;
//   2. for each joint in the robot's order (the neck's, then the arm's) sweeps it slowly up from its initial
//      reading, down past it and back, every other joint still; a direction stops early where the tracker
//      loses the hand. Every pose of a converged alignment, with the joint's reading, goes into libcore's
//      least-squares axis fit, which takes the angles from the readings (angles_from_readings: the
//      encoders are calibrated, a tracker's turns can be short in scale); the axis is oriented so that
//      the measured motion follows the readings (Sec. 5.1.5: the measured angle may come out negative),
//      and a sweep whose measured motion per reading is not 1 within max_gain_error, or that covered too
//      little, is redone. A geared joint's link lags its encoder by half the play one way going up and the
//      other way going down, so with take_up > 0 only the poses of the upward moves go into the fit, and
//      only once the reading has gone take_up past where the move started (the play crossed): the fit
//      then sees the link at one end of its play throughout (the endpoint screw still uses every pose);
//   3. assembles the zero-reference model: the camera moves with the neck, so the neck's joints enter the
//      chain first and in reverse (camera, tilt, pan, torso, shoulder ...), each with the axis the camera
//      saw the hand turn about; the arm's joints follow in order.
// It is a process fed one camera frame at a time (observe) that answers with the joint command to send,
// so the onboard program, the tests and the simulator drive the same code; run_identify_kinematics is the
// loop over a Robot and a HandPoseSource.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "amb/amb.h"
#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"
#include "hand_pose_source.hpp"
#include "amb/host/libcore_component.hpp"
#include "models/kinematic_model.hpp"

namespace amb::host {

struct IdentifyKinematicsConfig {
    std::string robot;                 // the model's name
    std::vector<JointConfig> joints;   // the robot's joints, in its order; group "neck" moves the camera
    double sweep_fraction = 0.3;       // each direction sweeps up to this fraction of the joint's range ...
    double max_sweep = 0.7;            // ... and no more than this (rad or m)
    double limit_margin = 0.05;        // staying this far inside the limits (rad or m)
    double speed_fraction = 0.2;       // sweep speed as a fraction of the joint's max speed ...
    double max_sweep_speed = 0.12;     // ... and no faster than this (rad/s or m/s)
    double min_span_fraction = 0.05;   // a sweep must cover this fraction of the range while tracked
    double max_gain_error = 0.05;      // |measured motion per reading - 1| allowed
    double min_rotation_rad = 0.035;   // a sweep turning the hand less than this is a prismatic joint
    int max_attempts = 3;              // sweeps of one joint before giving up
    int reference_frames = 30;         // frames averaged for the hand's reference pose
    int max_lost_frames = 300;         // frames without the hand at rest before giving up
    int max_poses_per_sweep = 20000;   // capacity of the axis fit
    double take_up = 0.0;              // more than the joints' play (rad or m): fit one side (above); 0: every pose
};

// What was measured of one joint.
struct JointIdentification {
    std::string name;
    int attempts = 0;
    amb_axis_estimate fit{};   // the least-squares axis from the whole sweep (used in the model)
    amb_screw endpoints{};     // the thesis's screw between the sweep's extreme tracked poses, oriented
                               // like the fit, for comparison
    double reading_span = 0.0; // readings covered while tracked
    double sweep_time_s = 0.0; // robot time of the joint's sweeps, every attempt
};

class IdentifyKinematics {
public:
    struct Command {
        std::vector<double> targets;  // robot order
        std::vector<double> max_speeds;
    };
    enum class Progress { running, done, failed };

    // invalid_argument for an unusable configuration (no joints, non-positive fractions, readings outside
    // the limits).
    static Status make(const IdentifyKinematicsConfig &config, const std::vector<double> &initial_readings,
                       std::unique_ptr<IdentifyKinematics> &out);

    // One camera frame: the readings at its time, whether every joint has reached its last target and
    // stopped, and the hand as tracked. Returns true with the command to send when a move starts.
    bool observe(const HandObservation &hand, const std::vector<double> &readings, bool settled, Command &command);

    Progress progress() const { return progress_; }
    // Why it failed, naming the joint.
    const Status &status() const { return status_; }
    // The model, complete once progress() is done.
    const KinematicModel &model() const { return model_; }
    const std::vector<JointIdentification> &joints() const { return identified_; }
    // The command that returns every joint to its initial reading.
    Command home_command() const;
    // Its libcore components' memory.
    std::vector<ComponentMemory> memory() const { return {fit_.footprint}; }

private:
    enum class Phase { reference, up, down, home };
    IdentifyKinematics() = default;
    Command sweep_command(double target) const;
    void start_sweep(Command &command);
    // Fits the swept joint; true when it is accepted (or abandoned after max_attempts).
    bool finish_sweep();
    void assemble_model();
    void fail(const std::string &message);

    IdentifyKinematicsConfig config_;
    std::vector<double> initial_;
    Progress progress_ = Progress::running;
    Status status_;
    Phase phase_ = Phase::reference;
    std::size_t joint_ = 0;   // the joint being swept, robot order
    int attempt_ = 0;
    int lost_frames_ = 0;
    double sweep_start_s_ = 0.0;   // when the joint's first sweep started
    double now_s_ = 0.0;           // the time of the frame observed last
    std::vector<std::array<double, 16>> reference_poses_;
    std::array<double, 16> T_cam_hand_reference_{};
    // The sweep's extreme tracked poses and readings, for the endpoint screw.
    std::array<double, 16> lowest_pose_{}, highest_pose_{};
    double lowest_reading_ = 0.0, highest_reading_ = 0.0;
    int sweep_poses_ = 0;         // tracked poses of the sweep
    int fitted_poses_ = 0;        // of them, those in the axis fit
    double move_start_reading_ = 0.0;  // the reading where the sweep last turned
    bool seen_in_phase_ = false;  // the hand was tracked since the sweep last turned
    LibcoreComponent<amb_axis_fit> fit_;
    std::vector<JointIdentification> identified_;
    std::vector<amb_joint> axes_;  // robot order
    KinematicModel model_;
};

// Runs the behaviour to the end over a robot and the hand tracker, one camera frame at a time, then
// returns the joints home. frame_budget bounds the frames (the simulated or real time spent).
Status run_identify_kinematics(Robot &robot, HandPoseSource &hand, const IdentifyKinematicsConfig &config,
                               long frame_budget, std::unique_ptr<IdentifyKinematics> &result);

}  // namespace amb::host
