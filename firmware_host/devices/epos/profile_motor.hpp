// profile_motor.hpp: the simulated EPOS's own motor: the trapezoidal profile of CiA 402-2 Sec. 12
// integrated step by step (canopen/402/profile_motion.hpp), braking at the given deceleration, and
// stopping dead when the power stage is switched off.
#pragma once

#include "devices/canopen/402/profile_motion.hpp"
#include "devices/epos/simulated_motor.hpp"

namespace amb::host::epos {

class ProfileMotor : public SimulatedMotor {
public:
    explicit ProfileMotor(double position_ticks = 0.0, double now_s = 0.0);

    void advance_to(double now_s) override;
    void move_to(double target_ticks, double velocity, double acceleration, double deceleration) override;
    void brake(double deceleration) override;
    void hold() override;
    double position_ticks() const override { return motion_.position; }
    double velocity_ticks_s() const override { return motion_.velocity; }
    bool at_rest() const override;

private:
    enum class Demand { move, brake, hold };
    canopen::cia402::ProfileMotion motion_;
    double last_s_;
    Demand demand_ = Demand::hold;
    double target_ = 0.0, velocity_ = 0.0, acceleration_ = 0.0, deceleration_ = 0.0;
};

}  // namespace amb::host::epos
