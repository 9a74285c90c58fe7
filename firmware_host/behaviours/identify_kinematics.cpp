// identify_kinematics.cpp: sweeping each joint, fitting its axis, assembling the zero-reference model.
#include "identify_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pose_average.hpp"

namespace amb::host {

namespace {

Status invalid(const std::string &message) { return Status::error(Status::Code::invalid_argument, message); }

std::array<double, 16> inverse(const std::array<double, 16> &t) {
    std::array<double, 16> out{};
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) out[4 * r + c] = t[4 * c + r];
        out[4 * r + 3] = -(t[r] * t[3] + t[4 + r] * t[7] + t[8 + r] * t[11]);
    }
    out[15] = 1.0;
    return out;
}

std::array<double, 16> multiply(const std::array<double, 16> &a, const std::array<double, 16> &b) {
    std::array<double, 16> c{};
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 4; ++j) c[4 * r + j] += a[4 * r + k] * b[4 * k + j];
    return c;
}

}  // namespace

Status IdentifyKinematics::make(const IdentifyKinematicsConfig &config, const std::vector<double> &initial_readings,
                                std::unique_ptr<IdentifyKinematics> &out) {
    if (config.joints.empty()) return invalid("IdentifyKinematics: the robot has no joints");
    if (initial_readings.size() != config.joints.size())
        return invalid("IdentifyKinematics: " + std::to_string(initial_readings.size()) + " initial readings for " +
                       std::to_string(config.joints.size()) + " joints");
    for (std::size_t i = 0; i < config.joints.size(); ++i)
        if (!config.joints[i].limits.contains(initial_readings[i]))
            return invalid("IdentifyKinematics: " + config.joints[i].name + " reads " +
                           std::to_string(initial_readings[i]) + ", outside its limits");
    if (!(config.sweep_fraction > 0) || !(config.max_sweep > 0) || !(config.speed_fraction > 0) ||
        !(config.max_sweep_speed > 0) || !(config.max_gain_error > 0) || !(config.limit_margin >= 0) ||
        !(config.min_span_fraction > 0) || !(config.min_rotation_rad >= 0) || !(config.take_up >= 0))
        return invalid("IdentifyKinematics: sweep fractions, speeds and tolerances must be > 0");
    if (config.max_attempts < 1 || config.reference_frames < 1 || config.max_lost_frames < 1)
        return invalid("IdentifyKinematics: max_attempts, reference_frames and max_lost_frames must be >= 1");

    std::unique_ptr<IdentifyKinematics> made(new IdentifyKinematics());
    made->config_ = config;
    made->initial_ = initial_readings;
    const amb_axis_fit_config fit_config{config.max_poses_per_sweep, config.min_rotation_rad, 1};
    if (Status s = made->fit_.create(fit_config, amb_axis_fit_check_config, amb_axis_fit_bytes_required,
                                     amb_axis_fit_init, "axis fit");
        !s)
        return s;
    made->axes_.resize(config.joints.size());
    out = std::move(made);
    return Status::ok();
}

IdentifyKinematics::Command IdentifyKinematics::home_command() const {
    Command c{initial_, {}};
    for (const JointConfig &j : config_.joints) c.max_speeds.push_back(j.max_speed_rad_s);
    return c;
}

IdentifyKinematics::Command IdentifyKinematics::sweep_command(double target) const {
    Command c = home_command();
    const JointConfig &j = config_.joints[joint_];
    c.targets[joint_] = target;
    c.max_speeds[joint_] = std::min(config_.max_sweep_speed, config_.speed_fraction * j.max_speed_rad_s);
    return c;
}

void IdentifyKinematics::fail(const std::string &message) {
    progress_ = Progress::failed;
    status_ = Status::error(Status::Code::fault, "IdentifyKinematics: " + message);
}

void IdentifyKinematics::start_sweep(Command &command) {
    amb_axis_fit_reset(fit_.handle);
    sweep_poses_ = 0;
    fitted_poses_ = 0;
    move_start_reading_ = initial_[joint_];
    seen_in_phase_ = false;
    phase_ = Phase::up;
    const JointConfig &j = config_.joints[joint_];
    const double reach = std::min(config_.max_sweep, config_.sweep_fraction * (j.limits.upper_rad - j.limits.lower_rad));
    command = sweep_command(std::min(initial_[joint_] + reach, j.limits.upper_rad - config_.limit_margin));
    command.targets[joint_] = std::max(command.targets[joint_], initial_[joint_]);
}

