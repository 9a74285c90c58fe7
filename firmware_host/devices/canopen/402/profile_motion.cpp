// profile_motion.cpp: one integration step of a trapezoidal position profile.
#include "devices/canopen/402/profile_motion.hpp"

#include <algorithm>
#include <cmath>

namespace amb::host::canopen::cia402 {

bool ProfileMotion::step_towards(double target, double max_velocity, double acceleration, double deceleration,
                                 double dt) {
    const double error = target - position;
    const double direction = error > 0 ? 1.0 : -1.0;
    // The speed from which braking at `deceleration` ends exactly on the target, v^2 = 2 a d, for the
    // distance left after this step (so the discrete steps brake in time rather than one step late).
    const double distance_after_step = std::max(std::fabs(error) - std::fabs(velocity) * dt, 0.0);
    const double braking_speed = std::sqrt(2.0 * deceleration * distance_after_step);
    double wanted = direction * std::min(max_velocity, braking_speed);
    if (std::fabs(error) < 1e-9) wanted = 0.0;
    const double rate = (std::fabs(wanted) > std::fabs(velocity) && wanted * velocity >= 0) ? acceleration : deceleration;
    const double change = std::clamp(wanted - velocity, -rate * dt, rate * dt);
    const double new_velocity = velocity + change;
    double moved = 0.5 * (velocity + new_velocity) * dt;
    // Never pass the target: the final step lands on it.
    if ((error >= 0 && moved >= error) || (error <= 0 && moved <= error) ||
        (std::fabs(error) <= std::max(std::fabs(new_velocity) * dt, 1e-6) && std::fabs(new_velocity) <= deceleration * dt)) {
        position = target;
        velocity = 0.0;
        return true;
    }
    position += moved;
    velocity = new_velocity;
    return false;
}

bool ProfileMotion::step_stop(double deceleration, double dt) {
    const double change = std::min(std::fabs(velocity), deceleration * dt);
    const double new_velocity = velocity > 0 ? velocity - change : velocity + change;
    position += 0.5 * (velocity + new_velocity) * dt;
    velocity = new_velocity;
    return velocity == 0.0;
}

}  // namespace amb::host::canopen::cia402
