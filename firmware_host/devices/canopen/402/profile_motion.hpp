// profile_motion.hpp: the trapezoidal motion a drive in profile position mode (CiA 402-2 Sec. 12)
// performs towards its target: accelerate at the profile acceleration (0x6083) up to the profile
// velocity (0x6081), then decelerate at the profile deceleration (0x6084) to stop at the target; a
// quick stop decelerates at 0x6085 to rest.
#pragma once

namespace amb::host::canopen::cia402 {

struct ProfileMotion {
    double position = 0.0;  // units (ticks)
    double velocity = 0.0;  // units per second

    // Advances dt seconds towards target; true once at rest on the target.
    bool step_towards(double target, double max_velocity, double acceleration, double deceleration, double dt);
    // Advances dt seconds of braking at deceleration; true once at rest.
    bool step_stop(double deceleration, double dt);
};

}  // namespace amb::host::canopen::cia402
