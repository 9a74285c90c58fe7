// profile_motor.cpp: carrying out the drive's demands with the trapezoidal profile.
#include "devices/epos/profile_motor.hpp"

namespace amb::host::epos {

ProfileMotor::ProfileMotor(double position_ticks, double now_s) : last_s_(now_s) {
    motion_.position = position_ticks;
    target_ = position_ticks;
}

void ProfileMotor::advance_to(double now_s) {
    const double dt = now_s - last_s_;
    last_s_ = now_s;
    if (dt <= 0) return;
    switch (demand_) {
    case Demand::move: motion_.step_towards(target_, velocity_, acceleration_, deceleration_, dt); break;
    case Demand::brake: motion_.step_stop(deceleration_, dt); break;
    case Demand::hold: break;
    }
}

void ProfileMotor::move_to(double target_ticks, double velocity, double acceleration, double deceleration) {
    demand_ = Demand::move;
    target_ = target_ticks, velocity_ = velocity, acceleration_ = acceleration, deceleration_ = deceleration;
}

void ProfileMotor::brake(double deceleration) {
    demand_ = Demand::brake;
    deceleration_ = deceleration;
}

void ProfileMotor::hold() {
    demand_ = Demand::hold;
    motion_.velocity = 0.0;  // the harmonic drive holds the joint at once
}

bool ProfileMotor::at_rest() const {
    return motion_.velocity == 0.0 && (demand_ != Demand::move || motion_.position == target_);
}

}  // namespace amb::host::epos
