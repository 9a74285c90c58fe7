// joint_model_motors.hpp: simulated EPOS motors whose motion is an outside model of the robot's joints
// (the harness's MuJoCo world), so that one model of the joints' motion serves the bus, the camera and
// the ground truth.
//
// The model is the profile generator. A drive's move becomes the model's move of the joint to the
// target at the profile velocity (at most the joint's max_speed_rad_s); the model accelerates at the
// joint's own limit, which is what EposRobot writes to 0x6083 and 0x6084. Braking and holding become a
// move to where braking at that limit ends, kept between the joint and the target it was moving to.
// A joint is at rest within one encoder count of its model target. Angles are the encoder's frame: zero
// where it read zero at power-on (the model alone knows the true zero).
//
// Time: a motor's advance asks the model for every joint at that time, once per time for all of them,
// so the model's clock follows the simulated network's: the world and the bus share one time.
#pragma once

#include <cstddef>
#include <vector>

#include "config/robot_config.hpp"
#include "devices/epos/simulated_motor.hpp"

namespace amb::host::epos {

class JointModel {
public:
    virtual ~JointModel() = default;
    // The joints' angles (radians, one per joint) at time_s, which never goes back: the model moves on to
    // time_s, its moves taking effect at the time of the call before. false: the model failed.
    virtual bool positions_at(double time_s, double *angles_rad) = 0;
    // From the time of the last positions_at on, the joint moves to target_rad at no more than speed_rad_s.
    virtual bool move(std::size_t joint, double target_rad, double speed_rad_s) = 0;
};

class JointModelMotors {
public:
    // One motor per joint of `joints` (in the model's order); the model outlives the motors.
    JointModelMotors(JointModel &model, const std::vector<JointConfig> &joints);
    JointModelMotors(const JointModelMotors &) = delete;
    JointModelMotors &operator=(const JointModelMotors &) = delete;

    SimulatedMotor &motor(std::size_t joint) { return motors_[joint]; }
    // The model reported a failure (the motors keep the last angles it gave).
    bool failed() const { return failed_; }

private:
    enum class Demand { none, move, stop };

    class Motor : public SimulatedMotor {
    public:
        Motor(JointModelMotors &owner, std::size_t joint, const JointConfig &config);
        void advance_to(double now_s) override { owner_->refresh(now_s); }
        void move_to(double target_ticks, double velocity, double acceleration, double deceleration) override;
        void brake(double) override { stop(); }
        void hold() override { stop(); }
        double position_ticks() const override { return owner_->angles_[joint_] * ticks_per_rad_; }
        double velocity_ticks_s() const override;
        bool at_rest() const override;

    private:
        void stop();
        void forward(double target_ticks, double speed_rad_s);

        JointModelMotors *owner_;
        std::size_t joint_;
        double ticks_per_rad_, max_speed_rad_s_, acceleration_rad_s2_;
        Demand demand_ = Demand::none;
        double target_ticks_ = 0.0, speed_rad_s_ = 0.0;  // what the model was last told
    };

    void refresh(double now_s);

    JointModel &model_;
    std::vector<Motor> motors_;
    std::vector<double> angles_, previous_angles_;
    double time_s_ = 0.0, previous_time_s_ = 0.0;
    bool have_angles_ = false, have_previous_ = false;
    bool failed_ = false;
};

}  // namespace amb::host::epos