bool IdentifyKinematics::observe(const HandObservation &hand, const std::vector<double> &readings, bool settled,
                                 Command &command) {
    if (progress_ != Progress::running) return false;
    now_s_ = hand.time_s;
    if (readings.size() != initial_.size()) {
        fail(std::to_string(readings.size()) + " readings for " + std::to_string(initial_.size()) + " joints");
        return false;
    }

    if (phase_ == Phase::reference) {
        if (!hand.converged) {
            if (++lost_frames_ > config_.max_lost_frames) fail("the hand is not tracked at the initial pose");
            return false;
        }
        reference_poses_.push_back(hand.T_cam_hand);
        if (static_cast<int>(reference_poses_.size()) < config_.reference_frames) return false;
        T_cam_hand_reference_ = average_pose(reference_poses_);
        sweep_start_s_ = hand.time_s;
        start_sweep(command);
        return true;
    }

    const double reading = readings[joint_];
    // Only converged alignments are measured with: those just before the tracker loses the hand are not.
    const bool fitted_side = config_.take_up <= 0.0 ||
                             (phase_ != Phase::down && reading - move_start_reading_ >= config_.take_up);
    if (hand.converged) {
        if (fitted_side) {
            if (amb_axis_fit_add(fit_.handle, hand.T_cam_hand.data(), reading) != AMB_OK) {
                fail(config_.joints[joint_].name + ": " + amb_axis_fit_last_error(fit_.handle));
                return false;
            }
            ++fitted_poses_;
        }
        if (sweep_poses_ == 0 || reading < lowest_reading_) {
            lowest_reading_ = reading;
            lowest_pose_ = hand.T_cam_hand;
        }
        if (sweep_poses_ == 0 || reading > highest_reading_) {
            highest_reading_ = reading;
            highest_pose_ = hand.T_cam_hand;
        }
        ++sweep_poses_;
        seen_in_phase_ = true;
    }
    // Turn back where the sweep's end is reached, or where the tracker loses the hand it saw in this phase.
    const bool turn = settled || (!hand.visible && seen_in_phase_ && phase_ != Phase::home);
    if (!turn) return false;
    seen_in_phase_ = false;
    move_start_reading_ = reading;
    const JointConfig &j = config_.joints[joint_];
    if (phase_ == Phase::up) {
        const double reach = std::min(config_.max_sweep, config_.sweep_fraction * (j.limits.upper_rad - j.limits.lower_rad));
        phase_ = Phase::down;
        command = sweep_command(std::max(initial_[joint_] - reach, j.limits.lower_rad + config_.limit_margin));
        command.targets[joint_] = std::min(command.targets[joint_], initial_[joint_]);
        return true;
    }
    if (phase_ == Phase::down) {
        phase_ = Phase::home;
        command = sweep_command(initial_[joint_]);
        return true;
    }
    if (!settled) return false;
    // Home again: fit, then the next joint or another try.
    const bool accepted = finish_sweep();
    if (progress_ != Progress::running) return false;
    if (!accepted) {
        start_sweep(command);
        return true;
    }
    attempt_ = 0;
    sweep_start_s_ = hand.time_s;
    if (++joint_ == config_.joints.size()) {
        assemble_model();
        return false;
    }
    start_sweep(command);
    return true;
}

