// simulated_motor.hpp: the motor behind a simulated EPOS's power stage, in encoder ticks.
//
// The drive (SimulatedEpos) decides what the motor is to do; the motor carries it out and says where it
// is. Each process step the drive first advances the motor to the present (motion under the demand it
// gave before), then gives its demand from now on: a profile move to a target, braking to rest, or
// holding still with the power stage off. A drive repeats its demand every step; the motor acts on a
// change only.
//
// Two motors exist: ProfileMotor, the drive's own trapezoidal profile (tests, the bench, amb-host can
// sim-epos), and JointModelMotors, the joints of an outside model such as the harness's simulated world,
// so that the robot the camera sees moves exactly as the bus says.
#pragma once

namespace amb::host::epos {

class SimulatedMotor {
public:
    virtual ~SimulatedMotor() = default;

    // Motion up to now_s under the last demand (now_s never goes back).
    virtual void advance_to(double now_s) = 0;

    // Demands, from the time of the last advance on. Velocities in ticks/s, accelerations in ticks/s^2.
    // A move ends at rest on target_ticks (CiA 402-2 Sec. 12: profile position mode).
    virtual void move_to(double target_ticks, double velocity, double acceleration, double deceleration) = 0;
    // Brakes to rest at deceleration, wherever that is (halt, quick stop).
    virtual void brake(double deceleration) = 0;
    // The power stage is off: the gear holds the joint where it is.
    virtual void hold() = 0;

    // At the time of the last advance: the position, the velocity, and whether the last demand is done
    // (at rest, on the target of a move).
    virtual double position_ticks() const = 0;
    virtual double velocity_ticks_s() const = 0;
    virtual bool at_rest() const = 0;
};

}  // namespace amb::host::epos