bool IdentifyKinematics::finish_sweep() {
    const JointConfig &j = config_.joints[joint_];
    ++attempt_;
    JointIdentification id;
    id.name = j.name;
    id.attempts = attempt_;
    id.reading_span = sweep_poses_ > 0 ? highest_reading_ - lowest_reading_ : 0.0;
    id.sweep_time_s = now_s_ - sweep_start_s_;
    const double span_needed = config_.min_span_fraction * (j.limits.upper_rad - j.limits.lower_rad);
    std::string problem;
    const double *hand = &T_cam_hand_reference_[0];
    const double reference_point[3] = {hand[3], hand[7], hand[11]};
    if (id.reading_span < span_needed || fitted_poses_ < 3) {
        char text[96];
        std::snprintf(text, sizeof text, "the hand was tracked over %.3f of its readings, %.3f needed", id.reading_span,
                      span_needed);
        problem = text;
    } else if (amb_axis_fit_solve(fit_.handle, reference_point, &id.fit) != AMB_OK) {
        problem = amb_axis_fit_last_error(fit_.handle);
    } else if (std::fabs(id.fit.motion_per_reading - 1.0) > config_.max_gain_error) {
        // Sec. 5.1.5: a measured angle that differs too much from the commanded one is measured again.
        char text[96];
        std::snprintf(text, sizeof text, "measured motion per reading %.3f, not 1", id.fit.motion_per_reading);
        problem = text;
    }
    if (!problem.empty()) {
        if (attempt_ >= config_.max_attempts)
            fail(j.name + ": " + problem + " after " + std::to_string(attempt_) + " sweeps");
        return false;
    }
    // The thesis's measurement for comparison: the screw between the extreme tracked poses, oriented so that
    // its angle has the sign of the reading change (Sec. 5.1.5).
    const std::array<double, 16> motion = multiply(highest_pose_, inverse(lowest_pose_));
    if (amb_screw_from_transform(motion.data(), reference_point, config_.min_rotation_rad, &id.endpoints, nullptr, 0) ==
        AMB_OK) {
        const double *d = id.endpoints.direction;
        const double *u = id.fit.joint.direction;
        if (d[0] * u[0] + d[1] * u[1] + d[2] * u[2] < 0.0) {
            for (int k = 0; k < 3; ++k) id.endpoints.direction[k] = -d[k];
            id.endpoints.angle_rad = -id.endpoints.angle_rad;
            id.endpoints.displacement_m = -id.endpoints.displacement_m;
        }
    }
    id.fit.joint.robot_joint = static_cast<int32_t>(joint_);
    id.fit.joint.reference_position = initial_[joint_];
    axes_[joint_] = id.fit.joint;
    identified_.push_back(id);
    return true;
}

void IdentifyKinematics::assemble_model() {
    // Chain order: the neck's joints from the camera outwards (the robot lists them from the torso), then
    // the rest in the robot's order.
    std::vector<std::size_t> order;
    for (std::size_t i = config_.joints.size(); i-- > 0;)
        if (config_.joints[i].group == "neck") order.push_back(i);
    for (std::size_t i = 0; i < config_.joints.size(); ++i)
        if (config_.joints[i].group != "neck") order.push_back(i);
    model_ = KinematicModel{};
    model_.robot = config_.robot;
    model_.T_cam_hand_reference = T_cam_hand_reference_;
    for (std::size_t i : order) {
        ModelJoint m;
        m.name = config_.joints[i].name;
        m.joint = axes_[i];
        m.limits = config_.joints[i].limits;
        m.max_speed = config_.joints[i].max_speed_rad_s;
        for (const JointIdentification &id : identified_)
            if (id.name == m.name)
                m.measurement = {id.fit.poses, id.fit.direction_sigma_rad, id.fit.point_sigma_m, id.fit.motion_per_reading};
        model_.joints.push_back(m);
    }
    if (Status s = check_model(model_); !s) {
        fail("the assembled model is refused: " + s.message());
        return;
    }
    progress_ = Progress::done;
}

Status run_identify_kinematics(Robot &robot, HandPoseSource &hand, const IdentifyKinematicsConfig &config,
                               long frame_budget, std::unique_ptr<IdentifyKinematics> &result) {
    std::vector<double> readings(robot.joint_count());
    double time_s = 0.0;
    if (Status s = robot.read_positions(readings.data(), &time_s); !s) return s;
    if (Status s = IdentifyKinematics::make(config, readings, result); !s) return s;
    IdentifyKinematics::Command command;
    for (long frame = 0; result->progress() == IdentifyKinematics::Progress::running; ++frame) {
        if (frame == frame_budget)
            return Status::error(Status::Code::timeout, "IdentifyKinematics: not done within " +
                                                            std::to_string(frame_budget) + " camera frames");
        HandObservation observation;
        if (Status s = hand.next(observation); !s) return s;
        if (Status s = robot.read_positions(readings.data(), &time_s); !s) return s;
        const bool settled = robot.wait_until_settled(0.0).is_ok();
        if (result->observe(observation, readings, settled, command))
            if (Status s = robot.command_positions(command.targets.data(), command.max_speeds.data()); !s) return s;
    }
    const IdentifyKinematics::Command home = result->home_command();
    if (Status s = robot.command_positions(home.targets.data(), home.max_speeds.data()); !s) return s;
    return result->progress() == IdentifyKinematics::Progress::done ? Status::ok() : result->status();
}

}  // namespace amb::host
